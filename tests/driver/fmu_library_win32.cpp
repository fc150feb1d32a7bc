// The Windows counterpart of fmu_library.cpp: the DLL loaded with
// LoadLibrary and every fmi2 entry point looked up with GetProcAddress.
#include "fmu_library.h"

#include <windows.h>

#include <stdexcept>

namespace driver {

namespace {

template <class F>
void bind(void* handle, const char* name, F*& target) {
    FARPROC symbol = GetProcAddress(static_cast<HMODULE>(handle), name);
    if (symbol == nullptr) throw std::runtime_error(std::string("missing symbol ") + name);
    target = reinterpret_cast<F*>(reinterpret_cast<void*>(symbol));
}

}  // namespace

FmuLibrary::FmuLibrary(const std::string& so_path) {
    handle = LoadLibraryA(so_path.c_str());
    if (handle == nullptr)
        throw std::runtime_error("LoadLibrary(" + so_path + ") failed with error " + std::to_string(GetLastError()));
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
    if (handle != nullptr) FreeLibrary(static_cast<HMODULE>(handle));
}

}  // namespace driver
