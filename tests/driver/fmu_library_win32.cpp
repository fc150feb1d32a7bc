// The Windows counterpart of fmu_library.cpp: the DLL loaded with
// LoadLibrary and every fmi2 entry point looked up with GetProcAddress.
#include "fmu_library.h"

#include <windows.h>

#include <stdexcept>
#include <string>

namespace driver {

namespace {

void* find_symbol(void* handle, const char* name) {
    return reinterpret_cast<void*>(GetProcAddress(static_cast<HMODULE>(handle), name));
}

}  // namespace

FmuLibrary::FmuLibrary(const std::string& so_path) {
    handle = LoadLibraryA(so_path.c_str());
    if (handle == nullptr)
        throw std::runtime_error("LoadLibrary(" + so_path + ") failed with error " + std::to_string(GetLastError()));
    bind_entry_points(find_symbol);
}

FmuLibrary::~FmuLibrary() {
    if (handle != nullptr) FreeLibrary(static_cast<HMODULE>(handle));
}

}  // namespace driver
