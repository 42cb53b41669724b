// SPDX-License-Identifier: MIT
#include "lucent/core/shared_library.h"

#include <dlfcn.h>

#include "lucent/core/error.h"

namespace lucent {

void* open_shared_library(const std::string& soname, const std::string& package, bool global) {
    // dlopen gives the handle it gave before for a library already open. RTLD_LOCAL unless
    // asked: the library's symbols serve only the pointers taken from it.
    void* library = ::dlopen(soname.c_str(), RTLD_NOW | (global ? RTLD_GLOBAL : RTLD_LOCAL));
    if (!library) {
        const char* why = ::dlerror();
        throw Error("cannot load " + soname + " (" + (why ? why : "unknown error") +
                    "): install Debian's " + package);
    }
    return library;
}

void* shared_library_symbol(void* library, const std::string& soname, const char* name) {
    ::dlerror();
    void* symbol = ::dlsym(library, name);
    if (!symbol)
        throw Error(soname + " has no " + name + " (not the version Lucent was built for)");
    return symbol;
}

}  // namespace lucent
