// The exported FMI 2.0 co-simulation entry points. Each one finds the
// instance, traces the call (logAll), checks it against the state machine and
// hands over to operations.h; no exception ever crosses into the master.

// The sources are C++17 (the adapter's structured bindings, for one). An
// importer that builds them in its compiler's default mode gets this one
// message instead of pages of errors where that default is older (GCC before
// 11); this file comes first in <SourceFiles>. MSVC reports the standard in
// _MSVC_LANG (__cplusplus only with /Zc:__cplusplus).
#if defined(_MSVC_LANG) ? (_MSVC_LANG < 201703L) : (__cplusplus < 201703L)
#error "TelescopicBeam needs C++17 or later: compile with -std=c++17 (MSVC: /std:c++17)"
#endif

#include <exception>
#include <string>

#include "fmi2Functions.h"
#include "operations.h"

using namespace tb_fmi;

namespace {

template <class Work>
fmi2Status guarded(fmi2Component c, Call call, Work work) {
    Instance* inst = as_instance(c);
    if (inst == nullptr) return fmi2Error;  // no instance, so no logger to tell
    try {
        if (!call_permitted(*inst, call)) return fmi2Error;
        return work(*inst);
    } catch (const std::exception& e) {
        return fail(*inst, call, std::string("internal error: ") + e.what());
    } catch (...) {
        return fail(*inst, call, "internal error");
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
        return get_reals(inst, vr, nvr, value);
    });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    return guarded(c, Call::GetInteger, [&](Instance& inst) {
        trace(inst, Call::GetInteger, [&] { return list(vr, nvr); });
        return get_integers(inst, vr, nvr, value);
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
        return get_strings(inst, vr, nvr, value);
    });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    return guarded(c, Call::SetReal, [&](Instance& inst) {
        trace(inst, Call::SetReal, [&] {
            std::string s = list(vr, nvr) + ", value = [";
            for (size_t i = 0; value != nullptr && i < nvr; ++i) s += (i ? ", " : "") + number(value[i]);
            return s + "]";
        });
        return set_reals(inst, vr, nvr, value);
    });
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    return guarded(c, Call::SetInteger, [&](Instance& inst) {
        trace(inst, Call::SetInteger, [&] {
            std::string s = list(vr, nvr) + ", value = [";
            for (size_t i = 0; value != nullptr && i < nvr; ++i) s += (i ? ", " : "") + std::to_string(value[i]);
            return s + "]";
        });
        return set_integers(inst, vr, nvr, value);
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
        return serialize_fmu_state(inst, FMUstate, serializedState, size);
    });
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* FMUstate) {
    return guarded(c, Call::DeSerializeFMUstate, [&](Instance& inst) {
        trace(inst, Call::DeSerializeFMUstate, [&] { return "size = " + std::to_string(size); });
        return deserialize_fmu_state(inst, serializedState, size, FMUstate);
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
    return guarded(c, Call::CancelStep, [](Instance&) { return fmi2Error; });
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
