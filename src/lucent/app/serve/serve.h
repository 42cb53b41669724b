// SPDX-License-Identifier: MIT
// `lucent serve`: a live viewer in the browser (docs/viewer.md). The render refines pass by pass
// on a worker thread; the page restarts it with other settings, reloads the scene when its file
// changes, and draws the ray tree of the pixel clicked.
#pragma once

#include <cstdint>
#include <string>

#include "lucent/app/commands.h"

namespace lucent {

struct ServeArgs {
    RenderArgs render;              ///< The scene and the options that change the image.
    std::string host = "127.0.0.1";  ///< Loopback unless told otherwise.
    int port = 8080;                 ///< 0: any free port (printed).
};

/// Serves until SIGINT or SIGTERM; returns the exit status (1: the port cannot be bound, or
/// Lucent was built without cpp-httplib). Defined in the module lucent-serve.so.
int run_serve(const ServeArgs& args);

/// Loads lucent-serve.so (beside the program in lib/lucent/, or in ../lib/lucent/ where it is
/// installed) and runs run_serve there, with the program's memory limit. The viewer is a module
/// so that cpp-httplib and OpenSSL, which only it needs, cost the other commands no start-up
/// time. Returns 1 with a message when the module cannot be loaded.
int run_serve_module(const ServeArgs& args);

}  // namespace lucent

/// The module's entry point (C linkage, for dlsym): the program's memory limit, then serve.
extern "C" int lucent_serve_main(const lucent::ServeArgs* args, uint64_t memory_limit);
