// The fmi2 entry points a master needs, looked up by name through the
// platform's lookup (dlsym or GetProcAddress): one list for both platforms.
#include "fmu_library.h"

#include <stdexcept>
#include <string>

namespace driver {

namespace {

template <class F>
void bind(FmuLibrary::Lookup lookup, void* handle, const char* name, F*& target) {
    void* symbol = lookup(handle, name);
    if (symbol == nullptr) throw std::runtime_error(std::string("missing symbol ") + name);
    target = reinterpret_cast<F*>(symbol);
}

}  // namespace

void FmuLibrary::bind_entry_points(Lookup lookup) {
    bind(lookup, handle, "fmi2GetVersion", GetVersion);
    bind(lookup, handle, "fmi2SetDebugLogging", SetDebugLogging);
    bind(lookup, handle, "fmi2Instantiate", Instantiate);
    bind(lookup, handle, "fmi2FreeInstance", FreeInstance);
    bind(lookup, handle, "fmi2SetupExperiment", SetupExperiment);
    bind(lookup, handle, "fmi2EnterInitializationMode", EnterInitializationMode);
    bind(lookup, handle, "fmi2ExitInitializationMode", ExitInitializationMode);
    bind(lookup, handle, "fmi2Terminate", Terminate);
    bind(lookup, handle, "fmi2Reset", Reset);
    bind(lookup, handle, "fmi2GetReal", GetReal);
    bind(lookup, handle, "fmi2GetInteger", GetInteger);
    bind(lookup, handle, "fmi2GetBoolean", GetBoolean);
    bind(lookup, handle, "fmi2SetReal", SetReal);
    bind(lookup, handle, "fmi2SetInteger", SetInteger);
    bind(lookup, handle, "fmi2SetBoolean", SetBoolean);
    bind(lookup, handle, "fmi2GetFMUstate", GetFMUstate);
    bind(lookup, handle, "fmi2SetFMUstate", SetFMUstate);
    bind(lookup, handle, "fmi2FreeFMUstate", FreeFMUstate);
    bind(lookup, handle, "fmi2SerializedFMUstateSize", SerializedFMUstateSize);
    bind(lookup, handle, "fmi2SerializeFMUstate", SerializeFMUstate);
    bind(lookup, handle, "fmi2DeSerializeFMUstate", DeSerializeFMUstate);
    bind(lookup, handle, "fmi2SetRealInputDerivatives", SetRealInputDerivatives);
    bind(lookup, handle, "fmi2DoStep", DoStep);
    bind(lookup, handle, "fmi2GetRealStatus", GetRealStatus);
}

}  // namespace driver
