// SPDX-License-Identifier: MIT
// Optional libraries opened when first needed (dlopen), so that a render that never uses them
// does not pay for loading them at every start: Embree (--accel embree), assimp (PLY, STL and
// glTF meshes) and OpenMPI (under mpirun). The program links none of them.
#pragma once

#include <string>

namespace lucent {

/// Opens a shared library by its soname (the same handle each time); it stays loaded until exit.
/// Throws Error naming the library, why it cannot be loaded, and the Debian package that has
/// it. `global` makes its symbols visible to the libraries it opens in turn (OpenMPI's plugins
/// need libmpi's).
void* open_shared_library(const std::string& soname, const std::string& package,
                          bool global = false);

/// The address of a symbol in a library open_shared_library gave. Throws Error if it is missing.
void* shared_library_symbol(void* library, const std::string& soname, const char* name);

/// shared_library_symbol, cast to the type of `function` and stored there.
template <typename F>
void bind_symbol(F& function, void* library, const std::string& soname, const char* name) {
    function = reinterpret_cast<F>(shared_library_symbol(library, soname, name));
}

/// The table Api of a library's functions, bound once per process by bind(api, library,
/// soname) on first use. Throws as open_shared_library does (and again on the next call).
template <typename Api>
const Api& library_functions(const char* soname, const char* package,
                             void (*bind)(Api&, void*, const char*), bool global = false) {
    static const Api table = [&] {
        Api api;
        bind(api, open_shared_library(soname, package, global), soname);
        return api;
    }();
    return table;
}

}  // namespace lucent

/// For a table of a library's C functions, as an X-macro list of their names: declares a member
/// `name` with the function's type (a pointer, null until bound)...
#define LUCENT_LIBRARY_FUNCTION(name) decltype(&::name) name = nullptr;
/// ...and binds it, where `api` is the table, `library` the open library and `soname` its name
/// (the arguments of library_functions' bind).
#define LUCENT_BIND_LIBRARY_FUNCTION(name) ::lucent::bind_symbol(api.name, library, soname, #name);

/// The table and its accessor in one, for a library whose functions are all of an X-macro list
/// LIST: struct API with a member for each, and `const API& ACCESSOR()`, which opens the library
/// SONAME (from the Debian package PACKAGE, named when it is missing) and binds them on first
/// use (library_functions).
#define LUCENT_LIBRARY_API(API, ACCESSOR, LIST, SONAME, PACKAGE)                             \
    struct API {                                                                             \
        LIST(LUCENT_LIBRARY_FUNCTION)                                                        \
    };                                                                                       \
    const API& ACCESSOR() {                                                                  \
        auto bind = [](API& api, void* library, const char* soname) {                        \
            LIST(LUCENT_BIND_LIBRARY_FUNCTION)                                               \
        };                                                                                   \
        return ::lucent::library_functions<API>(SONAME, PACKAGE, +bind);                     \
    }
