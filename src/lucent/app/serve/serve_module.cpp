// SPDX-License-Identifier: MIT
// Loading `lucent serve` from its module, found from the program's own path.
#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "lucent/app/serve/serve.h"
#include "lucent/core/memory_budget.h"

namespace lucent {
namespace fs = std::filesystem;

int run_serve_module(const ServeArgs& args) {
#if !defined(LUCENT_SERVE_MODULE)
    (void)args;
    std::fprintf(stderr, "lucent: error: this lucent was built without the viewer "
                         "(apt install libcpp-httplib-dev, then build again)\n");
    return kExitBadInput;
#else
    std::error_code ec;
    fs::path program = fs::read_symlink("/proc/self/exe", ec);
    fs::path dir = ec ? fs::path(".") : program.parent_path();
    // The build tree (build/lucent, build/lib/lucent/) and the installed layout
    // (PREFIX/bin/lucent, PREFIX/lib/lucent/).
    const std::vector<fs::path> candidates = {dir / "lib/lucent/lucent-serve.so",
                                              dir / "../lib/lucent/lucent-serve.so"};
    std::string tried;
    for (const fs::path& path : candidates) {
        if (!fs::exists(path, ec)) {
            tried += (tried.empty() ? "" : ", ") + path.lexically_normal().string();
            continue;
        }
        void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            std::fprintf(stderr, "lucent: error: cannot load the viewer: %s\n", ::dlerror());
            return kExitBadInput;
        }
        using Entry = int (*)(const ServeArgs*, uint64_t);
        auto entry = reinterpret_cast<Entry>(::dlsym(module, "lucent_serve_main"));
        if (!entry) {
            std::fprintf(stderr, "lucent: error: %s is not Lucent's viewer module\n",
                         path.c_str());
            return kExitBadInput;
        }
        return entry(&args, memory_limit());  // the module stays loaded until exit
    }
    std::fprintf(stderr, "lucent: error: the viewer's module is missing (looked for %s)\n",
                 tried.c_str());
    return kExitBadInput;
#endif
}

}  // namespace lucent
