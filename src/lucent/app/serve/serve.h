// SPDX-License-Identifier: MIT
// `lucent serve`: a live viewer in the browser (docs/viewer.md). The render refines pass by pass
// on a worker thread; the page restarts it with other settings, reloads the scene when its file
// changes, and draws the ray tree of the pixel clicked.
#pragma once

#include <string>

#include "lucent/app/commands.h"

namespace lucent {

struct ServeArgs {
    RenderArgs render;              ///< The scene and the options that change the image.
    std::string host = "127.0.0.1";  ///< Loopback unless told otherwise.
    int port = 8080;                 ///< 0: any free port (printed).
};

/// Serves until SIGINT or SIGTERM; returns the exit status (1: the port cannot be bound, or
/// Lucent was built without cpp-httplib).
int run_serve(const ServeArgs& args);

}  // namespace lucent
