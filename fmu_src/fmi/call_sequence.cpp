#include "call_sequence.h"

namespace tb_fmi {

namespace {

// One bit per MachineState.
constexpr unsigned bit(MachineState s) { return 1u << static_cast<unsigned>(s); }

constexpr unsigned kInstantiated = bit(MachineState::instantiated);
constexpr unsigned kInit = bit(MachineState::initialization_mode);
constexpr unsigned kStep = bit(MachineState::step_complete);
constexpr unsigned kTerminated = bit(MachineState::terminated);
constexpr unsigned kError = bit(MachineState::error);
constexpr unsigned kAnyInstance = kInstantiated | kInit | kStep | kTerminated | kError;

struct CallRule {
    const char* name;
    unsigned allowed;  // mask of MachineState bits
};

// Rows follow the order of enum Call; columns are the standard's state table.
constexpr CallRule kRules[] = {
    {"fmi2SetDebugLogging", kAnyInstance},
    {"fmi2FreeInstance", kAnyInstance},
    {"fmi2SetupExperiment", kInstantiated},
    {"fmi2EnterInitializationMode", kInstantiated},
    {"fmi2ExitInitializationMode", kInit},
    {"fmi2Terminate", kStep},
    {"fmi2Reset", kAnyInstance},
    {"fmi2GetReal", kInit | kStep | kTerminated | kError},
    {"fmi2GetInteger", kInit | kStep | kTerminated | kError},
    {"fmi2GetBoolean", kInit | kStep | kTerminated | kError},
    {"fmi2GetString", kInit | kStep | kTerminated | kError},
    // Which variables may be set in which state is checked per variable.
    {"fmi2SetReal", kInstantiated | kInit | kStep},
    {"fmi2SetInteger", kInstantiated | kInit | kStep},
    {"fmi2SetBoolean", kInstantiated | kInit | kStep},
    {"fmi2SetString", kInstantiated | kInit | kStep},
    {"fmi2GetFMUstate", kAnyInstance},
    {"fmi2SetFMUstate", kAnyInstance},
    {"fmi2FreeFMUstate", kAnyInstance},
    {"fmi2SerializedFMUstateSize", kAnyInstance},
    {"fmi2SerializeFMUstate", kAnyInstance},
    {"fmi2DeSerializeFMUstate", kAnyInstance},
    {"fmi2GetDirectionalDerivative", kInit | kStep | kTerminated | kError},
    {"fmi2SetRealInputDerivatives", kInstantiated | kInit | kStep},
    {"fmi2GetRealOutputDerivatives", kStep | kTerminated | kError},
    {"fmi2DoStep", kStep},
    // Only in stepInProgress, which a synchronous FMU never enters.
    {"fmi2CancelStep", 0u},
    {"fmi2GetStatus", kStep | kTerminated},
    {"fmi2GetRealStatus", kStep | kTerminated},
    {"fmi2GetIntegerStatus", kStep | kTerminated},
    {"fmi2GetBooleanStatus", kStep | kTerminated},
    {"fmi2GetStringStatus", kStep | kTerminated},
};

constexpr unsigned kNumCalls = sizeof(kRules) / sizeof(kRules[0]);
static_assert(kNumCalls == static_cast<unsigned>(Call::GetStringStatus) + 1, "one rule per Call");

constexpr const char* kStateNames[kNumMachineStates] = {
    "instantiated", "initializationMode", "stepComplete", "terminated", "error",
};

const CallRule& rule(Call call) { return kRules[static_cast<unsigned>(call)]; }

}  // namespace

bool call_allowed(Call call, MachineState state) { return (rule(call).allowed & bit(state)) != 0; }

const char* call_name(Call call) { return rule(call).name; }

const char* state_name(MachineState s) { return kStateNames[static_cast<unsigned>(s)]; }

std::string allowed_states(Call call) {
    std::string out;
    for (unsigned i = 0; i < kNumMachineStates; ++i) {
        if (rule(call).allowed & (1u << i)) {
            if (!out.empty()) out += ", ";
            out += kStateNames[i];
        }
    }
    return out.empty() ? std::string("none: this FMU steps synchronously and never enters stepInProgress") : out;
}

bool machine_state_from_code(unsigned code, MachineState& out) {
    if (code >= kNumMachineStates) return false;
    out = static_cast<MachineState>(code);
    return true;
}

}  // namespace tb_fmi
