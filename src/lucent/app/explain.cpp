// SPDX-License-Identifier: MIT
// Prints the rays of one pixel sample the way the lecture draws them: the eye ray, its hit, the
// shadow rays to the lights and the reflected and transmitted rays, each with the numbers that
// produced the pixel, which is checked against the rendered value.
#include "lucent/app/explain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>

#include "lucent/app/json.h"
#include "lucent/core/error.h"
#include "lucent/io/file_io.h"
#include "lucent/render/distribution.h"
#include "lucent/render/ray_tree.h"
#include "lucent/scene/build_scene.h"

namespace lucent {
namespace {

std::string num(float v) { return fmt::format("{:.6g}", v); }
std::string vec(float x, float y, float z) {
    return "(" + num(x) + ", " + num(y) + ", " + num(z) + ")";
}
std::string vec(const Point3f& p) { return vec(p.x, p.y, p.z); }
std::string vec(const Vector3f& v) { return vec(v.x, v.y, v.z); }
std::string vec(const Normal3f& n) { return vec(n.x, n.y, n.z); }
std::string vec(const Color& c) { return vec(c.r, c.g, c.b); }
Json jvec(float x, float y, float z) {
    return Json::array({json_float(x), json_float(y), json_float(z)});
}
Json jvec(const Point3f& p) { return jvec(p.x, p.y, p.z); }
Json jvec(const Vector3f& v) { return jvec(v.x, v.y, v.z); }
Json jvec(const Normal3f& n) { return jvec(n.x, n.y, n.z); }
Json jvec(const Color& c) { return jvec(c.r, c.g, c.b); }

std::string shape_name(const Scene& scene, const SurfaceHit& hit) {
    int shape = scene.shape_of(hit);
    if (shape < 0 || shape >= int(scene.shape_info.size())) return "a shape";
    return scene.shape_name(shape);
}

std::string material_name(const Scene& scene, int material) {
    if (material >= 0 && material < int(scene.material_names.size()))
        return scene.material_names[material];
    return "#" + std::to_string(material);
}

std::string light_name(const Scene& scene, int light) {
    if (light >= 0 && light < int(scene.light_names.size())) return scene.light_names[light];
    if (light >= 0 && light == scene.environment_choice()) return scene.environment_name;
    if (light < 0) return "an emitter that is not a sampled light";
    return "light " + std::to_string(light);
}

// How far the next rays start from the hit point: p_error along the geometric normal.
float spawn_offset(const SurfaceHit& hit) { return hit.p_error; }

// The lobe of a BSDF sample in words: "reflection, diffuse".
std::string lobe_name(uint32_t flags) {
    std::string s = flags & kBsdfTransmission ? "transmission" : "reflection";
    if (flags & kBsdfSpecular)
        s += ", specular";
    else if (flags & kBsdfGlossy)
        s += ", glossy";
    else if (flags & kBsdfDiffuse)
        s += ", diffuse";
    return s;
}

// What the path tracer did where this segment ended.
void path_text(const Scene& scene, const RayNode& n, const std::string& pad, std::string& out) {
    const PathRecord& p = n.path;
    if (p.emission && !n.has_hit && p.emitted.is_black())
        out += fmt::format("{}    the background is black: adds nothing\n", pad);
    else if (p.emission)
        out += fmt::format("{}    emits {} from {}, MIS weight {}: adds {}\n", pad, vec(p.emitted),
                           light_name(scene, p.emission_light), num(p.emission_weight),
                           vec(p.emission_contribution));
    if (p.vertex)
        out += fmt::format("{}    BSDF {}, path throughput {}\n", pad, p.bsdf, vec(p.throughput));
    if (p.light_sample) {
        std::string target =
            p.sample.infinite ? "direction " + vec(p.sample.wi) : "point " + vec(p.sample.target);
        out += fmt::format(
            "{}    light sample: {} (chosen with probability {}), {}, pdf {}{}: {}"
            "\n",
            pad, light_name(scene, p.light), num(p.light_pmf), target, num(p.sample.pdf),
            p.sample.delta ? " (a delta light)" : "",
            !p.light_traced   ? std::string("no shadow ray (the light is behind the surface, or "
                                            "the BSDF sends nothing its way)")
            : p.light_visible ? fmt::format("visible, MIS weight {}, adds {}", num(p.light_weight),
                                            vec(p.light_contribution))
                              : std::string("blocked"));
    }
    if (p.scattered)
        out += fmt::format("{}    BSDF sample: direction {} ({}), f {}, pdf {}; throughput {}\n",
                           pad, vec(p.direction), lobe_name(p.scatter.flags), vec(p.scatter.f),
                           num(p.scatter.pdf), vec(p.throughput_after));
    if (p.roulette)
        out += fmt::format("{}    Russian roulette: ends the path with probability {}: {}\n", pad,
                           num(p.roulette_q),
                           p.survived ? "survives, throughput divided by " + num(1 - p.roulette_q)
                                      : std::string("the path ends here"));
}

void text_node(const Scene& scene, const std::vector<RayNode>& nodes, int index, int indent,
               std::string& out) {
    const RayNode& n = nodes[index];
    std::string pad(indent, ' ');
    out += fmt::format("{}[{}] {} ray, depth {}, from {} along {}, weight {}\n", pad, index + 1,
                       ray_kind_name(n.kind), n.depth, vec(n.ray.o), vec(n.ray.d), vec(n.weight));
    if (!n.has_hit) {
        if (n.is_path) {
            out += fmt::format("{}    misses everything\n", pad);
            path_text(scene, n, pad, out);
        } else {
            out += fmt::format("{}    misses everything: background {}\n", pad, vec(n.radiance));
        }
        return;
    }
    const SurfaceHit& h = n.hit;
    out += fmt::format("{}    hits {}, material '{}', at t = {}\n", pad, shape_name(scene, h),
                       material_name(scene, h.material), num(h.t));
    std::string side = h.front_face ? "front face" : "back face";
    if (scene.materials[h.material].is_transmissive())
        side += n.entering ? ", entering" : ", leaving";
    out += fmt::format("{}    point {}, normal {} ({}), next rays start {} off the surface\n", pad,
                       vec(h.p), vec(n.normal), side, num(spawn_offset(h)));
    if (n.is_path) path_text(scene, n, pad, out);
    for (const ShadowRecord& s : n.shadows) {
        std::string what;
        if (!s.traced)
            what = "the surface faces away: no shadow ray";
        else if (s.visible.is_black())
            what = "blocked";
        else if (s.visible == Color(1))
            what = "visible, adds " + vec(s.contribution);
        else
            what = "partly visible " + vec(s.visible) + " (through transparent surfaces), adds " +
                   vec(s.contribution);
        std::string target = s.sample.infinite ? "direction " + vec(s.sample.wi)
                                               : "point " + vec(s.sample.target);
        out += fmt::format("{}    shadow ray to {} ({}): {}\n", pad, light_name(scene, s.light),
                           target, what);
    }
    for (int child : n.children) text_node(scene, nodes, child, indent + 4, out);
    if (n.shaded)
        out += fmt::format("{}    I = local {} + kr {} x I_reflected {} + kt {} x I_transmitted {}"
                           "\n{}      = {}\n",
                           pad, vec(n.local), vec(n.kr), vec(n.reflected), vec(n.kt),
                           vec(n.transmitted), pad, vec(n.radiance));
}

Json json_node(const Scene& scene, const std::vector<RayNode>& nodes, int index) {
    const RayNode& n = nodes[index];
    Json j;
    j["kind"] = ray_kind_name(n.kind);
    j["depth"] = n.depth;
    j["origin"] = jvec(n.ray.o);
    j["direction"] = jvec(n.ray.d);
    j["t_min"] = json_float(n.ray.t_min);
    j["t_max"] = json_float(n.ray.t_max);
    j["time"] = json_float(n.ray.time);
    j["weight"] = jvec(n.weight);
    if (n.has_hit) {
        const SurfaceHit& h = n.hit;
        j["hit"] = {{"shape", shape_name(scene, h)},
                    {"shape_index", scene.shape_of(h)},
                    {"material", material_name(scene, h.material)},
                    {"t", json_float(h.t)},
                    {"point", jvec(h.p)},
                    {"normal", jvec(n.normal)},
                    {"geometric_normal", jvec(h.ng)},
                    {"front_face", h.front_face},
                    {"entering", n.entering},
                    {"spawn_offset", json_float(spawn_offset(h))}};
    } else {
        j["hit"] = nullptr;
    }
    Json shadows = Json::array();
    for (const ShadowRecord& s : n.shadows)
        shadows.push_back({{"light", light_name(scene, s.light)},
                           {"light_index", s.light},
                           {"target", s.sample.infinite ? Json(nullptr) : jvec(s.sample.target)},
                           {"direction", jvec(s.sample.wi)},
                           {"traced", s.traced},
                           {"visible", jvec(s.visible)},
                           {"contribution", jvec(s.contribution)}});
    j["shadows"] = std::move(shadows);
    if (n.shaded) {
        j["local"] = jvec(n.local);
        j["kr"] = jvec(n.kr);
        j["reflected"] = jvec(n.reflected);
        j["kt"] = jvec(n.kt);
        j["transmitted"] = jvec(n.transmitted);
    }
    if (n.is_path) {
        const PathRecord& p = n.path;
        Json path = Json::object();
        if (p.emission)
            path["emission"] = {{"light", light_name(scene, p.emission_light)},
                                {"light_index", p.emission_light},
                                {"radiance", jvec(p.emitted)},
                                {"mis_weight", json_float(p.emission_weight)},
                                {"contribution", jvec(p.emission_contribution)}};
        if (p.vertex) {
            path["bsdf"] = p.bsdf;
            path["throughput"] = jvec(p.throughput);
        }
        if (p.light_sample)
            path["light_sample"] = {
                {"light", light_name(scene, p.light)},
                {"light_index", p.light},
                {"pmf", json_float(p.light_pmf)},
                {"target", p.sample.infinite ? Json(nullptr) : jvec(p.sample.target)},
                {"direction", jvec(p.sample.wi)},
                {"pdf", json_float(p.sample.pdf)},
                {"delta", p.sample.delta},
                {"radiance", jvec(p.sample.L)},
                {"traced", p.light_traced},
                {"visible", p.light_visible},
                {"mis_weight", json_float(p.light_weight)},
                {"contribution", jvec(p.light_contribution)}};
        if (p.scattered)
            path["scatter"] = {{"direction", jvec(p.direction)},
                               {"lobe", lobe_name(p.scatter.flags)},
                               {"f", jvec(p.scatter.f)},
                               {"pdf", json_float(p.scatter.pdf)},
                               {"throughput", jvec(p.throughput_after)}};
        if (p.roulette) path["roulette"] = {{"q", json_float(p.roulette_q)}, {"survived", p.survived}};
        j["path"] = std::move(path);
    }
    j["radiance"] = jvec(n.radiance);
    Json children = Json::array();
    for (int child : n.children) children.push_back(json_node(scene, nodes, child));
    j["children"] = std::move(children);
    return j;
}

Json ray_tree(const Scene& scene, const std::vector<RayNode>& nodes) {
    return nodes.empty() ? Json(nullptr) : json_node(scene, nodes, 0);
}

}  // namespace

std::string ray_tree_text(const Scene& scene, const std::vector<RayNode>& nodes) {
    std::string out;
    if (!nodes.empty()) text_node(scene, nodes, 0, 0, out);
    return out;
}

std::string ray_tree_json(const Scene& scene, const std::vector<RayNode>& nodes) {
    return json_text(ray_tree(scene, nodes));
}

std::string ray_tree_svg(const Scene& scene, const std::vector<RayNode>& nodes) {
    // The side view: u runs along the eye ray (made perpendicular to the camera's up), v up.
    const Camera& cam = scene.camera;
    Point3f eye = nodes.empty() ? cam.eye() : nodes[0].ray.o;
    Vector3f v = cam.up();
    Vector3f along = nodes.empty() ? cam.forward() : nodes[0].ray.d;
    Vector3f u = along - v * dot(along, v);
    if (length(u) < 1e-6f) u = cam.forward() - v * dot(cam.forward(), v);
    u = normalize(u);
    auto project = [&](const Point3f& p) {
        return Point2f(dot(p - eye, u), dot(p - eye, v));
    };
    // The drawing's extent: every ray end, plus a margin.
    float lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
    auto extend = [&](const Point3f& p) {
        Point2f q = project(p);
        lo_x = std::min(lo_x, q.x), hi_x = std::max(hi_x, q.x);
        lo_y = std::min(lo_y, q.y), hi_y = std::max(hi_y, q.y);
    };
    // Shadow rays head for lights that may be far away: they run off the drawing's edge
    // rather than shrink the rest.
    for (const RayNode& n : nodes) {
        extend(n.ray.o);
        if (n.has_hit) extend(n.hit.p);
    }
    float size = std::max({hi_x - lo_x, hi_y - lo_y, 1e-3f});
    float miss_length = 0.35f * size;
    for (const RayNode& n : nodes)
        if (!n.has_hit) extend(n.ray.at(miss_length));
    size = std::max({hi_x - lo_x, hi_y - lo_y, 1e-3f});
    float margin = 0.08f * size;
    lo_x -= margin, hi_x += margin, lo_y -= margin, hi_y += margin;
    const float width = 900, scale = width / (hi_x - lo_x);
    const float height = std::max(200.0f, (hi_y - lo_y) * scale);
    auto X = [&](const Point2f& q) { return (q.x - lo_x) * scale; };
    auto Y = [&](const Point2f& q) { return height - (q.y - lo_y) * scale; };
    std::string svg = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
        "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
        width, height + 40, width, height + 40);
    // The scene, seen from the side: spheres as circles, polygons and disks as outlines, meshes
    // as boxes (at most a few thousand, so that big scenes stay drawable).
    int drawn = 0;
    const int kMaxShapes = 3000;
    svg += "<g fill=\"#eeeeee\" stroke=\"#999999\" stroke-width=\"1\">\n";
    for (const Sphere& s : scene.shapes.spheres) {
        if (drawn++ >= kMaxShapes) break;
        Point2f c = project(s.center);
        svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\"/>\n", X(c), Y(c),
                           std::fabs(s.radius) * scale);
    }
    for (const Polygon& poly : scene.shapes.polygons) {
        if (drawn++ >= kMaxShapes) break;
        svg += "<polygon points=\"";
        for (uint32_t i = 0; i < poly.count; ++i) {
            Point2f q = project(scene.shapes.polygon_vertices[poly.first + i]);
            svg += fmt::format("{:.2f},{:.2f} ", X(q), Y(q));
        }
        svg += "\"/>\n";
    }
    // Disks as the outline of their rim; meshes as their placed bounding boxes (edges only).
    auto polyline = [&](const std::vector<Point3f>& points, bool closed) {
        svg += closed ? "<polygon points=\"" : "<polyline fill=\"none\" points=\"";
        for (const Point3f& p : points) {
            Point2f q = project(p);
            svg += fmt::format("{:.2f},{:.2f} ", X(q), Y(q));
        }
        svg += "\"/>\n";
    };
    for (const Disk& d : scene.shapes.disks) {
        if (drawn++ >= kMaxShapes) break;
        std::vector<Point3f> rim;
        for (int i = 0; i < 48; ++i) {
            float a = 2 * kPi * i / 48;
            rim.push_back(d.center + (d.u * std::cos(a) + d.v * std::sin(a)) * d.radius);
        }
        polyline(rim, true);
    }
    svg += "</g>\n<g stroke=\"#bbbbbb\" stroke-width=\"1\">\n";
    for (const MeshInstance& inst : scene.shapes.instances) {
        if (drawn++ >= kMaxShapes) break;
        Bounds3f b = scene.shapes.meshes[inst.mesh].bounds();
        if (b.empty()) continue;
        auto corner = [&](int i) {
            return inst.world_from_object(Point3f(i & 1 ? b.max.x : b.min.x,
                                                  i & 2 ? b.max.y : b.min.y,
                                                  i & 4 ? b.max.z : b.min.z));
        };
        for (int i = 0; i < 8; ++i)
            for (int bit : {1, 2, 4})
                if (!(i & bit)) polyline({corner(i), corner(i | bit)}, false);
    }
    svg += "</g>\n";
    // The rays: eye black, reflected blue, transmitted green, shadow orange (red when blocked).
    auto line = [&](const Point3f& a, const Point3f& b, const char* colour, const char* dash,
                    float w) {
        Point2f p = project(a), q = project(b);
        svg += fmt::format(
            "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" "
            "stroke-width=\"{}\"{}/>\n",
            X(p), Y(p), X(q), Y(q), colour, w,
            *dash ? fmt::format(" stroke-dasharray=\"{}\"", dash) : std::string());
    };
    for (size_t i = 0; i < nodes.size(); ++i) {
        const RayNode& n = nodes[i];
        for (const ShadowRecord& s : n.shadows) {
            if (!n.has_hit || !s.traced) continue;
            Point3f end = s.sample.infinite ? n.hit.p + s.sample.wi * miss_length : s.sample.target;
            line(n.hit.p, end, s.visible.is_black() ? "#d62728" : "#ff7f0e", "6,4", 1.2f);
        }
        const char* colour = n.kind == RayKind::Camera      ? "#000000"
                             : n.kind == RayKind::Reflected ? "#1f77b4"
                                                            : "#2ca02c";
        Point3f end = n.has_hit ? n.hit.p : n.ray.at(miss_length);
        line(n.ray.o, end, colour, n.has_hit ? "" : "2,3", 2);
        Point2f label = project(n.ray.at(0.5f * (n.has_hit ? n.hit.t : miss_length)));
        svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" fill=\"{}\">[{}]</text>\n",
                           X(label) + 4, Y(label) - 4, colour, i + 1);
        if (n.has_hit) {
            Point2f p = project(n.hit.p);
            svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n", X(p),
                               Y(p), colour);
            line(n.hit.p, n.hit.p + to_vector(n.normal) * (0.06f * size), "#9467bd", "", 1.5f);
        }
    }
    svg += fmt::format(
        "<text x=\"10\" y=\"{:.0f}\">side view: [n] ray n of the tree; black eye, blue "
        "reflected, green transmitted, orange shadow (red: blocked), purple normals, dotted: "
        "left the scene</text>\n</svg>\n",
        height + 25);
    return svg;
}

PixelExplanation explain_pixel(const Scene& scene, int x, int y, int sample_index) {
    const Camera& cam = scene.camera;
    if (x < 0 || y < 0 || x >= cam.width() || y >= cam.height())
        throw std::invalid_argument(fmt::format("pixel ({}, {}) is outside the {} x {} image", x,
                                                y, cam.width(), cam.height()));
    SamplingPlan plan = make_sampling_plan(scene.settings);
    if (plan.estimator->photons)
        // A pixel's SPPM value is every photon that landed near its visible points: no tree.
        throw std::invalid_argument("explain follows one sample's ray tree, and an sppm pixel is "
                                    "made of photons from the whole scene: explain it with "
                                    "--integrator path or whitted");
    if (sample_index < 0 || sample_index >= plan.max_spp)
        throw std::invalid_argument(fmt::format("sample {} does not exist (the pixel has {})",
                                                sample_index, plan.max_spp));
    PixelExplanation e;
    RayStats stats;
    RayTreeRecorder tree;
    Sampler sampler(plan.sampler, plan.spp, plan.seed);
    e.sample = trace_pixel_sample(scene, plan, sampler, x, y, sample_index, &e.film, stats, &tree);
    e.pixel = render_one_pixel(scene, x, y, stats);
    e.nodes = tree.nodes();
    e.how = fmt::format("{}, {} sample{} per pixel, {} filter", plan.estimator->name, plan.spp,
                        plan.spp == 1 ? "" : "s", filter_name(plan.filter.kind));
    if (scene.settings.integrator == "path")
        e.how += fmt::format(", at most {} segments, roulette from segment {}",
                             scene.settings.max_depth, scene.settings.rr_depth);
    if (plan.adaptive_threshold > 0) e.how += fmt::format(", adaptive up to {}", plan.max_spp);
    return e;
}

Json explanation_document(const Scene& scene, const std::string& scene_name, int x, int y,
                          int sample, const PixelExplanation& e) {
    Json j;
    j["scene"] = scene_name;
    j["pixel"] = {x, y};
    j["sample"] = sample;
    j["film_position"] = {json_float(e.film.x), json_float(e.film.y)};
    j["sampling"] = e.how;
    j["sample_color"] = jvec(e.sample);
    j["pixel_color"] = jvec(e.pixel);
    j["tree"] = ray_tree(scene, e.nodes);
    return j;
}

std::string explanation_json(const Scene& scene, const std::string& scene_name, int x, int y,
                             int sample, const PixelExplanation& e) {
    return json_text(explanation_document(scene, scene_name, x, y, sample, e));
}

int run_explain(const ExplainArgs& args) {
    std::unique_ptr<Scene> scene;
    try {
        if (!args.svg.empty()) check_output_path(args.svg);
    } catch (const Error& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitUsage;
    }
    try {
        std::vector<std::string> warnings;
        SceneDesc desc = load_scene_as_rendered(args.render, &warnings);
        scene = build_scene(std::move(desc), accel_kind(args.render.accel));
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
        return kExitBadInput;
    }
    PixelExplanation e;
    try {
        e = explain_pixel(*scene, args.x, args.y, args.sample);
    } catch (const std::invalid_argument& error) {
        std::fprintf(stderr, "lucent: error: %s\n", error.what());
        return kExitUsage;
    }
    if (args.json) {
        std::fputs(explanation_json(*scene, args.render.scene, args.x, args.y, args.sample, e).c_str(),
                   stdout);
    } else {
        const Camera& cam = scene->camera;
        std::printf("pixel (%d, %d) of %s, %d x %d, %s\n", args.x, args.y,
                    args.render.scene.c_str(), cam.width(), cam.height(), e.how.c_str());
        std::printf("sample %d goes through image position (%s, %s)\n\n", args.sample,
                    num(e.film.x).c_str(), num(e.film.y).c_str());
        std::fputs(ray_tree_text(*scene, e.nodes).c_str(), stdout);
        std::printf("\nsample colour %s\n", vec(e.sample).c_str());
        std::printf("pixel colour  %s (the rendered pixel: every sample within the filter's "
                    "reach)\n",
                    vec(e.pixel).c_str());
    }
    if (!args.svg.empty()) {
        try {
            write_file_atomically(args.svg, ray_tree_svg(*scene, e.nodes));
        } catch (const Error& error) {
            std::fprintf(stderr, "lucent: error: %s\n", error.what());
            return kExitUsage;
        }
    }
    return 0;
}

}  // namespace lucent
