// The exported FMI 3.0 co-simulation entry points, on the operations the FMI
// 2.0 wrapper uses (fmi/operations.h): each one finds the instance, traces
// the call (logAll), checks it against the state machine (call_rules.cpp)
// and hands over; no exception ever crosses into the master. What only FMI
// 3.0 has lives here: its logger callback, instantiation, configuration
// mode, intermediate updates, fmi3DoStep's out-arguments, the types and
// functions this FMU does not provide.
#include <cstring>
#include <exception>
#include <string>
#include <type_traits>
#include <vector>

#include "call_rules.h"
#include "fmi3Functions.h"
#include "operations.h"
#include "model_identity.h"

using namespace tb_fmi;

namespace {

static_assert(static_cast<int>(Status::ok) == fmi3OK && static_cast<int>(Status::warning) == fmi3Warning &&
                  static_cast<int>(Status::discard) == fmi3Discard && static_cast<int>(Status::error) == fmi3Error,
              "Status numbers its values as fmi3Status does");
static_assert(std::is_same<fmi3ValueReference, ValueRef>::value && std::is_same<fmi3Float64, double>::value &&
                  std::is_same<fmi3Int32, int>::value && std::is_same<fmi3Boolean, bool>::value &&
                  std::is_same<fmi3UInt64, std::uint64_t>::value,
              "the operations take FMI 3.0's own types");

fmi3Status to_fmi3(Status s) { return static_cast<fmi3Status>(s); }

// What an FMI 3.0 instance keeps beyond the shared instance.
struct Instance3 final : Instance {
    using Instance::Instance;
    fmi3InstanceEnvironment environment = nullptr;
    fmi3IntermediateUpdateCallback intermediate_update = nullptr;
};

void emit_fmi3(const LogSink& sink, const std::string&, Status status, const char* category, const char* message) {
    const auto logger = reinterpret_cast<fmi3LogMessageCallback>(sink.callback);
    logger(sink.environment, to_fmi3(status), category, message);
}

LogSink fmi3_sink(fmi3LogMessageCallback logger, fmi3InstanceEnvironment environment) {
    LogSink sink;
    sink.emit = emit_fmi3;
    sink.callback = reinterpret_cast<LogSink::AnyFunction>(logger);
    sink.environment = environment;
    return sink;
}

// Why fmi3InstantiateCoSimulation must refuse, or "".
std::string instantiate_problem(fmi3String instance_name, fmi3String token, fmi3Boolean event_mode_used,
                                const fmi3ValueReference required[], size_t n_required) {
    const std::string name_problem = instance_name_problem(instance_name);
    if (!name_problem.empty()) return name_problem;
    if (token == nullptr) return "instantiationToken is NULL (expected " + std::string(model_identity().guid) + ")";
    if (std::strcmp(token, model_identity().guid) != 0)
        return "instantiationToken = " + std::string(token) + " does not match this FMU's " + model_identity().guid +
               " (the binary and modelDescription.xml come from different builds)";
    if (event_mode_used) return "eventModeUsed = true is not supported (hasEventMode = false: the FMU has no events)";
    if (n_required > 0 && required == nullptr)
        return "requiredIntermediateVariables is NULL with nRequiredIntermediateVariables = " +
               std::to_string(n_required);
    for (size_t i = 0; i < n_required; ++i) {
        const VariableInfo* v = find_any_variable(required[i]);
        if (v == nullptr || !v->intermediate_update)
            return "requiredIntermediateVariables[" + std::to_string(i) + "] = " + std::to_string(required[i]) +
                   (v == nullptr ? " is no variable" : std::string(" is ") + v->name) +
                   " (allowed: the variables with intermediateUpdate = true in modelDescription.xml, the "
                   "continuous inputs and the outputs)";
    }
    return "";
}

template <class Work>
fmi3Status guarded(fmi3Instance c, Call call, Work work) {
    Instance* inst = as_instance(c);
    if (inst == nullptr) return fmi3Error;  // no instance, so no logger to tell
    try {
        if (!call_permitted(*inst, call)) return fmi3Error;
        return to_fmi3(work(static_cast<Instance3&>(*inst)));
    } catch (const std::exception& e) {
        return to_fmi3(fail(*inst, call, std::string("internal error: ") + e.what()));
    } catch (...) {
        return to_fmi3(fail(*inst, call, "internal error"));
    }
}

// A call of a function the shared call table does not name: fails as fail()
// does, under the function's own name.
Status fail_as(Instance& inst, const char* function, const std::string& message) {
    inst.log.log(Status::error, LogCategory::status_error, std::string(function) + ": " + message);
    inst.state = MachineState::error;
    return Status::error;
}

// A function of FMI 3.0 this FMU does not provide: refused with its name and why.
fmi3Status not_provided(fmi3Instance c, const char* function, const char* why) {
    return guarded(c, Call::Unsupported,
                   [&](Instance3& inst) { return fail_as(inst, function, std::string("not provided (") + why + ")"); });
}

// Get or set of a type the FMU has no variables of: nothing to do for no value
// references, otherwise an error that says what the value reference is.
fmi3Status no_variables(fmi3Instance c, const char* function, const char* type, const fmi3ValueReference vr[],
                        size_t n) {
    return guarded(c, Call::Unsupported, [&](Instance3& inst) {
        const std::string problem = no_variables_problem(type, vr, n);
        return problem.empty() ? Status::ok : fail_as(inst, function, problem);
    });
}

std::string flag(fmi3Boolean b) { return b ? "fmi3True" : "fmi3False"; }

std::string list(const fmi3ValueReference vr[], size_t n) {
    std::string s = "valueReferences = [";
    for (size_t i = 0; vr != nullptr && i < n; ++i) s += (i ? ", " : "") + std::to_string(vr[i]);
    return s + "], nValueReferences = " + std::to_string(n);
}

template <class T, class Format>
std::string list_values(const fmi3ValueReference vr[], size_t n, const T values[], size_t n_values, Format format) {
    std::string s = list(vr, n) + ", values = [";
    for (size_t i = 0; values != nullptr && i < n_values; ++i) s += (i ? ", " : "") + format(values[i]);
    return s + "], nValues = " + std::to_string(n_values);
}

// Around the internal steps: the master's intermediateUpdate callback, in
// intermediateUpdateMode. Before each internal step the FMU asks for the
// inputs at the time the step ends (intermediateVariableSetRequested; the step
// ramps the drives to them, as FMI 2.0's input derivatives do); after each
// finished internal step but the last it lets the master read the outputs
// (intermediateVariableGetAllowed). Each kind of call is made only when the
// master named a variable of its kind in requiredIntermediateVariables.
class MasterIntermediateUpdate final : public IntermediateHook {
public:
    explicit MasterIntermediateUpdate(Instance3& inst) : inst_(inst) {
        for (ValueRef vr : inst.intermediate.required) {
            const VariableInfo* v = find_any_variable(vr);  // checked at instantiation
            wants_inputs_ = wants_inputs_ || (v != nullptr && v->causality == Causality::input);
            wants_outputs_ = wants_outputs_ || (v != nullptr && v->causality == Causality::output);
        }
    }
    bool active() const { return inst_.intermediate_update != nullptr && (wants_inputs_ || wants_outputs_); }
    void inputs_at(double t) override {
        if (wants_inputs_) call(t, /*set_requested*/ true, /*get_allowed*/ false, /*step_finished*/ false);
    }
    bool wants_outputs() const override { return wants_outputs_; }
    void step_finished(double t) override { call(t, false, true, true); }

private:
    void call(double t, bool set_requested, bool get_allowed, bool step_finished) {
        if (inst_.state != MachineState::step_complete) return;  // a call inside failed: no more updates
        inst_.state = MachineState::intermediate_update;
        inst_.intermediate.time = t;
        inst_.intermediate.set_requested = set_requested;
        inst_.intermediate.get_allowed = get_allowed;
        fmi3Boolean early_return_requested = fmi3False;
        fmi3Float64 early_return_time = t;
        inst_.intermediate_update(inst_.environment, t, set_requested, get_allowed, step_finished,
                                  /*canReturnEarly*/ fmi3False, &early_return_requested, &early_return_time);
        // A refused call inside the callback left the error state: keep it.
        if (inst_.state == MachineState::intermediate_update) inst_.state = MachineState::step_complete;
    }

    Instance3& inst_;
    bool wants_inputs_ = false;
    bool wants_outputs_ = false;
};

}  // namespace

extern "C" {

const char* fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
    return guarded(c, Call::SetDebugLogging, [&](Instance3& inst) {
        trace(inst, Call::SetDebugLogging,
              [&] { return "loggingOn = " + flag(loggingOn) + ", nCategories = " + std::to_string(nCategories); });
        return set_debug_logging(inst, loggingOn, nCategories, categories);
    });
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
    if (logMessage != nullptr)
        Logger(fmi3_sink(logMessage, instanceEnvironment), instanceName ? instanceName : "", true)
            .log(Status::error, LogCategory::status_error,
                 "fmi3InstantiateModelExchange: this FMU has no model-exchange interface (co-simulation only)");
    return nullptr;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String, fmi3String, fmi3Boolean,
                                               fmi3Boolean, fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback,
                                               fmi3LockPreemptionCallback, fmi3UnlockPreemptionCallback) {
    if (logMessage != nullptr)
        Logger(fmi3_sink(logMessage, instanceEnvironment), instanceName ? instanceName : "", true)
            .log(Status::error, LogCategory::status_error,
                 "fmi3InstantiateScheduledExecution: this FMU has no scheduled-execution interface (co-simulation "
                 "only)");
    return nullptr;
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean /*visible: no user interface*/,
                                         fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
                                         fmi3Boolean /*earlyReturnAllowed: fmi3DoStep never returns early*/,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
    try {
        const LogSink sink = fmi3_sink(logMessage, instanceEnvironment);
        const std::string name = instanceName != nullptr ? instanceName : "";
        const std::string problem = instantiate_problem(instanceName, instantiationToken, eventModeUsed,
                                                        requiredIntermediateVariables, nRequiredIntermediateVariables);
        if (!problem.empty()) {
            Logger(sink, name, true).log(Status::error, LogCategory::status_error, "fmi3InstantiateCoSimulation: " + problem);
            return nullptr;
        }
        auto* inst = new Instance3(name, sink, loggingOn, fmi3_calls());
        inst->environment = instanceEnvironment;
        inst->intermediate_update = intermediateUpdate;
        inst->intermediate.required.assign(requiredIntermediateVariables,
                                           requiredIntermediateVariables + nRequiredIntermediateVariables);
        // The FMU needs no resources: resourcePath is accepted as given (NULL included).
        inst->log.log(Status::ok, LogCategory::all,
                      "fmi3InstantiateCoSimulation(instanceName = \"" + name + "\", instantiationToken = " +
                          instantiationToken + ", resourcePath = " + (resourcePath ? resourcePath : "NULL") +
                          ", intermediateUpdate = " + (intermediateUpdate ? "given" : "NULL") + ")");
        return inst;
    } catch (const std::exception& e) {
        if (logMessage != nullptr)
            Logger(fmi3_sink(logMessage, instanceEnvironment), instanceName ? instanceName : "", true)
                .log(Status::error, LogCategory::status_error, std::string("fmi3InstantiateCoSimulation: ") + e.what());
        return nullptr;
    } catch (...) {
        return nullptr;
    }
}

void fmi3FreeInstance(fmi3Instance c) {
    Instance* inst = as_instance(c);
    if (inst == nullptr) return;
    trace(*inst, Call::FreeInstance, [] { return std::string(); });
    if (inst->state == MachineState::intermediate_update) {
        // The fmi3DoStep that called back still uses the instance: freeing it
        // now would leave that step on freed memory.
        fail(*inst, Call::FreeInstance, "not allowed inside intermediateUpdate (fmi3DoStep is still running)");
        return;
    }
    delete inst;
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    return guarded(c, Call::EnterInitializationMode, [&](Instance3& inst) {
        trace(inst, Call::EnterInitializationMode, [&] {
            return "toleranceDefined = " + flag(toleranceDefined) + ", tolerance = " + number(tolerance) +
                   ", startTime = " + number(startTime) + ", stopTimeDefined = " + flag(stopTimeDefined) +
                   ", stopTime = " + number(stopTime);
        });
        const Status s = setup_experiment(inst, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime);
        return s == Status::ok ? enter_initialization_mode(inst) : s;
    });
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
    return guarded(c, Call::ExitInitializationMode, [&](Instance3& inst) {
        trace(inst, Call::ExitInitializationMode, [] { return std::string(); });
        return exit_initialization_mode(inst);
    });
}

fmi3Status fmi3EnterEventMode(fmi3Instance c) {
    return not_provided(c, "fmi3EnterEventMode", "hasEventMode = false: the FMU has no events");
}

fmi3Status fmi3Terminate(fmi3Instance c) {
    return guarded(c, Call::Terminate, [&](Instance3& inst) {
        trace(inst, Call::Terminate, [] { return std::string(); });
        return terminate(inst);
    });
}

fmi3Status fmi3Reset(fmi3Instance c) {
    return guarded(c, Call::Reset, [&](Instance3& inst) {
        trace(inst, Call::Reset, [] { return std::string(); });
        return reset(inst);
    });
}

// ------------------------------------------------------------------ the types the FMU has

fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[],
                          size_t nValues) {
    return guarded(c, Call::GetReal, [&](Instance3& inst) {
        trace(inst, Call::GetReal, [&] { return list(vr, nvr) + ", nValues = " + std::to_string(nValues); });
        return get_reals(inst, vr, nvr, values, nValues);
    });
}

fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[],
                        size_t nValues) {
    return guarded(c, Call::GetInteger, [&](Instance3& inst) {
        trace(inst, Call::GetInteger, [&] { return list(vr, nvr) + ", nValues = " + std::to_string(nValues); });
        return get_integers(inst, vr, nvr, values, nValues);
    });
}

fmi3Status fmi3GetUInt64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3UInt64 values[],
                         size_t nValues) {
    return guarded(c, Call::GetUInt64, [&](Instance3& inst) {
        trace(inst, Call::GetUInt64, [&] { return list(vr, nvr) + ", nValues = " + std::to_string(nValues); });
        return get_uint64s(inst, vr, nvr, values, nValues);
    });
}

fmi3Status fmi3GetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Boolean values[],
                          size_t nValues) {
    return guarded(c, Call::GetBoolean, [&](Instance3& inst) {
        trace(inst, Call::GetBoolean, [&] { return list(vr, nvr) + ", nValues = " + std::to_string(nValues); });
        return get_booleans(inst, vr, nvr, values, nValues);
    });
}

fmi3Status fmi3GetString(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3String values[],
                         size_t) {
    return guarded(c, Call::GetString, [&](Instance3& inst) {
        trace(inst, Call::GetString, [&] { return list(vr, nvr); });
        return get_strings(inst, vr, nvr, values);
    });
}

fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 values[],
                          size_t nValues) {
    return guarded(c, Call::SetReal, [&](Instance3& inst) {
        trace(inst, Call::SetReal, [&] { return list_values(vr, nvr, values, nValues, number); });
        return set_reals(inst, vr, nvr, values, nValues);
    });
}

fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[],
                        size_t nValues) {
    return guarded(c, Call::SetInteger, [&](Instance3& inst) {
        trace(inst, Call::SetInteger,
              [&] { return list_values(vr, nvr, values, nValues, [](int x) { return std::to_string(x); }); });
        return set_integers(inst, vr, nvr, values, nValues);
    });
}

fmi3Status fmi3SetUInt64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3UInt64 values[],
                         size_t nValues) {
    return guarded(c, Call::SetUInt64, [&](Instance3& inst) {
        trace(inst, Call::SetUInt64, [&] {
            return list_values(vr, nvr, values, nValues, [](std::uint64_t x) { return std::to_string(x); });
        });
        return set_uint64s(inst, vr, nvr, values, nValues);
    });
}

fmi3Status fmi3SetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3Boolean values[],
                          size_t nValues) {
    return guarded(c, Call::SetBoolean, [&](Instance3& inst) {
        trace(inst, Call::SetBoolean, [&] { return list_values(vr, nvr, values, nValues, flag); });
        return set_booleans(inst, vr, nvr, values, nValues);
    });
}

fmi3Status fmi3SetString(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3String values[],
                         size_t) {
    return guarded(c, Call::SetString, [&](Instance3& inst) {
        trace(inst, Call::SetString, [&] { return list(vr, nvr); });
        return set_strings(inst, vr, nvr, values);
    });
}

// ------------------------------------------------------------------ the types it has none of

#define TB_NO_VARIABLES(Type)                                                                                     \
    fmi3Status fmi3Get##Type(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3##Type[], size_t) {   \
        return no_variables(c, "fmi3Get" #Type, #Type, vr, nvr);                                                  \
    }                                                                                                             \
    fmi3Status fmi3Set##Type(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3##Type[],       \
                             size_t) {                                                                            \
        return no_variables(c, "fmi3Set" #Type, #Type, vr, nvr);                                                  \
    }
TB_NO_VARIABLES(Float32)
TB_NO_VARIABLES(Int8)
TB_NO_VARIABLES(UInt8)
TB_NO_VARIABLES(Int16)
TB_NO_VARIABLES(UInt16)
TB_NO_VARIABLES(UInt32)
TB_NO_VARIABLES(Int64)
#undef TB_NO_VARIABLES

fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, size_t[], fmi3Binary[], size_t) {
    return no_variables(c, "fmi3GetBinary", "Binary", vr, nvr);
}

fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const size_t[],
                         const fmi3Binary[], size_t) {
    return no_variables(c, "fmi3SetBinary", "Binary", vr, nvr);
}

fmi3Status fmi3GetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Clock[]) {
    return no_variables(c, "fmi3GetClock", "Clock", vr, nvr);
}

fmi3Status fmi3SetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock[]) {
    return no_variables(c, "fmi3SetClock", "Clock", vr, nvr);
}

// ------------------------------------------------------------------ configuration mode

fmi3Status fmi3EnterConfigurationMode(fmi3Instance c) {
    return guarded(c, Call::EnterConfigurationMode, [&](Instance3& inst) {
        trace(inst, Call::EnterConfigurationMode, [] { return std::string(); });
        inst.state = MachineState::configuration_mode;
        return Status::ok;
    });
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance c) {
    return guarded(c, Call::ExitConfigurationMode, [&](Instance3& inst) {
        trace(inst, Call::ExitConfigurationMode, [] { return std::string(); });
        inst.state = MachineState::instantiated;
        return Status::ok;
    });
}

// ------------------------------------------------------------------ FMU state

fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState* FMUState) {
    return guarded(c, Call::GetFMUstate, [&](Instance3& inst) {
        trace(inst, Call::GetFMUstate, [] { return std::string(); });
        return get_fmu_state(inst, FMUState);
    });
}

fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState FMUState) {
    return guarded(c, Call::SetFMUstate, [&](Instance3& inst) {
        trace(inst, Call::SetFMUstate, [] { return std::string(); });
        return set_fmu_state(inst, FMUState);
    });
}

fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState* FMUState) {
    return guarded(c, Call::FreeFMUstate, [&](Instance3& inst) {
        trace(inst, Call::FreeFMUstate, [] { return std::string(); });
        return free_fmu_state(inst, FMUState);
    });
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState FMUState, size_t* size) {
    return guarded(c, Call::SerializedFMUstateSize, [&](Instance3& inst) {
        trace(inst, Call::SerializedFMUstateSize, [] { return std::string(); });
        return serialized_fmu_state_size(inst, FMUState, size);
    });
}

fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState FMUState, fmi3Byte serializedState[], size_t size) {
    return guarded(c, Call::SerializeFMUstate, [&](Instance3& inst) {
        trace(inst, Call::SerializeFMUstate, [&] { return "size = " + std::to_string(size); });
        return serialize_fmu_state(inst, FMUState, serializedState, size);
    });
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState* FMUState) {
    return guarded(c, Call::DeSerializeFMUstate, [&](Instance3& inst) {
        trace(inst, Call::DeSerializeFMUstate, [&] { return "size = " + std::to_string(size); });
        return deserialize_fmu_state(inst, serializedState, size, FMUState);
    });
}

// ------------------------------------------------------------------ co-simulation

fmi3Status fmi3EnterStepMode(fmi3Instance c) {
    // Allowed in no state: fmi3ExitInitializationMode goes straight to stepMode without event mode.
    return guarded(c, Call::EnterStepMode, [](Instance3&) { return Status::error; });
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3Int32[],
                                    fmi3Float64[], size_t) {
    return guarded(c, Call::GetRealOutputDerivatives, [&](Instance3& inst) {
        return fail(inst, Call::GetRealOutputDerivatives,
                    "not provided (maxOutputDerivativeOrder = 0 in modelDescription.xml)");
    });
}

fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                      fmi3Boolean /*noSetFMUStatePriorToCurrentPoint: states are cheap, nothing to release*/,
                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn,
                      fmi3Float64* lastSuccessfulTime) {
    return guarded(c, Call::DoStep, [&](Instance3& inst) {
        trace(inst, Call::DoStep, [&] {
            return "currentCommunicationPoint = " + number(currentCommunicationPoint) +
                   ", communicationStepSize = " + number(communicationStepSize);
        });
        if (eventHandlingNeeded == nullptr || terminateSimulation == nullptr || earlyReturn == nullptr ||
            lastSuccessfulTime == nullptr)
            return fail(inst, Call::DoStep,
                        "eventHandlingNeeded, terminateSimulation, earlyReturn and lastSuccessfulTime must not be "
                        "NULL");
        MasterIntermediateUpdate update(inst);
        Status s = do_step(inst, currentCommunicationPoint, communicationStepSize,
                           update.active() ? &update : nullptr);
        // A call refused inside an intermediate update fails the whole step.
        if (s != Status::error && inst.state == MachineState::error) s = Status::error;
        *eventHandlingNeeded = fmi3False;
        *terminateSimulation = fmi3False;
        *earlyReturn = fmi3False;
        *lastSuccessfulTime = inst.model->time();
        return s;
    });
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance c, fmi3ValueReference, fmi3Float64) {
    return not_provided(c, "fmi3ActivateModelPartition", "this FMU has no scheduled-execution interface");
}

// ------------------------------------------------------------------ not provided

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t*) {
    return not_provided(c, "fmi3GetNumberOfVariableDependencies",
                        "the dependencies are those of <ModelStructure> in modelDescription.xml");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t[], fmi3ValueReference[], size_t[],
                                       fmi3DependencyKind[], size_t) {
    return not_provided(c, "fmi3GetVariableDependencies",
                        "the dependencies are those of <ModelStructure> in modelDescription.xml");
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference[], size_t,
                                        const fmi3ValueReference[], size_t, const fmi3Float64[], size_t,
                                        fmi3Float64[], size_t) {
    return not_provided(c, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives = false");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3ValueReference[],
                                    size_t, const fmi3Float64[], size_t, fmi3Float64[], size_t) {
    return not_provided(c, "fmi3GetAdjointDerivative", "providesAdjointDerivatives = false");
}

#define TB_NO_CLOCKS "the FMU has no clocks"
fmi3Status fmi3GetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Float64[],
                                  fmi3IntervalQualifier[]) {
    return not_provided(c, "fmi3GetIntervalDecimal", TB_NO_CLOCKS);
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3UInt64[], fmi3UInt64[],
                                   fmi3IntervalQualifier[]) {
    return not_provided(c, "fmi3GetIntervalFraction", TB_NO_CLOCKS);
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Float64[]) {
    return not_provided(c, "fmi3GetShiftDecimal", TB_NO_CLOCKS);
}
fmi3Status fmi3GetShiftFraction(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3UInt64[], fmi3UInt64[]) {
    return not_provided(c, "fmi3GetShiftFraction", TB_NO_CLOCKS);
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3Float64[]) {
    return not_provided(c, "fmi3SetIntervalDecimal", TB_NO_CLOCKS);
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3UInt64[],
                                   const fmi3UInt64[]) {
    return not_provided(c, "fmi3SetIntervalFraction", TB_NO_CLOCKS);
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3Float64[]) {
    return not_provided(c, "fmi3SetShiftDecimal", TB_NO_CLOCKS);
}
fmi3Status fmi3SetShiftFraction(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3UInt64[],
                                const fmi3UInt64[]) {
    return not_provided(c, "fmi3SetShiftFraction", TB_NO_CLOCKS);
}
#undef TB_NO_CLOCKS

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance c) {
    return not_provided(c, "fmi3EvaluateDiscreteStates", "hasEventMode = false");
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                    fmi3Boolean*, fmi3Float64*) {
    return not_provided(c, "fmi3UpdateDiscreteStates", "hasEventMode = false");
}

#define TB_NO_ME "this FMU has no model-exchange interface"
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c) {
    return not_provided(c, "fmi3EnterContinuousTimeMode", TB_NO_ME);
}
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean, fmi3Boolean*, fmi3Boolean*) {
    return not_provided(c, "fmi3CompletedIntegratorStep", TB_NO_ME);
}
fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64) { return not_provided(c, "fmi3SetTime", TB_NO_ME); }
fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64[], size_t) {
    return not_provided(c, "fmi3SetContinuousStates", TB_NO_ME);
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64[], size_t) {
    return not_provided(c, "fmi3GetContinuousStateDerivatives", TB_NO_ME);
}
fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64[], size_t) {
    return not_provided(c, "fmi3GetEventIndicators", TB_NO_ME);
}
fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64[], size_t) {
    return not_provided(c, "fmi3GetContinuousStates", TB_NO_ME);
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64[], size_t) {
    return not_provided(c, "fmi3GetNominalsOfContinuousStates", TB_NO_ME);
}
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t*) {
    return not_provided(c, "fmi3GetNumberOfEventIndicators", TB_NO_ME);
}
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t*) {
    return not_provided(c, "fmi3GetNumberOfContinuousStates", TB_NO_ME);
}
#undef TB_NO_ME

}  // extern "C"
