#include "fmu_library.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace driver {

namespace {

void* find_symbol(void* handle, const char* name) { return dlsym(handle, name); }

}  // namespace

FmuLibrary::FmuLibrary(const std::string& so_path) {
    // RTLD_NODELETE keeps the code mapped after dlclose, so LeakSanitizer can
    // still symbolize anything the library leaked.
    handle = dlopen(so_path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (handle == nullptr) throw std::runtime_error(std::string("dlopen failed: ") + dlerror());
    bind_entry_points(find_symbol);
}

FmuLibrary::~FmuLibrary() {
    if (handle != nullptr) dlclose(handle);
}

}  // namespace driver
