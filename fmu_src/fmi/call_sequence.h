// The FMI 2.0 co-simulation call sequence as one explicit state machine
// (FMI 2.0.4 section 4.2.4): which fmi2 call is allowed in which state.
//
// The FMU steps synchronously and never returns fmi2Discard or fmi2Pending
// from fmi2DoStep, so the standard's stepInProgress, stepFailed and
// stepCanceled states are never entered and do not appear here.
#pragma once

#include <string>

namespace tb_fmi {

enum class MachineState : unsigned {
    instantiated = 0,
    initialization_mode = 1,
    step_complete = 2,
    terminated = 3,
    error = 4,
};
constexpr unsigned kNumMachineStates = 5;

enum class Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
};

bool call_allowed(Call call, MachineState state);
const char* call_name(Call call);        // "fmi2DoStep"
const char* state_name(MachineState s);  // "stepComplete"
// "instantiated, initializationMode" (or a note when no state allows it).
std::string allowed_states(Call call);
bool machine_state_from_code(unsigned code, MachineState& out);

}  // namespace tb_fmi
