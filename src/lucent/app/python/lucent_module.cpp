// SPDX-License-Identifier: MIT
// The `lucent` Python module (pybind11, docs/python.md): scenes from files or dicts, renders and
// debug images as NumPy arrays, ray trees as dicts. A thin layer over app/session.h and
// app/explain.h, so that every image is the command line's, bit for bit.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <optional>
#include <sstream>

#include "lucent/app/explain.h"
#include "lucent/app/session.h"
#include "lucent/core/error.h"
#include "lucent/core/parallel.h"
#include "lucent/io/image_io.h"
#include "lucent/io/yaml_reader.h"
#include "lucent/render/aov.h"

namespace py = pybind11;
using namespace lucent;

namespace {

// A scene as read: its description, built afresh by every call with that call's options.
struct PyScene {
    SceneDesc desc;
    std::string name;  ///< The file, or "<dict>".
    std::string yaml;  ///< The text a dict became (what error lines count in); empty for files.
};

void warn_all(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1);
}

// The YAML text's line `line` (1-based), for errors in a scene made from a dict.
std::string text_line(const std::string& text, int line) {
    std::istringstream in(text);
    std::string s;
    for (int i = 0; i < line && std::getline(in, s); ++i) {}
    return s;
}

// A dict has no lines: an error in a scene made from one shows the line of its text (Scene.yaml).
[[noreturn]] void rethrow_with_line(const PyScene& scene, const Error& e) {
    if (scene.yaml.empty() || e.loc().file != scene.name || e.loc().line <= 0) throw e;
    throw Error(e.loc(), e.message() + "\n    " + std::to_string(e.loc().line) + " | " +
                             text_line(scene.yaml, e.loc().line));
}

// Builds without the GIL (big meshes take a while), then passes on the warnings.
BuiltScene build(const PyScene& scene, RenderArgs args) {
    BuiltScene built;
    args.scene = scene.name;
    {
        py::gil_scoped_release release;
        try {
            built = build_as_rendered(scene.desc, args);
        } catch (const Error& e) {
            rethrow_with_line(scene, e);
        }
    }
    warn_all(built.warnings);
    return built;
}

py::array_t<float> to_array(const Film& film) {
    py::array_t<float> a({film.height(), film.width(), 3});
    float* out = a.mutable_data();
    for (const Color& c : film.pixels()) {
        *out++ = c.r;
        *out++ = c.g;
        *out++ = c.b;
    }
    return a;
}

Film to_film(const py::array_t<float, py::array::c_style | py::array::forcecast>& a) {
    if (a.ndim() != 3 || a.shape(2) != 3)
        throw py::value_error("expected an array of shape (height, width, 3)");
    Film film(int(a.shape(1)), int(a.shape(0)));
    const float* in = a.data();
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x, in += 3) film.at(x, y) = Color(in[0], in[1], in[2]);
    return film;
}

int thread_count(int threads) { return threads > 0 ? threads : hardware_threads(); }

py::array_t<float> render(const PyScene& scene, const RenderArgs& o, int threads,
                          const py::object& progress) {
    BuiltScene built = build(scene, o);
    const Scene& s = *built.scene;
    RenderState state(s.camera.width(), s.camera.height());
    const int total = render_pass_count(s);
    // Between passes, with the GIL: Ctrl-C (Python's SIGINT handler raises KeyboardInterrupt
    // only where Python code runs) and the progress callback, which may raise or return False.
    std::optional<py::error_already_set> raised;
    auto between_passes = [&](const RenderState& st) {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
            raised.emplace();
            return true;
        }
        if (progress.is_none()) return false;
        try {
            py::object r = progress(st.passes, total);
            return r.ptr() == Py_False;
        } catch (py::error_already_set& e) {
            raised.emplace(std::move(e));
            return true;
        }
    };
    {
        py::gil_scoped_release release;
        render_progressively(s, state, thread_count(threads), between_passes);
    }
    if (raised) throw *raised;
    return to_array(linear_image(s, state, built.tone.exposure));
}

py::object explain(const PyScene& scene, int x, int y, int sample, const RenderArgs& o) {
    BuiltScene built = build(scene, o);
    std::string json;
    {
        py::gil_scoped_release release;
        PixelExplanation e = explain_pixel(*built.scene, x, y, sample);
        json = explanation_json(*built.scene, scene.name, x, y, sample, e);
    }
    return py::module_::import("json").attr("loads")(json);
}

py::array_t<float> aov(const PyScene& scene, const std::string& name, int threads,
                       const RenderArgs& o) {
    AovKind kind;
    if (!parse_aov_kind(name, &kind))
        throw py::value_error("unknown AOV '" + name + "' (known: " + aov_names() + ")");
    if (kind == AovKind::BvhNodes && o.accel.rfind("bvh", 0) != 0)
        throw py::value_error("bvh_nodes counts the nodes of Lucent's BVH: it needs accel='bvh'");
    BuiltScene built = build(scene, o);
    Film film(0, 0);
    {
        py::gil_scoped_release release;
        film = aov_values(render_aovs(*built.scene, kind == AovKind::BvhNodes,
                                      thread_count(threads)),
                          kind);
    }
    return to_array(film);
}

PyScene scene_from_dict(const py::dict& d) {
    // JSON is YAML: the dict goes through the scene reader as the files do, one key a line so
    // that an error's line points at the key. NumPy values become lists and numbers.
    py::object to_list = py::cpp_function([](py::object o) { return o.attr("tolist")(); });
    PyScene scene;
    scene.name = "<dict>";
    scene.yaml = py::str(py::module_::import("json").attr("dumps")(d, py::arg("indent") = 2,
                                                                   py::arg("default") = to_list));
    std::vector<std::string> warnings;
    try {
        scene.desc = parse_yaml_scene(scene.yaml, scene.name, &warnings);
    } catch (const Error& e) {
        rethrow_with_line(scene, e);
    }
    warn_all(warnings);
    return scene;
}

PyScene load(const std::string& path, const std::string& nff_colors) {
    PyScene scene;
    scene.name = path;
    std::vector<std::string> warnings;
    scene.desc =
        load_scene(path, &warnings, nff_colors == "linear" ? NffColors::Linear : NffColors::Srgb);
    warn_all(warnings);
    return scene;
}

}  // namespace

PYBIND11_MODULE(lucent, m) {
    m.doc() = "Lucent, a Whitted, distribution and path tracer: scenes, renders as NumPy arrays, "
              "the ray tree of any pixel";
    m.attr("__version__") = LUCENT_VERSION;

    // lucent.Error: bad input, with the place it came from (file, line) as attributes.
    static py::exception<Error> error(m, "Error", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Error& e) {
            std::string what = e.loc().to_string() + ": error: " + e.message();
            py::object value = py::handle(error.ptr())(what);
            value.attr("file") = e.loc().file;
            value.attr("line") = e.loc().line;
            value.attr("message") = e.message();
            PyErr_SetObject(error.ptr(), value.ptr());
        }
    });

    py::class_<PyScene>(m, "Scene", "A scene: read from a file by lucent.load, or made from a "
                                    "dict of the YAML schema (docs/scene-format.md)")
        .def(py::init(&scene_from_dict), py::arg("description"))
        .def_property_readonly("width", [](const PyScene& s) { return s.desc.camera.width; })
        .def_property_readonly("height", [](const PyScene& s) { return s.desc.camera.height; })
        .def_property_readonly("source", [](const PyScene& s) { return s.name; })
        .def_property_readonly("yaml", [](const PyScene& s) { return s.yaml; },
                               "The YAML text a dict became (error lines count in it)")
        .def("__repr__", [](const PyScene& s) {
            return "<lucent.Scene " + s.name + ", " + std::to_string(s.desc.camera.width) + " x " +
                   std::to_string(s.desc.camera.height) + ">";
        });

    m.def("load", &load, py::arg("path"), py::arg("nff_colors") = "srgb",
          "Reads a scene (.yaml, .nff) or a mesh (.obj, .ply, .stl, .gltf, .glb)");

    // The options that change the image, as the command line's flags.
    auto options = [](std::optional<int> spp, std::optional<std::string> integrator,
                      std::optional<int> width, std::optional<int> height, std::optional<int> seed,
                      std::optional<std::string> sampler, std::optional<std::string> filter,
                      std::optional<int> max_depth, std::string accel) {
        RenderArgs args;
        args.spp = spp;
        args.integrator = integrator;
        args.width = width;
        args.height = height;
        args.seed = seed;
        args.sampler = sampler;
        args.filter = filter;
        args.max_depth = max_depth;
        args.accel = accel;
        return args;
    };
    m.def(
        "render",
        [options](const PyScene& scene, std::optional<int> spp,
                  std::optional<std::string> integrator, std::optional<int> width,
                  std::optional<int> height, std::optional<int> seed,
                  std::optional<std::string> sampler, std::optional<std::string> filter,
                  std::optional<int> max_depth, std::string accel, int threads,
                  py::object progress) {
            return render(scene,
                          options(spp, integrator, width, height, seed, sampler, filter,
                                  max_depth, accel),
                          threads, progress);
        },
        py::arg("scene"), py::kw_only(), py::arg("spp") = py::none(),
        py::arg("integrator") = py::none(), py::arg("width") = py::none(),
        py::arg("height") = py::none(), py::arg("seed") = py::none(),
        py::arg("sampler") = py::none(), py::arg("filter") = py::none(),
        py::arg("max_depth") = py::none(), py::arg("accel") = "bvh", py::arg("threads") = 0,
        py::arg("progress") = py::none(),
        "Renders the scene: a float32 array (height, width, 3) of linear RGB, the values "
        "`lucent render -o X.pfm` writes. progress(passes_done, passes_total) is called between "
        "passes; returning False stops there. Ctrl-C raises KeyboardInterrupt at the end of the "
        "pass.");
    m.def(
        "explain",
        [options](const PyScene& scene, int x, int y, int sample, std::optional<int> spp,
                  std::optional<std::string> integrator, std::optional<int> width,
                  std::optional<int> height, std::optional<int> seed,
                  std::optional<std::string> sampler, std::optional<std::string> filter,
                  std::optional<int> max_depth, std::string accel) {
            return explain(scene, x, y, sample,
                           options(spp, integrator, width, height, seed, sampler, filter,
                                   max_depth, accel));
        },
        py::arg("scene"), py::arg("x"), py::arg("y"), py::kw_only(), py::arg("sample") = 0,
        py::arg("spp") = py::none(), py::arg("integrator") = py::none(),
        py::arg("width") = py::none(), py::arg("height") = py::none(),
        py::arg("seed") = py::none(), py::arg("sampler") = py::none(),
        py::arg("filter") = py::none(), py::arg("max_depth") = py::none(),
        py::arg("accel") = "bvh",
        "The ray tree of sample `sample` of pixel (x, y), as `lucent explain --json` prints it");
    m.def(
        "aov",
        [options](const PyScene& scene, const std::string& name, std::optional<int> width,
                  std::optional<int> height, std::string accel, int threads) {
            return aov(scene, name, threads,
                       options({}, {}, width, height, {}, {}, {}, {}, accel));
        },
        py::arg("scene"), py::arg("name"), py::kw_only(), py::arg("width") = py::none(),
        py::arg("height") = py::none(), py::arg("accel") = "bvh", py::arg("threads") = 0,
        "A debug image (depth, normal, albedo, object, material, hits, ray_depth, bvh_nodes, "
        "acne): its raw values, as `lucent render --aov NAME` writes them to .pfm");
    m.def(
        "write",
        [](const std::string& path,
           const py::array_t<float, py::array::c_style | py::array::forcecast>& image,
           float exposure, const std::string& tonemap) {
            Film film = to_film(image);
            ToneMapSettings settings;
            settings.op = tonemap;
            settings.exposure = exposure;
            py::gil_scoped_release release;
            write_developed_image(film, path, settings);
        },
        py::arg("path"), py::arg("image"), py::kw_only(), py::arg("exposure") = 0.0f,
        py::arg("tonemap") = "clamp",
        "Writes a linear image by its extension, atomically: .png, .jpg, .ppm developed by the "
        "tone operator, .pfm, .exr linear (times 2^exposure)");
    m.def(
        "read", [](const std::string& path) { return to_array(read_image(path)); },
        py::arg("path"), "Reads an image (.png, .ppm decoded to linear; .pfm, .exr) as an array");
}
