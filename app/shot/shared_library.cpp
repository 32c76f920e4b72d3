#include "shared_library.h"

#include <dlfcn.h>

#include <stdexcept>

namespace rt {

void* open_shared_library(const char* soname, std::string& error) {
    void* library = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        const char* why = dlerror();
        error = why ? why : std::string("cannot load ") + soname;
    }
    return library;
}

void* shared_library_symbol(void* library, const char* soname, const char* symbol) {
    void* address = dlsym(library, symbol);
    if (!address) throw std::runtime_error(std::string(soname) + " has no " + symbol);
    return address;
}

}  // namespace rt
