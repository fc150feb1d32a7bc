// The FMU's shared library opened as a master would (dlopen, or LoadLibrary on
// Windows): every fmi2 entry point looked up by name, nothing linked at build time.
#pragma once

#include <string>

#include "fmi2Functions.h"

namespace driver {

struct FmuLibrary {
    explicit FmuLibrary(const std::string& so_path);  // throws std::runtime_error saying why
    ~FmuLibrary();
    FmuLibrary(const FmuLibrary&) = delete;
    FmuLibrary& operator=(const FmuLibrary&) = delete;

    void* handle = nullptr;
    fmi2GetVersionTYPE* GetVersion = nullptr;
    fmi2SetDebugLoggingTYPE* SetDebugLogging = nullptr;
    fmi2InstantiateTYPE* Instantiate = nullptr;
    fmi2FreeInstanceTYPE* FreeInstance = nullptr;
    fmi2SetupExperimentTYPE* SetupExperiment = nullptr;
    fmi2EnterInitializationModeTYPE* EnterInitializationMode = nullptr;
    fmi2ExitInitializationModeTYPE* ExitInitializationMode = nullptr;
    fmi2TerminateTYPE* Terminate = nullptr;
    fmi2ResetTYPE* Reset = nullptr;
    fmi2GetRealTYPE* GetReal = nullptr;
    fmi2GetIntegerTYPE* GetInteger = nullptr;
    fmi2GetBooleanTYPE* GetBoolean = nullptr;
    fmi2SetRealTYPE* SetReal = nullptr;
    fmi2SetIntegerTYPE* SetInteger = nullptr;
    fmi2SetBooleanTYPE* SetBoolean = nullptr;
    fmi2GetFMUstateTYPE* GetFMUstate = nullptr;
    fmi2SetFMUstateTYPE* SetFMUstate = nullptr;
    fmi2FreeFMUstateTYPE* FreeFMUstate = nullptr;
    fmi2SerializedFMUstateSizeTYPE* SerializedFMUstateSize = nullptr;
    fmi2SerializeFMUstateTYPE* SerializeFMUstate = nullptr;
    fmi2DeSerializeFMUstateTYPE* DeSerializeFMUstate = nullptr;
    fmi2SetRealInputDerivativesTYPE* SetRealInputDerivatives = nullptr;
    fmi2DoStepTYPE* DoStep = nullptr;
    fmi2GetRealStatusTYPE* GetRealStatus = nullptr;

    // The platform's symbol lookup: the address of `name` in `handle`, or null.
    using Lookup = void* (*)(void* handle, const char* name);

private:
    void bind_entry_points(Lookup lookup);  // throws std::runtime_error naming a missing symbol
};

}  // namespace driver
