// SPDX-License-Identifier: MIT
// The viewer's server: one page (embedded), the latest image, the render's status as a stream of
// server-sent events, settings that restart the render, and the explained pixel. Nothing else is
// served: no file is read from disk but the scene (and what the scene itself refers to).
#include "lucent/app/serve/serve.h"

#include "lucent/core/memory_budget.h"

#include <cstdio>

#if defined(LUCENT_WITH_SERVE)

#include <csignal>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <httplib.h>

#include "lucent/app/explain.h"
#include "lucent/app/interrupt.h"
#include "lucent/app/json.h"
#include "lucent/app/session.h"
#include "lucent/core/error.h"
#include "lucent/core/parallel.h"
#include "lucent/io/image_io.h"
#include "lucent/render/tonemap.h"

namespace lucent {
namespace {

const char kPage[] =
#include "lucent/app/serve/page.inc"
    ;

// Bounds on what a client may send: the page only ever sends short query strings.
constexpr size_t kMaxPayload = 4096;
constexpr size_t kMaxQuery = 512;

// What the page can change; each change restarts the render.
struct Controls {
    std::string integrator;  ///< whitted or path.
    int spp = 0;
    std::optional<float> exposure;  ///< Unset: the command line's, else the scene's.
    std::string tonemap;
};

// The render as the page sees it: the latest image and where the render stands.
struct Published {
    uint64_t version = 0;  ///< Bumped at every change: what the event stream waits on.
    uint64_t generation = 0;
    std::string png;
    uint64_t image_id = 0;
    int passes = 0, total_passes = 0, width = 0, height = 0;
    uint64_t samples = 0, all_samples = 0;
    double elapsed = 0, eta = 0;
    bool rendering = false;
    std::string error;  ///< The scene's error, "file:line: error: message"; empty if none.
    std::shared_ptr<const BuiltScene> scene;  ///< What `explain` traces.
};

class Viewer {
public:
    explicit Viewer(const ServeArgs& args) : m_args(args) {
        m_controls.integrator = args.render.integrator.value_or("");
        m_controls.spp = args.render.spp.value_or(0);
        m_controls.tonemap = args.render.tone.op.value_or("");
        m_worker = std::thread([this] { work(); });
        m_watcher = std::thread([this] { watch(); });
    }
    ~Viewer() {
        quit();
        m_worker.join();
        m_watcher.join();
    }

    /// Stops the render and ends the event streams (before the server waits for its threads).
    void quit() {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_quit = true;
            ++m_pub.version;
        }
        m_changed.notify_all();
    }

    void set_controls(const Controls& c) {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_controls = c;
            ++m_wanted;
        }
        m_changed.notify_all();
    }

    std::string status_json() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return status_locked();
    }

    // Waits (up to a second) for a change after `seen`; returns the status and its version.
    std::string next_status(uint64_t& seen) {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_changed.wait_for(lock, std::chrono::seconds(1),
                           [&] { return m_quit || m_pub.version != seen; });
        seen = m_pub.version;
        return status_locked();
    }

    bool quitting() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_quit;
    }

    std::string png() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_pub.png;
    }

    std::shared_ptr<const BuiltScene> scene() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_pub.scene;
    }

    const std::string& scene_name() const { return m_args.render.scene; }

private:
    std::string status_locked() const {
        const Published& p = m_pub;
        Json j;
        j["generation"] = p.generation;
        j["image"] = p.image_id;
        j["passes"] = p.passes;
        j["total_passes"] = p.total_passes;
        j["samples"] = p.samples;
        j["all_samples"] = p.all_samples;
        j["width"] = p.width;
        j["height"] = p.height;
        j["elapsed"] = json_rounded(p.elapsed, 3);
        j["eta"] = json_rounded(p.eta, 3);
        j["rendering"] = p.rendering;
        j["error"] = p.error;
        j["integrator"] = m_shown.integrator;
        j["spp"] = m_shown.spp;
        j["exposure"] = json_float(m_shown.exposure.value_or(0));
        j["tonemap"] = m_shown.tonemap;
        j["scene"] = m_args.render.scene;
        return json_line(j);  // one line: an event of the status stream
    }

    void publish(const std::function<void(Published&)>& change) {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            change(m_pub);
            ++m_pub.version;
        }
        m_changed.notify_all();
    }

    // The render loop: (re)loads, builds and renders whenever a restart is wanted.
    void work() {
        uint64_t done = 0;
        for (;;) {
            Controls c;
            uint64_t generation;
            {
                std::unique_lock<std::mutex> lock(m_mutex);
                m_changed.wait(lock, [&] { return m_quit || m_wanted != done; });
                if (m_quit) return;
                generation = done = m_wanted;
                c = m_controls;
            }
            render(c, generation);
        }
    }

    void render(const Controls& c, uint64_t generation) {
        RenderArgs args = m_args.render;
        if (!c.integrator.empty()) args.integrator = c.integrator;
        if (c.spp > 0) args.spp = c.spp;
        if (c.exposure) args.tone.exposure = c.exposure;
        if (!c.tonemap.empty()) args.tone.op = c.tonemap;
        std::shared_ptr<BuiltScene> built;
        try {
            std::vector<std::string> warnings;
            SceneDesc desc = load_scene(
                args.scene, &warnings,
                args.nff_colors == "linear" ? NffColors::Linear : NffColors::Srgb);
            built = std::make_shared<BuiltScene>(build_as_rendered(std::move(desc), args));
            warnings.insert(warnings.end(), built->warnings.begin(), built->warnings.end());
            for (const std::string& w : warnings) std::fprintf(stderr, "%s\n", w.c_str());
            // The tone operator is checked here, so that a bad one is shown, not thrown later.
            ToneOperator op;
            if (!parse_tone_operator(built->tone.op, &op))
                throw Error("unknown tone operator '" + built->tone.op + "'");
        } catch (const std::exception& e) {
            const Error* error = dynamic_cast<const Error*>(&e);
            std::string message = error ? error->loc().to_string() + ": error: " + error->message()
                                        : std::string("error: ") + e.what();
            std::fprintf(stderr, "%s\n", message.c_str());
            publish([&](Published& p) {
                p.generation = generation;
                p.error = message;
                p.rendering = false;
            });
            return;
        }
        const Scene& scene = *built->scene;
        const SamplingPlan plan = make_sampling_plan(scene.settings);
        const int w = scene.camera.width(), h = scene.camera.height();
        Controls shown = c;
        shown.integrator = scene.settings.integrator.empty() ? "whitted" : scene.settings.integrator;
        shown.spp = scene.settings.spp;
        shown.exposure = built->tone.exposure;
        shown.tonemap = built->tone.op;
        const int total = render_pass_count(scene);
        publish([&](Published& p) {
            p.generation = generation;
            p.error.clear();
            p.scene = built;
            p.passes = 0;
            p.total_passes = total;
            p.width = w;
            p.height = h;
            p.samples = 0;
            p.all_samples = uint64_t(plan.max_spp) * w * h;
            p.elapsed = p.eta = 0;
            p.rendering = true;
            m_shown = shown;
        });
        const auto t0 = std::chrono::steady_clock::now();
        RenderState state(w, h);
        const int threads = m_args.render.threads > 0 ? m_args.render.threads : hardware_threads();
        render_progressively(scene, state, threads, [&](const RenderState& s) {
            if (s.passes > 0) {
                Film film = tone_map(develop(s.film, scene.camera.sensor()), built->tone);
                std::vector<unsigned char> bytes = encode_image(film, ImageFormat::Png);
                double elapsed =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const bool complete = s.complete();
                publish([&](Published& p) {
                    p.png.assign(bytes.begin(), bytes.end());
                    ++p.image_id;
                    p.passes = s.passes;
                    p.samples = s.samples();
                    p.elapsed = elapsed;
                    p.eta = complete ? 0 : elapsed / s.passes * std::max(0, total - s.passes);
                    p.rendering = !complete;
                });
            }
            std::lock_guard<std::mutex> lock(m_mutex);
            return m_quit || m_wanted != generation;
        });
        publish([&](Published& p) {
            if (p.generation == generation) p.rendering = false;
        });
    }

    // Restarts the render when the scene file changes (polled: inotify is not everywhere).
    void watch() {
        namespace fs = std::filesystem;
        auto stamp = [&] {
            std::error_code ec;
            auto t = fs::last_write_time(m_args.render.scene, ec);
            auto size = fs::file_size(m_args.render.scene, ec);
            return ec ? std::string("missing") : fmt::format("{} {}", t.time_since_epoch().count(), size);
        };
        std::string last = stamp();
        std::unique_lock<std::mutex> lock(m_mutex);
        while (!m_quit) {
            m_changed.wait_for(lock, std::chrono::milliseconds(250));
            lock.unlock();
            std::string now = stamp();
            lock.lock();
            if (now != last) {
                last = now;
                ++m_wanted;
                m_changed.notify_all();
            }
        }
    }

    const ServeArgs m_args;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    bool m_quit = false;
    uint64_t m_wanted = 1;  ///< The generation asked for: the worker renders until it changes.
    Controls m_controls;    ///< The settings of the generation asked for.
    Controls m_shown;       ///< The settings the image shown was rendered with, resolved.
    Published m_pub;
    std::thread m_worker, m_watcher;
};

bool is_tone_operator(const std::string& name) {
    ToneOperator op;
    return parse_tone_operator(name, &op);
}

// A whole decimal number in [lo, hi], and nothing else.
bool parse_int(const std::string& text, int lo, int hi, int* out) {
    try {
        size_t used = 0;
        int v = std::stoi(text, &used);
        if (used != text.size() || v < lo || v > hi) return false;
        *out = v;
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

// The settings a POST /settings asks for, checked; an error message if they are bad.
std::string parse_controls(const httplib::Request& req, Controls& c) {
    auto param = [&](const char* name) {
        return req.has_param(name) ? req.get_param_value(name) : std::string();
    };
    c.integrator = param("integrator");
    if (c.integrator != "whitted" && c.integrator != "path")
        return "integrator must be whitted or path";
    if (!parse_int(param("spp"), 1, 65536, &c.spp)) return "spp must be 1 to 65536";
    try {
        size_t used = 0;
        std::string exposure = param("exposure");
        c.exposure = std::stof(exposure, &used);
        if (used != exposure.size() || !(*c.exposure >= -20 && *c.exposure <= 20))
            return "exposure must be -20 to 20 stops";
    } catch (const std::exception&) {
        return "exposure must be a number";
    }
    c.tonemap = param("tonemap");
    if (!is_tone_operator(c.tonemap)) return "unknown tone operator (" + tone_operator_names() + ")";
    return {};
}

// Only the page's own paths, spelled plainly: anything with a dot segment, an escape, a
// backslash or a doubled slash is refused before routing (no path ever reaches the disk).
bool is_plain_path(const std::string& target) {
    std::string path = target.substr(0, target.find('?'));
    if (path.empty() || path[0] != '/') return false;
    if (path.find("..") != std::string::npos || path.find('%') != std::string::npos ||
        path.find('\\') != std::string::npos || path.find("//") != std::string::npos)
        return false;
    return target.size() - path.size() <= kMaxQuery;
}

// On the loopback address only pages of this machine may talk to the server: a Host header
// naming another host is a page elsewhere reaching in by DNS rebinding.
bool is_local_host(const std::string& host_header) {
    std::string host = host_header;
    if (!host.empty() && host[0] == '[')
        host = host.substr(0, host.find(']') + 1);
    else
        host = host.substr(0, host.find(':'));
    return host == "127.0.0.1" || host == "localhost" || host == "[::1]";
}

bool is_loopback(const std::string& address) {
    return address == "127.0.0.1" || address == "localhost" || address == "::1";
}

void text(httplib::Response& res, int status, const std::string& body) {
    res.status = status;
    res.set_content(body + "\n", "text/plain; charset=utf-8");
}

}  // namespace

int run_serve(const ServeArgs& args) {
    // A client that goes away mid-write must not kill the server with SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    httplib::Server server;
    // SO_REUSEADDR only: httplib's default SO_REUSEPORT would let a second server share the port.
    server.set_socket_options([](socket_t sock) {
        int yes = 1;
        setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    server.set_payload_max_length(kMaxPayload);
    server.set_read_timeout(5, 0);
    server.set_write_timeout(5, 0);
    const bool loopback = is_loopback(args.host);
    server.set_pre_routing_handler([loopback](const httplib::Request& req,
                                              httplib::Response& res) {
        if (loopback && !is_local_host(req.get_header_value("Host"))) {
            text(res, 403, "lucent serve: refused: the page is served to this machine only");
            return httplib::Server::HandlerResponse::Handled;
        }
        if (!is_plain_path(req.target)) {
            text(res, 400, "lucent serve: refused: " + std::string(req.method) +
                               " with an unusual path");
            return httplib::Server::HandlerResponse::Handled;
        }
        res.set_header("Cache-Control", "no-store");
        res.set_header("X-Content-Type-Options", "nosniff");
        return httplib::Server::HandlerResponse::Unhandled;
    });

    Viewer viewer(args);
    server.Get("/", [](const httplib::Request&, httplib::Response& res) {
        res.set_content(kPage, "text/html; charset=utf-8");
    });
    server.Get("/status", [&](const httplib::Request&, httplib::Response& res) {
        res.set_content(viewer.status_json(), "application/json");
    });
    server.Get("/image.png", [&](const httplib::Request&, httplib::Response& res) {
        std::string png = viewer.png();
        if (png.empty()) return text(res, 503, "no image yet");
        res.set_content(png, "image/png");
    });
    // The status as server-sent events, one per change: what the page refines by.
    server.Get("/events", [&](const httplib::Request&, httplib::Response& res) {
        auto seen = std::make_shared<uint64_t>(~uint64_t(0));
        res.set_chunked_content_provider(
            "text/event-stream", [&viewer, seen](size_t, httplib::DataSink& sink) {
                if (viewer.quitting()) return false;
                std::string event = "data: " + viewer.next_status(*seen) + "\n\n";
                // False (the client has gone) ends this stream only.
                return sink.write(event.data(), event.size());
            });
    });
    server.Post("/settings", [&](const httplib::Request& req, httplib::Response& res) {
        Controls c;
        std::string problem = parse_controls(req, c);
        if (!problem.empty()) return text(res, 400, problem);
        viewer.set_controls(c);
        res.set_content(viewer.status_json(), "application/json");
    });
    server.Get("/explain", [&](const httplib::Request& req, httplib::Response& res) {
        std::shared_ptr<const BuiltScene> built = viewer.scene();
        if (!built) return text(res, 503, "no scene yet");
        int x, y;
        if (!parse_int(req.get_param_value("x"), 0, 1 << 30, &x) ||
            !parse_int(req.get_param_value("y"), 0, 1 << 30, &y))
            return text(res, 400, "explain needs the pixel as ?x=X&y=Y");
        try {
            PixelExplanation e = explain_pixel(*built->scene, x, y, 0);
            Json reply;
            reply["explain"] = explanation_document(*built->scene, viewer.scene_name(), x, y, 0, e);
            reply["svg"] = ray_tree_svg(*built->scene, e.nodes);
            res.set_content(json_text(reply), "application/json");
        } catch (const std::invalid_argument& error) {
            text(res, 400, error.what());
        }
    });

    int port = args.port;
    if (port == 0)
        port = server.bind_to_any_port(args.host);
    else if (!server.bind_to_port(args.host, port))
        port = -1;
    if (port < 0) {
        std::fprintf(stderr, "lucent: error: cannot listen on %s port %d\n", args.host.c_str(),
                     args.port);
        return kExitBadInput;
    }
    std::printf("lucent: serving %s at http://%s:%d/ (Ctrl-C stops)\n", args.render.scene.c_str(),
                args.host.c_str(), port);
    std::fflush(stdout);
    InterruptGuard interrupts;
    std::atomic<bool> listening{true};
    std::thread listener([&] {
        server.listen_after_bind();
        listening = false;
    });
    while (!interrupts.requested() && listening)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    viewer.quit();
    server.stop();
    listener.join();
    return 0;
}

}  // namespace lucent

#else

namespace lucent {

int run_serve(const ServeArgs&) {
    std::fprintf(stderr, "lucent: error: this lucent was built without the viewer "
                         "(apt install libcpp-httplib-dev, then build again)\n");
    return kExitBadInput;
}

}  // namespace lucent

#endif

extern "C" int lucent_serve_main(const lucent::ServeArgs* args, uint64_t memory_limit) {
    lucent::set_memory_limit(memory_limit);
    return lucent::run_serve(*args);
}
