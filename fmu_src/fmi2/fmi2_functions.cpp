// The exported FMI 2.0 co-simulation entry points. Each one finds the
// instance, traces the call (logAll), checks it against the state machine and
// hands over to operations.h; no exception ever crosses into the master.
// What only FMI 2.0 has lives here: its logger callback, fmi2Instantiate's
// checks and the fmi2Get*Status queries.

// The sources are C++17 (the adapter's structured bindings, for one). An
// importer that builds them in its compiler's default mode gets this one
// message instead of pages of errors where that default is older (GCC before
// 11); this file comes first in <SourceFiles>. MSVC reports the standard in
// _MSVC_LANG (__cplusplus only with /Zc:__cplusplus).
#if defined(_MSVC_LANG) ? (_MSVC_LANG < 201703L) : (__cplusplus < 201703L)
#error "This FMU needs C++17 or later: compile with -std=c++17 (MSVC: /std:c++17)"
#endif

#include <cctype>
#include <cstring>
#include <exception>
#include <string>
#include <type_traits>

#include "fmi2Functions.h"
#include "operations.h"
#include "model_identity.h"

using namespace tb_fmi;

namespace {

static_assert(static_cast<int>(Status::ok) == fmi2OK && static_cast<int>(Status::warning) == fmi2Warning &&
                  static_cast<int>(Status::discard) == fmi2Discard && static_cast<int>(Status::error) == fmi2Error,
              "Status numbers its values as fmi2Status does");
static_assert(std::is_same<fmi2ValueReference, ValueRef>::value && std::is_same<fmi2Real, double>::value &&
                  std::is_same<fmi2Integer, int>::value && std::is_same<fmi2Boolean, int>::value,
              "the operations take FMI 2.0's own types");

fmi2Status to_fmi2(Status s) { return static_cast<fmi2Status>(s); }

// The message goes through "%s": a '%' in a variable value or an instance
// name must not be read as a format directive by the master's logger.
void emit_fmi2(const LogSink& sink, const std::string& instance_name, Status status, const char* category,
               const char* message) {
    const auto logger = reinterpret_cast<fmi2CallbackLogger>(sink.callback);
    logger(sink.environment, instance_name.c_str(), to_fmi2(status), category, "%s", message);
}

LogSink fmi2_sink(const fmi2CallbackFunctions& functions) {
    LogSink sink;
    sink.emit = emit_fmi2;
    sink.callback = reinterpret_cast<LogSink::AnyFunction>(functions.logger);
    sink.environment = functions.componentEnvironment;
    return sink;
}

// RFC 3986: scheme ":" ..., scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ).
bool looks_like_uri(const char* s) {
    if (!std::isalpha(static_cast<unsigned char>(s[0]))) return false;
    std::size_t i = 1;
    while (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '+' || s[i] == '-' || s[i] == '.') ++i;
    return s[i] == ':';
}

// Why fmi2Instantiate must refuse, or "" when the arguments are usable.
std::string instantiate_problem(fmi2String instance_name, fmi2Type type, fmi2String guid,
                                fmi2String resource_location) {
    const std::string name_problem = instance_name_problem(instance_name);
    if (!name_problem.empty()) return name_problem;
    if (type != fmi2CoSimulation)
        return "fmuType = " + std::to_string(static_cast<int>(type)) +
               " is not supported (allowed: fmi2CoSimulation = 1; this FMU has no model-exchange interface)";
    if (guid == nullptr) return "fmuGUID is NULL (expected " + std::string(model_identity().guid) + ")";
    if (std::strcmp(guid, model_identity().guid) != 0)
        return "fmuGUID = " + std::string(guid) + " does not match this FMU's " + model_identity().guid +
               " (the binary and modelDescription.xml come from different builds)";
    // The FMU needs no resources, so NULL is accepted; a value given must be a
    // URI such as file:///path/to/resources, not a plain path.
    if (resource_location != nullptr && !looks_like_uri(resource_location))
        return "fmuResourceLocation = \"" + std::string(resource_location) +
               "\" is not a URI (expected e.g. file:///path/to/extracted/resources)";
    return "";
}

fmi2Component instantiate(fmi2String instance_name, fmi2Type type, fmi2String guid, fmi2String resource_location,
                          const fmi2CallbackFunctions* functions, fmi2Boolean logging_on) {
    // Without the callback structure there is nobody to tell.
    if (functions == nullptr) return nullptr;
    const std::string problem = instantiate_problem(instance_name, type, guid, resource_location);
    if (!problem.empty()) {
        const Logger logger(fmi2_sink(*functions), instance_name != nullptr ? instance_name : "", true);
        logger.log(Status::error, LogCategory::status_error, "fmi2Instantiate: " + problem);
        return nullptr;
    }
    try {
        auto* inst = new Instance(instance_name, fmi2_sink(*functions), logging_on != fmi2False, fmi2_calls());
        inst->log.log(Status::ok, LogCategory::all,
                      "fmi2Instantiate(instanceName = \"" + std::string(instance_name) + "\", fmuGUID = " + guid +
                          ", fmuResourceLocation = " + (resource_location ? resource_location : "NULL") + ")");
        return inst;
    } catch (const std::exception& e) {
        const Logger logger(fmi2_sink(*functions), instance_name, true);
        logger.log(Status::error, LogCategory::status_error, std::string("fmi2Instantiate: ") + e.what());
        return nullptr;
    }
}

Status get_status(Instance& inst, Call call, int kind, void* value) {
    if (value == nullptr) return fail(inst, call, "value is NULL");
    // fmi2DoStep never returns fmi2Pending or fmi2Discard, so only the last
    // successful time and "not terminated" are meaningful.
    if (call == Call::GetRealStatus && kind == fmi2LastSuccessfulTime) {
        *static_cast<fmi2Real*>(value) = inst.model->time();
        return Status::ok;
    }
    if (call == Call::GetBooleanStatus && kind == fmi2Terminated) {
        *static_cast<fmi2Boolean*>(value) = fmi2False;
        return Status::ok;
    }
    inst.log.log(Status::discard, LogCategory::status_warning,
                 std::string(name_of(inst, call)) + ": status kind " + std::to_string(kind) +
                     " is not available (this FMU steps synchronously and never returns fmi2Pending)");
    return Status::discard;
}

template <class Work>
fmi2Status guarded(fmi2Component c, Call call, Work work) {
    Instance* inst = as_instance(c);
    if (inst == nullptr) return fmi2Error;  // no instance, so no logger to tell
    try {
        if (!call_permitted(*inst, call)) return fmi2Error;
        return to_fmi2(work(*inst));
    } catch (const std::exception& e) {
        return to_fmi2(fail(*inst, call, std::string("internal error: ") + e.what()));
    } catch (...) {
        return to_fmi2(fail(*inst, call, "internal error"));
    }
}

std::string flag(fmi2Boolean b) { return b ? "fmi2True" : "fmi2False"; }

std::string list(const fmi2ValueReference vr[], std::size_t n) {
    std::string s = "vr = [";
    for (std::size_t i = 0; vr != nullptr && i < n; ++i) s += (i ? ", " : "") + std::to_string(vr[i]);
    return s + "], nvr = " + std::to_string(n);
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    return guarded(c, Call::SetDebugLogging, [&](Instance& inst) {
        trace(inst, Call::SetDebugLogging,
              [&] { return "loggingOn = " + flag(loggingOn) + ", nCategories = " + std::to_string(nCategories); });
        return set_debug_logging(inst, loggingOn, nCategories, categories);
    });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean /*visible: no user interface*/, fmi2Boolean loggingOn) {
    try {
        return instantiate(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, loggingOn);
    } catch (...) {
        return nullptr;
    }
}

void fmi2FreeInstance(fmi2Component c) {
    Instance* inst = as_instance(c);
    if (inst == nullptr) return;
    trace(*inst, Call::FreeInstance, [] { return std::string(); });
    delete inst;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    return guarded(c, Call::SetupExperiment, [&](Instance& inst) {
        trace(inst, Call::SetupExperiment, [&] {
            return "toleranceDefined = " + flag(toleranceDefined) + ", tolerance = " + number(tolerance) +
                   ", startTime = " + number(startTime) + ", stopTimeDefined = " + flag(stopTimeDefined) +
                   ", stopTime = " + number(stopTime);
        });
        return setup_experiment(inst, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime);
    });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    return guarded(c, Call::EnterInitializationMode, [&](Instance& inst) {
        trace(inst, Call::EnterInitializationMode, [] { return std::string(); });
        return enter_initialization_mode(inst);
    });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    return guarded(c, Call::ExitInitializationMode, [&](Instance& inst) {
        trace(inst, Call::ExitInitializationMode, [] { return std::string(); });
        return exit_initialization_mode(inst);
    });
}

fmi2Status fmi2Terminate(fmi2Component c) {
    return guarded(c, Call::Terminate, [&](Instance& inst) {
        trace(inst, Call::Terminate, [] { return std::string(); });
        return terminate(inst);
    });
}

fmi2Status fmi2Reset(fmi2Component c) {
    return guarded(c, Call::Reset, [&](Instance& inst) {
        trace(inst, Call::Reset, [] { return std::string(); });
        return reset(inst);
    });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    return guarded(c, Call::GetReal, [&](Instance& inst) {
        trace(inst, Call::GetReal, [&] { return list(vr, nvr); });
        return get_reals(inst, vr, nvr, value, nvr);
    });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    return guarded(c, Call::GetInteger, [&](Instance& inst) {
        trace(inst, Call::GetInteger, [&] { return list(vr, nvr); });
        return get_integers(inst, vr, nvr, value, nvr);
    });
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    return guarded(c, Call::GetBoolean, [&](Instance& inst) {
        trace(inst, Call::GetBoolean, [&] { return list(vr, nvr); });
        return get_booleans(inst, vr, nvr, value);
    });
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    return guarded(c, Call::GetString, [&](Instance& inst) {
        trace(inst, Call::GetString, [&] { return list(vr, nvr); });
        return get_strings(inst, vr, nvr, const_cast<const char**>(value));
    });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    return guarded(c, Call::SetReal, [&](Instance& inst) {
        trace(inst, Call::SetReal, [&] {
            std::string s = list(vr, nvr) + ", value = [";
            for (size_t i = 0; value != nullptr && i < nvr; ++i) s += (i ? ", " : "") + number(value[i]);
            return s + "]";
        });
        return set_reals(inst, vr, nvr, value, nvr);
    });
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    return guarded(c, Call::SetInteger, [&](Instance& inst) {
        trace(inst, Call::SetInteger, [&] {
            std::string s = list(vr, nvr) + ", value = [";
            for (size_t i = 0; value != nullptr && i < nvr; ++i) s += (i ? ", " : "") + std::to_string(value[i]);
            return s + "]";
        });
        return set_integers(inst, vr, nvr, value, nvr);
    });
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    return guarded(c, Call::SetBoolean, [&](Instance& inst) {
        trace(inst, Call::SetBoolean, [&] {
            std::string s = list(vr, nvr) + ", value = [";
            for (size_t i = 0; value != nullptr && i < nvr; ++i) s += (i ? ", " : "") + std::to_string(value[i]);
            return s + "]";
        });
        return set_booleans(inst, vr, nvr, value);
    });
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    return guarded(c, Call::SetString, [&](Instance& inst) {
        trace(inst, Call::SetString, [&] { return list(vr, nvr); });
        return set_strings(inst, vr, nvr, value);
    });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
    return guarded(c, Call::GetFMUstate, [&](Instance& inst) {
        trace(inst, Call::GetFMUstate, [] { return std::string(); });
        return get_fmu_state(inst, FMUstate);
    });
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    return guarded(c, Call::SetFMUstate, [&](Instance& inst) {
        trace(inst, Call::SetFMUstate, [] { return std::string(); });
        return set_fmu_state(inst, FMUstate);
    });
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
    return guarded(c, Call::FreeFMUstate, [&](Instance& inst) {
        trace(inst, Call::FreeFMUstate, [] { return std::string(); });
        return free_fmu_state(inst, FMUstate);
    });
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
    return guarded(c, Call::SerializedFMUstateSize, [&](Instance& inst) {
        trace(inst, Call::SerializedFMUstateSize, [] { return std::string(); });
        return serialized_fmu_state_size(inst, FMUstate, size);
    });
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size) {
    return guarded(c, Call::SerializeFMUstate, [&](Instance& inst) {
        trace(inst, Call::SerializeFMUstate, [&] { return "size = " + std::to_string(size); });
        return serialize_fmu_state(inst, FMUstate, reinterpret_cast<std::uint8_t*>(serializedState), size);
    });
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* FMUstate) {
    return guarded(c, Call::DeSerializeFMUstate, [&](Instance& inst) {
        trace(inst, Call::DeSerializeFMUstate, [&] { return "size = " + std::to_string(size); });
        return deserialize_fmu_state(inst, reinterpret_cast<const std::uint8_t*>(serializedState), size, FMUstate);
    });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[], fmi2Real[]) {
    return guarded(c, Call::GetDirectionalDerivative, [&](Instance& inst) {
        return fail(inst, Call::GetDirectionalDerivative,
                    "not provided (providesDirectionalDerivative = false in modelDescription.xml)");
    });
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    return guarded(c, Call::SetRealInputDerivatives, [&](Instance& inst) {
        trace(inst, Call::SetRealInputDerivatives, [&] {
            std::string s = list(vr, nvr) + ", value = [";
            for (size_t i = 0; value != nullptr && i < nvr; ++i) s += (i ? ", " : "") + number(value[i]);
            return s + "]";
        });
        return set_real_input_derivatives(inst, vr, nvr, order, value);
    });
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                        fmi2Real[]) {
    return guarded(c, Call::GetRealOutputDerivatives, [&](Instance& inst) {
        return fail(inst, Call::GetRealOutputDerivatives,
                    "not provided (maxOutputDerivativeOrder = 0 in modelDescription.xml)");
    });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean /*noSetFMUStatePriorToCurrentPoint: states are cheap, nothing to release*/) {
    return guarded(c, Call::DoStep, [&](Instance& inst) {
        trace(inst, Call::DoStep, [&] {
            return "currentCommunicationPoint = " + number(currentCommunicationPoint) +
                   ", communicationStepSize = " + number(communicationStepSize);
        });
        return do_step(inst, currentCommunicationPoint, communicationStepSize);
    });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    // The call rules allow it in no state: fmi2DoStep never returns fmi2Pending.
    return guarded(c, Call::CancelStep, [](Instance&) { return Status::error; });
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
    return guarded(c, Call::GetStatus, [&](Instance& inst) { return get_status(inst, Call::GetStatus, s, value); });
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
    return guarded(c, Call::GetRealStatus,
                   [&](Instance& inst) { return get_status(inst, Call::GetRealStatus, s, value); });
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
    return guarded(c, Call::GetIntegerStatus,
                   [&](Instance& inst) { return get_status(inst, Call::GetIntegerStatus, s, value); });
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
    return guarded(c, Call::GetBooleanStatus,
                   [&](Instance& inst) { return get_status(inst, Call::GetBooleanStatus, s, value); });
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
    return guarded(c, Call::GetStringStatus,
                   [&](Instance& inst) { return get_status(inst, Call::GetStringStatus, s, value); });
}

}  // extern "C"
