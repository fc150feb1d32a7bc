#include "fmu_library.h"

#include <dlfcn.h>

#include <stdexcept>

namespace driver {

namespace {

template <class F>
void bind(void* handle, const char* name, F*& target) {
    void* symbol = dlsym(handle, name);
    if (symbol == nullptr) throw std::runtime_error(std::string("missing symbol ") + name);
    target = reinterpret_cast<F*>(symbol);
}

}  // namespace

FmuLibrary::FmuLibrary(const std::string& so_path) {
    // RTLD_NODELETE keeps the code mapped after dlclose, so LeakSanitizer can
    // still symbolize anything the library leaked.
    handle = dlopen(so_path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (handle == nullptr) throw std::runtime_error(std::string("dlopen failed: ") + dlerror());
    bind(handle, "fmi2GetVersion", GetVersion);
    bind(handle, "fmi2SetDebugLogging", SetDebugLogging);
    bind(handle, "fmi2Instantiate", Instantiate);
    bind(handle, "fmi2FreeInstance", FreeInstance);
    bind(handle, "fmi2SetupExperiment", SetupExperiment);
    bind(handle, "fmi2EnterInitializationMode", EnterInitializationMode);
    bind(handle, "fmi2ExitInitializationMode", ExitInitializationMode);
    bind(handle, "fmi2Terminate", Terminate);
    bind(handle, "fmi2Reset", Reset);
    bind(handle, "fmi2GetReal", GetReal);
    bind(handle, "fmi2GetInteger", GetInteger);
    bind(handle, "fmi2GetBoolean", GetBoolean);
    bind(handle, "fmi2SetReal", SetReal);
    bind(handle, "fmi2SetInteger", SetInteger);
    bind(handle, "fmi2SetBoolean", SetBoolean);
    bind(handle, "fmi2GetFMUstate", GetFMUstate);
    bind(handle, "fmi2SetFMUstate", SetFMUstate);
    bind(handle, "fmi2FreeFMUstate", FreeFMUstate);
    bind(handle, "fmi2SerializedFMUstateSize", SerializedFMUstateSize);
    bind(handle, "fmi2SerializeFMUstate", SerializeFMUstate);
    bind(handle, "fmi2DeSerializeFMUstate", DeSerializeFMUstate);
    bind(handle, "fmi2SetRealInputDerivatives", SetRealInputDerivatives);
    bind(handle, "fmi2DoStep", DoStep);
    bind(handle, "fmi2GetRealStatus", GetRealStatus);
}

FmuLibrary::~FmuLibrary() {
    if (handle != nullptr) dlclose(handle);
}

}  // namespace driver
