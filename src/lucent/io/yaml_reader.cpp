// SPDX-License-Identifier: MIT
// YAML scenes through yaml-cpp: typed lookups that report file:line, and warnings for keys that
// nothing read (a misspelt key should never be silently ignored).
#include "lucent/io/yaml_reader.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "lucent/bsdf/bsdf.h"
#include "lucent/geometry/polygon.h"
#include "lucent/io/file_io.h"
#include "lucent/io/number_words.h"
#include "lucent/render/estimator.h"
#include "lucent/render/tonemap.h"

namespace lucent {
namespace {

class YamlParser {
public:
    YamlParser(std::string file, std::vector<std::string>* warnings,
               std::vector<std::string> include_stack = {})
        : m_file(std::move(file)), m_warnings(warnings), m_include_stack(std::move(include_stack)) {
        m_include_stack.push_back(canonical_or_same(m_file));
    }

    /// Parses an included file's entities into desc (everything but the camera and settings).
    void parse_into(const std::string& text, SceneDesc& desc) {
        YAML::Node root = load(text);
        if (!root.IsMap()) fail(root, "an included file must be a map of lights, materials and shapes");
        Keys keys(*this, root, "included scene");
        parse_entities(keys, desc);
    }

    SceneDesc parse(const std::string& text, std::optional<double> frame) {
        YAML::Node root = load(text);
        SceneDesc desc;
        desc.source = m_file;
        if (!root.IsMap()) fail(root, "a scene must be a map with camera, lights, materials and shapes");
        Keys keys(*this, root, "scene");
        // First, as every key is evaluated at the frame.
        if (auto n = keys.get("animation")) parse_animation(n, desc.animation);
        desc.animation.frame = frame ? *frame : desc.animation.first;
        if (auto n = keys.get("camera")) {
            parse_camera(n, desc.camera, desc.animation);
        } else {
            fail(root, "the scene has no 'camera'");
        }
        if (auto n = keys.get("background")) desc.background = color(n);
        if (auto n = keys.get("environment")) parse_environment(n, desc);
        if (auto n = keys.get("sky")) {
            if (keys.get("environment"))
                fail(n, "give 'environment' (a map) or 'sky', not both: each is the light from "
                        "outside the scene");
            parse_sky(n, desc);
        }
        if (desc.environment.kind != EnvironmentDesc::Kind::None && keys.get("background"))
            fail(keys.get("background"),
                 "'background' is the constant environment: with an environment map or a sky, "
                 "leave it out");
        if (auto n = keys.get("ambient")) {
            desc.ambient = color(n);
            desc.ambient_set = true;
            desc.ambient_loc = loc(n);
        }
        if (auto n = keys.get("render")) {
            Keys r(*this, n, "render");
            if (auto v = r.get("max_depth")) desc.settings.max_depth = integer(v, 1, 1000);
            if (auto v = r.get("min_weight")) desc.settings.min_weight = number(v, 0, 1);
            if (auto v = r.get("spd_rules")) desc.settings.spd_rules = boolean(v);
            RenderSettings& st = desc.settings;
            if (auto v = r.get("spp")) st.spp = integer(v, 1, 1 << 20);
            if (auto v = r.get("sampler")) {
                st.sampler = string(v);
                if (st.sampler != "independent" && st.sampler != "stratified" &&
                    st.sampler != "sobol")
                    fail(v, "unknown sampler '" + st.sampler +
                                "' (known: independent, stratified, sobol)");
            }
            if (auto v = r.get("seed")) st.seed = static_cast<uint32_t>(integer(v, 0, 1 << 30));
            if (auto v = r.get("filter")) {
                st.filter = string(v);
                if (st.filter != "box" && st.filter != "tent" && st.filter != "gaussian" &&
                    st.filter != "mitchell")
                    fail(v, "unknown filter '" + st.filter +
                                "' (known: box, tent, gaussian, mitchell)");
            }
            if (auto v = r.get("filter_radius")) st.filter_radius = number(v, 0.01f, 16);
            if (auto v = r.get("adaptive")) st.adaptive_threshold = number(v, 0, 100);
            if (auto v = r.get("max_spp")) st.max_spp = integer(v, 1, 1 << 20);
            if (auto v = r.get("light_radius")) st.light_radius = number(v, 0);
            if (auto v = r.get("integrator")) {
                st.integrator = string(v);
                if (!find_estimator(st.integrator))
                    fail(v, "unknown integrator '" + st.integrator +
                                "' (known: " + estimator_names() + ")");
            }
            if (auto v = r.get("clamp")) st.clamp = number(v, 0);
            if (auto v = r.get("rr_depth")) st.rr_depth = integer(v, 1, 1000);
            if (auto v = r.get("polygon_test")) st.polygon_test = polygon_test(v);
            if (auto v = r.get("photons")) st.photons = integer(v, 1, 1 << 30);
            if (auto v = r.get("sppm_radius")) {
                st.sppm_radius = number(v);
                if (!(st.sppm_radius > 0) || !std::isfinite(st.sppm_radius))
                    fail(v, "sppm_radius must be a positive length, got " + show(v));
            }
            if (auto v = r.get("sppm_alpha")) {
                st.sppm_alpha = number(v);
                if (!(st.sppm_alpha > 0 && st.sppm_alpha < 1))
                    fail(v, "sppm_alpha must be in (0, 1), got " + show(v));
            }
        }
        if (auto n = keys.get("tonemap")) parse_tonemap(n, desc.tonemap);
        parse_entities(keys, desc);
        return desc;
    }

private:
    static std::string canonical_or_same(const std::string& path) {
        std::error_code ec;
        auto c = std::filesystem::weakly_canonical(path, ec);
        return ec ? path : c.string();
    }

    YAML::Node load(const std::string& text) const {
        try {
            return YAML::Load(text);
        } catch (const YAML::ParserException& e) {
            throw Error(SourceLoc{m_file, e.mark.line + 1, e.mark.column + 1}, e.msg);
        }
    }

    /// A path written in this file, relative to this file's folder (absolute paths stay).
    std::string resolve(const std::string& path) const {
        std::filesystem::path p(path);
        if (p.is_absolute()) return path;
        return (std::filesystem::path(m_file).parent_path() / p).lexically_normal().string();
    }

    template <typename K>
    void parse_entities(K& keys, SceneDesc& desc) {
        if (auto inc = keys.get("include")) {
            std::vector<YAML::Node> files;
            if (inc.IsScalar()) {
                files.push_back(inc);
            } else {
                files = list(inc, "include");
            }
            for (const YAML::Node& f : files) include(f, desc);
        }
        for (const YAML::Node& n : list(keys.get("textures"), "textures")) parse_texture(n, desc);
        for (const YAML::Node& n : list(keys.get("materials"), "materials")) parse_material(n, desc);
        for (const YAML::Node& n : list(keys.get("lights"), "lights")) parse_light(n, desc);
        for (const YAML::Node& n : list(keys.get("shapes"), "shapes"))
            parse_shape(n, desc, Transform(), false);
    }

    void include(const YAML::Node& node, SceneDesc& desc) {
        std::string path = resolve(string(node));
        std::string canonical = canonical_or_same(path);
        for (const std::string& open : m_include_stack)
            if (open == canonical) fail(node, "include loop: '" + path + "' includes itself");
        if (m_include_stack.size() > 32) fail(node, "includes nested more than 32 deep");
        std::string text;
        try {
            text = read_text_file(path);
        } catch (const Error& e) {
            fail(node, std::string("cannot include: ") + e.what());
        }
        YamlParser child(path, m_warnings, m_include_stack);
        child.parse_into(text, desc);
    }

    /// One step of a transform as written: its kind and its numbers (translate, scale, euler: 3;
    /// rotate: the axis and the angle; look_at: from, at and up; matrix: 16, row by row).
    struct TransformStep {
        std::string kind;
        std::vector<float> args;
        YAML::Node node;
    };

    /// The steps of a transform (a single step or a list), read but not yet checked.
    std::vector<TransformStep> transform_steps(const YAML::Node& n) const {
        std::vector<YAML::Node> ops;
        if (n.IsSequence()) {
            for (const auto& e : n) ops.push_back(e);
        } else {
            ops.push_back(n);
        }
        std::vector<TransformStep> steps;
        for (const YAML::Node& op : ops) {
            if (!op.IsMap() || op.size() != 1)
                fail(op, "a transform step is a map with one key: translate, scale, rotate, "
                         "euler, look_at or matrix");
            TransformStep step{op.begin()->first.as<std::string>(), {}, op.begin()->second};
            const YAML::Node& v = step.node;
            auto add = [&](const auto& a) { step.args.insert(step.args.end(), {a.x, a.y, a.z}); };
            if (step.kind == "translate" || step.kind == "euler") {
                add(vector(v));
            } else if (step.kind == "scale") {
                add(v.IsScalar() ? Vector3f(number(v), number(v), number(v)) : vector(v));
            } else if (step.kind == "rotate") {
                if (!v.IsMap()) fail(v, "rotate takes {axis: [x, y, z], angle: degrees}");
                add(vector(v["axis"]));
                step.args.push_back(number(v["angle"]));
            } else if (step.kind == "look_at") {
                if (!v.IsMap()) fail(v, "look_at takes {from, at, up}");
                add(point(v["from"]));
                add(point(v["at"]));
                add(v["up"] ? vector(v["up"]) : Vector3f(0, 1, 0));
            } else if (step.kind == "matrix") {
                step.args = numbers(v, 16, "a matrix (16 numbers, row by row)");
            } else {
                fail(op, "unknown transform '" + step.kind +
                             "' (known: translate, scale, rotate, euler, look_at, matrix)");
            }
            steps.push_back(std::move(step));
        }
        return steps;
    }

    /// The transform of checked steps, applied in the order written; n is the whole transform.
    Transform compose(const std::vector<TransformStep>& steps, const YAML::Node& n) const {
        Transform t;
        for (const TransformStep& st : steps) {
            const std::vector<float>& a = st.args;
            const YAML::Node& v = st.node;
            Vector3f x(a[0], a[1], a[2]);
            Transform step;
            if (st.kind == "translate") {
                step = Transform::translate(x);
            } else if (st.kind == "scale") {
                if (x.x == 0 || x.y == 0 || x.z == 0) fail(v, "scale by zero flattens the object");
                step = Transform::scale(x.x, x.y, x.z);
            } else if (st.kind == "rotate") {
                if (length(x) == 0) fail(v, "rotation axis is zero");
                step = Transform::rotate(a[3], x);
            } else if (st.kind == "euler") {
                step = Transform::rotate_euler(x.x, x.y, x.z);
            } else if (st.kind == "look_at") {
                Point3f from(a[0], a[1], a[2]), at(a[3], a[4], a[5]);
                Vector3f up(a[6], a[7], a[8]);
                if (length(at - from) == 0 || length(cross(at - from, up)) == 0)
                    fail(v, "look_at needs distinct from and at, and up not along the view");
                step = Transform::look_at(from, at, up);
            } else {  // matrix
                Matrix4 mat, inv;
                for (int i = 0; i < 16; ++i) mat.m[i / 4][i % 4] = a[i];
                if (!invert(mat, &inv)) fail(v, "the matrix is singular (it flattens the object)");
                step = Transform(mat, inv);
            }
            t = step * t;  // later steps apply after earlier ones
        }
        Matrix4 check_inverse;
        if (!invert(t.matrix(), &check_inverse)) fail(n, "the transform is degenerate (singular)");
        return t;
    }

    /// A transform: a single operation or a list of them, applied in the order written.
    Transform transform(const YAML::Node& n) const { return compose(transform_steps(n), n); }

    /// `animation: {frames: [first, last], interpolation: linear | smooth}`.
    void parse_animation(const YAML::Node& n, AnimationDesc& a) {
        Keys k(*this, n, "animation");
        a.present = true;
        a.loc = loc(n);
        YAML::Node f = k.require("frames");
        if (!f.IsSequence() || f.size() != 2) fail(f, "frames must be [first, last], got " + show(f));
        a.first = integer(f[0], 0, 9999999);
        a.last = integer(f[1], 0, 9999999);
        if (a.last < a.first) fail(f, fmt::format("the last frame ({}) comes before the first ({})",
                                                  a.last, a.first));
        if (auto v = k.get("interpolation")) {
            std::string how = string(v);
            if (how == "linear") a.interpolation = Interpolation::Linear;
            else if (how == "smooth") a.interpolation = Interpolation::Smooth;
            else fail(v, "unknown interpolation '" + how + "' (known: linear, smooth)");
        }
    }

    /// A list of keys (maps with `frame`), checked: the scene must be an animation and the frames
    /// must increase. Returns each key's frame.
    std::vector<double> key_frames(const YAML::Node& list, const AnimationDesc& anim,
                                   const std::string& what) const {
        if (!anim.present)
            fail(list, what + " need the scene's 'animation: {frames: [first, last]}', which "
                              "numbers the frames they are keyed at");
        if (!list.IsSequence() || list.size() == 0)
            fail(list, what + " must be a list of keys, each a map with 'frame'");
        std::vector<double> frames;
        for (const YAML::Node& key : list) {
            if (!key.IsMap() || !key["frame"]) fail(key, "a key is a map with 'frame' and values");
            double f = number(key["frame"]);
            if (!frames.empty() && f <= frames.back())
                fail(key["frame"], fmt::format("keys must be in increasing frame order: frame {} "
                                               "after frame {}", f, frames.back()));
            frames.push_back(f);
        }
        return frames;
    }

    /// `transform_keys:` a list of {frame, transform}, with the same steps in every key; each
    /// step's numbers are interpolated (a rotation by its angle, so a full turn is a full turn).
    Transform keyed_transform(const YAML::Node& list, AnimationDesc& anim) {
        std::vector<double> frames = key_frames(list, anim, "transform_keys");
        std::vector<TransformStep> first;
        std::vector<KeyTrack> tracks;
        YAML::Node at_node = list[0];
        for (size_t i = 0; i < frames.size(); ++i) {
            const YAML::Node key = list[i];
            Keys k(*this, key, "transform key");
            k.get("frame");
            std::vector<TransformStep> steps = transform_steps(k.require("transform"));
            if (i == 0) {
                first = steps;
                tracks.resize(steps.size());
            }
            if (steps.size() != first.size())
                fail(key, fmt::format("this key has {} transform steps and the first has {}: every "
                                      "key needs the same steps in the same order, so that their "
                                      "numbers can be interpolated", steps.size(), first.size()));
            for (size_t s = 0; s < steps.size(); ++s) {
                if (steps[s].kind != first[s].kind)
                    fail(steps[s].node,
                         fmt::format("step {} is '{}' here and '{}' in the first key: every key "
                                     "needs the same steps in the same order",
                                     s + 1, steps[s].kind, first[s].kind));
                tracks[s].add(frames[i], steps[s].args);
            }
            if (frames[i] <= anim.frame) at_node = key;
        }
        for (size_t s = 0; s < first.size(); ++s)
            first[s].args = tracks[s].at(anim.frame, anim.interpolation);
        ++anim.tracks;
        return compose(first, at_node);
    }

    /// Tracks which keys of a map were read; the rest become warnings when it goes out of scope.
    class Keys {
    public:
        Keys(YamlParser& p, const YAML::Node& node, std::string what)
            : m_parser(p), m_node(node), m_what(std::move(what)),
              m_exceptions(std::uncaught_exceptions()) {
            if (!node.IsMap()) p.fail(node, m_what + " must be a map of keys and values");
        }
        ~Keys() {
            // While an error unwinds the parse, the keys not yet read are not unknown.
            if (std::uncaught_exceptions() > m_exceptions) return;
            for (const auto& kv : m_node) {
                if (!kv.first.IsScalar()) continue;
                const std::string& key = kv.first.Scalar();
                if (!m_used.count(key))
                    m_parser.warn(kv.first, fmt::format("unknown key '{}' in {} (ignored)", key, m_what));
            }
        }
        YAML::Node get(const std::string& key) {
            m_used.insert(key);
            return m_node[key];
        }
        YAML::Node require(const std::string& key) {
            YAML::Node n = get(key);
            if (!n) m_parser.fail(m_node, fmt::format("{} needs '{}'", m_what, key));
            return n;
        }
        const YAML::Node& node() const { return m_node; }

    private:
        YamlParser& m_parser;
        YAML::Node m_node;
        std::string m_what;
        std::set<std::string> m_used;
        int m_exceptions;
    };

    SourceLoc loc(const YAML::Node& n) const {
        YAML::Mark m = n.Mark();
        return SourceLoc{m_file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
    }
    [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
        throw Error(loc(n), msg);
    }
    void warn(const YAML::Node& n, const std::string& msg) const {
        if (m_warnings) m_warnings->push_back(loc(n).to_string() + ": warning: " + msg);
    }

    static std::string show(const YAML::Node& n) {
        if (n.IsScalar()) return "'" + n.Scalar() + "'";
        if (n.IsSequence()) return "a list";
        if (n.IsMap()) return "a map";
        return "nothing";
    }

    float number(const YAML::Node& n, float lo = -INFINITY, float hi = INFINITY) const {
        double v = 0;
        // yaml-cpp refuses 1e999 as it refuses a word; read_float_word tells them apart.
        double ignored;
        bool overflow = n.IsScalar() && read_float_word(n.Scalar(), &ignored) == WordNumber::NotFinite;
        if (!overflow && (!n.IsScalar() || !YAML::convert<double>::decode(n, v)))
            fail(n, "expected a number, got " + show(n));
        // Scene values are floats: 1e39 is a finite double but an infinite float.
        if (overflow || !std::isfinite(v) || std::fabs(v) > FLT_MAX)
            fail(n, "expected a number, got " + show(n) + ", which is not a finite float");
        if (v < lo || v > hi) fail(n, fmt::format("{} is out of range [{}, {}]", v, lo, hi));
        return static_cast<float>(v);
    }
    int integer(const YAML::Node& n, int lo, int hi) const {
        float v = number(n);
        if (v != std::floor(v) || v < lo || v > hi)
            fail(n, fmt::format("expected a whole number from {} to {}, got {}", lo, hi, show(n)));
        return static_cast<int>(v);
    }
    bool boolean(const YAML::Node& n) const {
        bool v = false;
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
            fail(n, "expected true or false, got " + show(n));
        return v;
    }
    std::string string(const YAML::Node& n) const {
        if (!n.IsScalar()) fail(n, "expected a name, got " + show(n));
        return n.Scalar();
    }
    std::string polygon_test(const YAML::Node& n) const {
        std::string name = string(n);
        PolygonTest test;
        if (!parse_polygon_test(name, &test))
            fail(n, "unknown polygon_test '" + name + "' (known: crossings, angle_sum)");
        return name;
    }
    std::vector<float> numbers(const YAML::Node& n, size_t count, const char* what) const {
        if (!n.IsSequence() || n.size() != count)
            fail(n, fmt::format("{} must be a list of {} numbers, got {}", what, count, show(n)));
        std::vector<float> v;
        for (const auto& e : n) v.push_back(number(e));
        return v;
    }
    Point3f point(const YAML::Node& n) const {
        auto v = numbers(n, 3, "a point");
        return {v[0], v[1], v[2]};
    }
    Vector3f vector(const YAML::Node& n) const {
        auto v = numbers(n, 3, "a vector");
        return {v[0], v[1], v[2]};
    }
    /// A colour: [r, g, b] or one number for grey.
    Color color(const YAML::Node& n) const {
        if (n.IsScalar()) return Color(number(n));
        auto v = numbers(n, 3, "a colour");
        return {v[0], v[1], v[2]};
    }
    std::vector<YAML::Node> list(const YAML::Node& n, const char* what) const {
        std::vector<YAML::Node> out;
        if (!n || n.IsNull()) return out;
        if (!n.IsSequence()) fail(n, fmt::format("'{}' must be a list", what));
        for (const auto& e : n) out.push_back(e);
        return out;
    }

    // The `tonemap:` map: the operator and its parameters (docs/photography.md).
    void parse_tonemap(const YAML::Node& n, ToneMapSettings& t) {
        Keys k(*this, n, "tonemap");
        if (auto v = k.get("operator")) {
            t.op = string(v);
            ToneOperator op;
            if (!parse_tone_operator(t.op, &op))
                fail(v, "unknown tone operator '" + t.op + "' (known: " + tone_operator_names() +
                            ")");
        }
        auto positive = [&](const YAML::Node& v, const char* what) {
            float x = number(v);
            if (!(x > 0)) fail(v, fmt::format("{} must be > 0, got {}", what, x));
            return x;
        };
        if (auto v = k.get("exposure")) t.exposure = number(v, -100, 100);
        if (auto v = k.get("auto_exposure")) {
            t.auto_exposure = boolean(v);
            if (t.auto_exposure && k.get("exposure"))
                fail(v, "auto_exposure chooses the exposure: give 'exposure' or 'auto_exposure', "
                        "not both");
        }
        if (auto v = k.get("key")) t.key = positive(v, "key");
        if (auto v = k.get("white")) t.white = positive(v, "white");
        if (auto v = k.get("display_max")) t.display_max = positive(v, "display_max");
        if (auto v = k.get("phi")) t.phi = number(v, 0, 100);
        if (auto v = k.get("epsilon")) t.epsilon = positive(v, "epsilon");
    }

    // `environment:` a latitude-longitude HDR map (docs/photography.md).
    void parse_environment(const YAML::Node& n, SceneDesc& desc) {
        Keys k(*this, n, "environment");
        EnvironmentDesc& e = desc.environment;
        e.kind = EnvironmentDesc::Kind::Map;
        e.loc = loc(n);
        e.file = resolve(string(k.require("file")));
        if (auto v = k.get("rotation")) e.rotation = number(v, -3600, 3600);
        if (auto v = k.get("intensity")) e.intensity = number(v, 0);
    }

    // `sky:` Preetham's daylight: the sun by elevation and azimuth (or a direction).
    void parse_sky(const YAML::Node& n, SceneDesc& desc) {
        Keys k(*this, n, "sky");
        EnvironmentDesc& e = desc.environment;
        e.kind = EnvironmentDesc::Kind::Sky;
        e.loc = loc(n);
        if (auto v = k.get("sun_direction")) {
            if (k.get("sun_elevation") || k.get("sun_azimuth"))
                fail(v, "give sun_direction or sun_elevation and sun_azimuth, not both");
            e.sun = vector(v);
            if (!(length(e.sun) > 0)) fail(v, "sun_direction must not be zero");
            e.sun = normalize(e.sun);
        } else {
            float elevation = k.get("sun_elevation") ? number(k.get("sun_elevation"), -90, 90) : 45;
            float azimuth = k.get("sun_azimuth") ? number(k.get("sun_azimuth"), -3600, 3600) : 0;
            // Azimuth 0 looks along -Z, 90 along +X: the compass of the environment map's u.
            float el = radians(elevation), az = radians(azimuth);
            e.sun = Vector3f(std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az));
        }
        if (auto v = k.get("turbidity")) e.turbidity = number(v, 1.7f, 10);
        if (auto v = k.get("intensity")) e.intensity = number(v, 0);
        if (auto v = k.get("sun")) e.sun_disk = boolean(v);
        if (auto v = k.get("resolution")) e.resolution = integer(v, 16, 8192);
    }

    void parse_camera(const YAML::Node& n, CameraDesc& c, AnimationDesc& anim) {
        Keys k(*this, n, "camera");
        c.loc = loc(n);
        // Keyed values: per name, the track of its keys.
        std::map<std::string, KeyTrack> keyed;
        if (auto list = k.get("keys")) keyed = camera_keys(list, anim);
        auto value = [&](const char* key, auto read) {
            YAML::Node v = k.get(key);
            if (v && !keyed.count(key)) read(v);
            return v || keyed.count(key);
        };
        if (!value("from", [&](const YAML::Node& v) { c.from = point(v); }))
            fail(n, "camera needs 'from'");
        if (!value("at", [&](const YAML::Node& v) { c.at = point(v); }))
            fail(n, "camera needs 'at'");
        value("up", [&](const YAML::Node& v) { c.up = vector(v); });
        if (value("fov", [&](const YAML::Node& v) { c.fov = number(v); })) c.fov_set = true;
        if (auto v = k.get("hither")) c.hither = number(v);
        if (auto v = k.get("resolution")) {
            if (!v.IsSequence() || v.size() != 2)
                fail(v, "resolution must be [width, height], got " + show(v));
            c.width = integer(v[0], 1, 65536);
            c.height = integer(v[1], 1, 65536);
        }
        value("aperture", [&](const YAML::Node& v) { c.aperture = number(v, 0); });
        value("focus_distance", [&](const YAML::Node& v) {
            c.focus_distance = number(v, 0);
            if (c.focus_distance <= 0) fail(v, "focus_distance must be > 0");
        });
        if (auto v = k.get("shutter")) {
            if (v.IsScalar()) {
                // A shutter time (seconds): open at 0, as a camera's exposure.
                float t = number(v);
                if (!(t > 0)) fail(v, fmt::format("shutter time must be > 0 seconds, got {}", t));
                c.shutter_close = c.exposure_time = t;
                c.physical = true;
            } else {
                auto t = numbers(v, 2, "a shutter time or [open, close]");
                if (t[1] < t[0]) fail(v, "shutter closes before it opens");
                c.shutter_open = t[0];
                c.shutter_close = t[1];
            }
        }
        auto positive = [&](const YAML::Node& v, const char* what) {
            float x = number(v);
            if (!(x > 0)) fail(v, fmt::format("{} must be > 0, got {}", what, x));
            return x;
        };
        if (auto v = k.get("iso")) {
            c.iso = positive(v, "iso");
            c.physical = true;
        }
        if (auto v = k.get("f_number")) {
            c.f_number = positive(v, "f_number");
            c.f_number_set = c.physical = true;
        }
        if (auto v = k.get("focal_length")) {
            if (c.fov_set) fail(v, "give fov or focal_length, not both: each sets the field of view");
            c.focal_length = positive(v, "focal_length (millimetres)");
        }
        if (auto v = k.get("sensor")) {
            if (!k.get("focal_length")) fail(v, "sensor needs a focal_length to give a field of view");
            c.sensor = positive(v, "sensor (millimetres)");
        }
        if (auto v = k.get("meters_per_unit")) c.meters_per_unit = positive(v, "meters_per_unit");
        if (auto v = k.get("vignetting")) c.vignetting = boolean(v);
        if (c.f_number_set && c.focal_length > 0 && (k.get("aperture") || keyed.count("aperture")))
            fail(k.get("aperture") ? k.get("aperture") : n,
                 "give aperture or f_number with focal_length, not both: each sets the lens's "
                 "radius");
        // The keyed values at the frame.
        for (const auto& [name, track] : keyed) {
            std::vector<float> x = track.at(anim.frame, anim.interpolation);
            if (name == "from") c.from = Point3f(x[0], x[1], x[2]);
            else if (name == "at") c.at = Point3f(x[0], x[1], x[2]);
            else if (name == "up") c.up = Vector3f(x[0], x[1], x[2]);
            else if (name == "fov") c.fov = x[0];
            else if (name == "aperture") c.aperture = std::max(0.0f, x[0]);
            else c.focus_distance = x[0];
        }
        if (!keyed.empty()) ++anim.tracks;
    }

    /// The camera's `keys:`, each a map with `frame` and some of from, at, up, fov, aperture
    /// and focus_distance: a track per name.
    std::map<std::string, KeyTrack> camera_keys(const YAML::Node& list, const AnimationDesc& anim) {
        std::vector<double> frames = key_frames(list, anim, "camera keys");
        std::map<std::string, KeyTrack> tracks;
        for (size_t i = 0; i < frames.size(); ++i) {
            for (const auto& kv : list[i]) {
                const std::string name = kv.first.as<std::string>();
                const YAML::Node& v = kv.second;
                std::vector<float> x;
                if (name == "frame") continue;
                if (name == "from" || name == "at") {
                    Point3f p = point(v);
                    x = {p.x, p.y, p.z};
                } else if (name == "up") {
                    Vector3f u = vector(v);
                    x = {u.x, u.y, u.z};
                } else if (name == "fov") {
                    x = {number(v, 0.001f, 179.999f)};
                } else if (name == "aperture") {
                    x = {number(v, 0)};
                } else if (name == "focus_distance") {
                    x = {number(v, 1e-6f)};
                } else {
                    fail(kv.first, "'" + name + "' cannot be keyed (the camera's keys take from, "
                                                "at, up, fov, aperture and focus_distance)");
                }
                tracks[name].add(frames[i], std::move(x));
            }
        }
        return tracks;
    }

    void parse_texture(const YAML::Node& n, SceneDesc& desc) {
        Keys k(*this, n, "texture");
        TextureDesc t;
        t.loc = loc(n);
        t.name = string(k.require("name"));
        std::string type = string(k.require("type"));
        if (type == "checker") {
            t.kind = TextureDesc::Kind::Checker;
            if (auto v = k.get("even")) t.even = color(v);
            if (auto v = k.get("odd")) t.odd = color(v);
            if (auto v = k.get("size")) t.size = number(v);
            if (auto v = k.get("mapping")) {
                std::string m = string(v);
                if (m != "solid" && m != "uv") fail(v, "checker mapping is solid or uv, got '" + m + "'");
                t.solid = m == "solid";
            }
        } else if (type == "image") {
            t.kind = TextureDesc::Kind::Image;
            t.file = resolve(string(k.require("file")));
            if (auto v = k.get("wrap")) t.wrap = string(v);
            if (auto v = k.get("scale")) {
                if (v.IsScalar()) {
                    t.scale_u = t.scale_v = number(v);
                } else {
                    auto uv = numbers(v, 2, "a uv scale");
                    t.scale_u = uv[0];
                    t.scale_v = uv[1];
                }
            }
        } else if (type == "noise") {
            t.kind = TextureDesc::Kind::Noise;
            t.even = Color(0);
            t.odd = Color(1);
            if (auto v = k.get("from")) t.even = color(v);
            if (auto v = k.get("to")) t.odd = color(v);
            if (auto v = k.get("scale")) t.noise_scale = number(v);
            if (auto v = k.get("octaves")) t.octaves = integer(v, 1, 16);
        } else {
            fail(k.get("type"), "unknown texture type '" + type + "' (known: checker, image, noise)");
        }
        desc.textures.push_back(t);
    }

    // A physically based material: the keys of its type; keys of other types are warned about.
    void parse_typed_material(Keys& k, MaterialDesc& m) {
        struct TypeKeys {
            const char* type;
            std::vector<std::string> keys;
        };
        static const std::vector<TypeKeys> kTypes = {
            {"diffuse", {"color", "texture"}},
            {"conductor",
             {"color", "texture", "roughness", "roughness_texture", "metal", "eta", "k"}},
            {"dielectric", {"color", "texture", "roughness", "roughness_texture", "ior"}},
            {"thin_dielectric", {"ior"}},
            {"plastic", {"color", "texture", "roughness", "roughness_texture", "ior"}},
            {"principled",
             {"color", "texture", "roughness", "roughness_texture", "ior", "metallic",
              "metallic_texture", "transmission"}},
        };
        // Every type also emits, may be two-sided and takes normal, bump and alpha maps.
        static const std::vector<std::string> kCommon = {
            "name",         "type",         "emission",   "emission_texture", "two_sided",
            "normal_texture", "bump_texture", "bump_scale", "alpha_texture",  "alpha_cutoff"};
        static const std::vector<std::string> kWhitted = {
            "ambient",
            "diffuse",
            "specular",
            "shininess",
            "reflection",
            "fresnel",
            "transmission_roughness",
            "specular_texture",
            "diffuse_texture",
            "reflection_texture",
            "transmission_texture",
            "shininess_texture",
        };
        const TypeKeys* t = nullptr;
        std::string known;
        for (const TypeKeys& tk : kTypes) {
            if (m.type == tk.type) t = &tk;
            known += std::string(known.empty() ? "" : ", ") + tk.type;
        }
        if (!t)
            fail(k.get("type"), "unknown material type '" + m.type + "' (known: " + known + ")");
        auto allowed = [&](const std::string& key) {
            return std::find(t->keys.begin(), t->keys.end(), key) != t->keys.end() ||
                   std::find(kCommon.begin(), kCommon.end(), key) != kCommon.end();
        };
        for (const auto& kv : k.node()) {
            if (!kv.first.IsScalar()) continue;
            const std::string& key = kv.first.Scalar();
            if (allowed(key)) continue;
            bool other_type = std::find(kWhitted.begin(), kWhitted.end(), key) != kWhitted.end();
            std::string owner = other_type ? "Whitted's materials (no type)" : "";
            for (const TypeKeys& tk : kTypes)
                if (std::find(tk.keys.begin(), tk.keys.end(), key) != tk.keys.end()) {
                    owner += std::string(owner.empty() ? "type " : ", ") + tk.type;
                    other_type = true;
                }
            if (!other_type) continue;  // left to the unknown-key warning
            k.get(key);
            warn(kv.first, fmt::format("key '{}' does not apply to a material of type '{}' (it "
                                       "belongs to {}; ignored)",
                                       key, m.type, owner));
        }
        if (auto v = k.get("color")) m.color = color(v);
        if (auto v = k.get("texture")) m.texture = string(v);
        if (auto v = k.get("roughness")) m.roughness = number(v, 0, 1);
        if (auto v = k.get("roughness_texture")) m.roughness_texture = string(v);
        if (auto v = k.get("ior")) {
            m.ior = number(v);
            if (!(m.ior > 0))
                fail(v, fmt::format("index of refraction must be > 0, got {}", m.ior));
        } else if (m.type != "conductor" && m.type != "diffuse") {
            m.ior = 1.5f;
        }
        if (auto v = k.get("metal")) {
            m.metal = string(v);
            Color eta, kk;
            if (!conductor_preset(m.metal.c_str(), &eta, &kk))
                fail(v,
                     "unknown metal '" + m.metal + "' (known: " + conductor_preset_names() + ")");
        }
        auto eta = k.get("eta"), kk = k.get("k");
        if (eta || kk) {
            if (!eta || !kk) fail(eta ? eta : kk, "a conductor needs both 'eta' and 'k'");
            m.eta = color(eta);
            m.k = color(kk);
            if (!(m.eta.r > 0 && m.eta.g > 0 && m.eta.b > 0))
                fail(eta, "a conductor's eta must be > 0");
            m.has_eta_k = true;
        }
        if (auto v = k.get("metallic")) m.metallic = number(v, 0, 1);
        if (auto v = k.get("metallic_texture")) m.metallic_texture = string(v);
        if (auto v = k.get("transmission")) m.transmission_weight = number(v, 0, 1);
        if (auto v = k.get("emission")) m.emission = color(v);
        if (auto v = k.get("emission_texture")) m.emission_texture = string(v);
        if (auto v = k.get("two_sided")) {
            m.two_sided = boolean(v);
            m.two_sided_set = true;
        }
        parse_surface_maps(k, m);
    }

    // Normal, bump and alpha maps, which every material may have.
    void parse_surface_maps(Keys& k, MaterialDesc& m) {
        if (auto v = k.get("normal_texture")) m.normal_texture = string(v);
        if (auto v = k.get("bump_texture")) m.bump_texture = string(v);
        if (auto v = k.get("bump_scale")) m.bump_scale = number(v);
        if (auto v = k.get("alpha_texture")) m.alpha_texture = string(v);
        if (auto v = k.get("alpha_cutoff")) m.alpha_cutoff = number(v, 0, 1);
        if (!m.normal_texture.empty() && !m.bump_texture.empty())
            fail(k.get("bump_texture"), "a material takes a normal_texture or a bump_texture, "
                                        "not both");
    }

    void parse_material(const YAML::Node& n, SceneDesc& desc) {
        Keys k(*this, n, "material");
        MaterialDesc m;
        m.loc = loc(n);
        m.name = string(k.require("name"));
        if (auto v = k.get("type")) {
            m.type = string(v);
            parse_typed_material(k, m);
            desc.materials.push_back(m);
            return;
        }
        if (auto v = k.get("color")) m.color = color(v);
        if (auto v = k.get("texture")) m.texture = string(v);
        if (auto v = k.get("specular_texture")) m.specular_texture = string(v);
        if (auto v = k.get("diffuse_texture")) m.diffuse_texture = string(v);
        if (auto v = k.get("reflection_texture")) m.reflection_texture = string(v);
        if (auto v = k.get("transmission_texture")) m.transmission_texture = string(v);
        if (auto v = k.get("shininess_texture")) m.shininess_texture = string(v);
        if (auto v = k.get("ambient")) m.ambient = number(v);
        if (auto v = k.get("diffuse")) m.diffuse = number(v);
        if (auto v = k.get("specular")) m.specular = color(v);
        if (auto v = k.get("shininess")) m.shininess = number(v);
        if (auto v = k.get("reflection")) m.reflection = color(v);
        if (auto v = k.get("transmission")) m.transmission = color(v);
        if (auto v = k.get("ior")) {
            m.ior = number(v);
            if (m.ior <= 0) fail(v, fmt::format("index of refraction must be > 0, got {}", m.ior));
        }
        if (auto v = k.get("two_sided")) {
            m.two_sided = boolean(v);
            m.two_sided_set = true;
        }
        if (auto v = k.get("fresnel")) m.fresnel = boolean(v);
        if (auto v = k.get("emission")) m.emission = color(v);
        if (auto v = k.get("roughness")) m.roughness = number(v, 0, 1);
        if (auto v = k.get("transmission_roughness")) m.transmission_roughness = number(v, 0, 1);
        parse_surface_maps(k, m);
        desc.materials.push_back(m);
    }

    void parse_light(const YAML::Node& n, SceneDesc& desc) {
        Keys k(*this, n, "light");
        LightDesc l;
        l.loc = loc(n);
        std::string type = k.get("type") ? string(k.get("type")) : "point";
        auto positive = [&](const YAML::Node& v) {
            float r = number(v, 0);
            if (r <= 0) fail(v, "radius must be > 0");
            return r;
        };
        if (type == "point") {
            l.kind = LightDesc::Kind::Point;
            l.position = point(k.require("position"));
            if (auto v = k.get("radius")) l.radius = number(v, 0);
        } else if (type == "directional") {
            l.kind = LightDesc::Kind::Directional;
            l.direction = vector(k.require("direction"));
            if (auto v = k.get("angle")) l.angle = number(v, 0, 90);
        } else if (type == "rect") {
            l.kind = LightDesc::Kind::Rect;
            l.corner = point(k.require("corner"));
            l.edge_u = vector(k.require("edge_u"));
            l.edge_v = vector(k.require("edge_v"));
        } else if (type == "disk") {
            l.kind = LightDesc::Kind::Disk;
            l.position = point(k.require("center"));
            l.normal = vector(k.require("normal"));
            l.radius = positive(k.require("radius"));
        } else if (type == "sphere") {
            l.kind = LightDesc::Kind::Sphere;
            l.position = point(k.require("center"));
            l.radius = positive(k.require("radius"));
        } else {
            fail(k.get("type"), "unknown light type '" + type +
                                    "' (known: point, directional, rect, disk, sphere)");
        }
        bool area = l.kind == LightDesc::Kind::Rect || l.kind == LightDesc::Kind::Disk ||
                    l.kind == LightDesc::Kind::Sphere;
        if (area) {
            if (auto v = k.get("visible")) l.visible = boolean(v);
            if (l.kind != LightDesc::Kind::Sphere)
                if (auto v = k.get("two_sided")) l.two_sided = boolean(v);
        }
        if (auto v = k.get("color")) l.color = color(v);
        if (auto v = k.get("intensity")) l.color = l.color * number(v, 0);
        desc.lights.push_back(l);
    }

    /// A shape, or a group's children, placed by the enclosing groups: parent at time 0 and
    /// parent_end at time 1 (the same unless a group is moving).
    void parse_shape(const YAML::Node& n, SceneDesc& desc, const Transform& parent,
                     bool parent_transformed, const Transform& parent_end = Transform(),
                     bool parent_moving = false) {
        Keys k(*this, n, "shape");
        ShapeDesc s;
        s.loc = loc(n);
        std::string type = string(k.require("type"));
        s.world_from_object = parent;
        s.transformed = parent_transformed;
        s.world_from_object_end = parent_end;
        s.moving = parent_moving;
        Transform own;
        if (auto t = k.get("transform")) {
            own = transform(t);
            s.world_from_object = parent * own;
            s.transformed = true;
        }
        if (auto t = k.get("transform_keys")) {
            if (k.get("transform"))
                fail(t, "give transform or transform_keys, not both: each places the shape");
            if (k.get("transform_end"))
                fail(t, "transform_end (motion within a frame's shutter) cannot be combined with "
                        "transform_keys (motion from frame to frame)");
            own = keyed_transform(t, desc.animation);
            s.world_from_object = parent * own;
            s.transformed = true;
        }
        // Without its own transform_end a shape keeps its transform at time 1 too, within its
        // (possibly moving) parent.
        if (auto t = k.get("transform_end")) {
            s.world_from_object_end = parent_end * transform(t);
            s.moving = true;
        } else {
            s.world_from_object_end = parent_end * own;
        }
        if (type == "group") {
            YAML::Node children = k.require("children");
            for (const YAML::Node& c : list(children, "children"))
                parse_shape(c, desc, s.world_from_object, s.transformed, s.world_from_object_end,
                            s.moving);
            return;
        }
        if (type == "mesh") {
            // Optional for meshes: without it the file's own materials (MTL) are used.
            if (auto m = k.get("material")) s.material = string(m);
        } else {
            s.material = string(k.require("material"));
        }
        auto points = [&](const char* key) {
            YAML::Node v = k.require(key);
            if (!v.IsSequence()) fail(v, std::string(key) + " must be a list of points");
            std::vector<Point3f> out;
            for (const auto& e : v) out.push_back(point(e));
            return out;
        };
        using Kind = ShapeDesc::Kind;
        if (type == "sphere") {
            s.kind = Kind::Sphere;
            s.center = point(k.require("center"));
            s.radius = number(k.require("radius"));
        } else if (type == "plane") {
            s.kind = Kind::Plane;
            Vector3f nrm = vector(k.require("normal"));
            s.normal = Normal3f(nrm);
            YAML::Node at = k.get("point"), offset = k.get("offset");
            if (at && offset) fail(n, "a plane takes 'point' or 'offset', not both");
            if (at) s.offset = -dot(nrm, to_vector(point(at)));
            if (offset) s.offset = number(offset);
        } else if (type == "polygon" || type == "triangle") {
            s.kind = Kind::Polygon;
            s.points = points("points");
            if (type == "triangle" && s.points.size() != 3)
                fail(n, fmt::format("a triangle needs 3 points, got {}", s.points.size()));
            if (auto v = k.get("polygon_test")) s.polygon_test = polygon_test(v);
        } else if (type == "patch") {
            s.kind = Kind::Patch;
            s.points = points("points");
            for (const Point3f& p : points("normals")) s.normals.emplace_back(p.x, p.y, p.z);
        } else if (type == "cone" || type == "cylinder") {
            s.kind = Kind::Cone;
            s.base = point(k.require("base"));
            s.apex = point(k.require("apex"));
            if (type == "cylinder") {
                s.base_radius = s.apex_radius = number(k.require("radius"));
            } else {
                s.base_radius = number(k.require("base_radius"));
                s.apex_radius = number(k.require("apex_radius"));
            }
        } else if (type == "disk") {
            s.kind = Kind::Disk;
            s.center = point(k.require("center"));
            s.normal = Normal3f(vector(k.require("normal")));
            s.radius = number(k.require("radius"));
            if (auto v = k.get("inner_radius")) s.inner_radius = number(v);
        } else if (type == "mesh") {
            s.kind = Kind::Mesh;
            s.file = resolve(string(k.require("file")));
        } else if (type == "box") {
            add_box(point(k.require("min")), point(k.require("max")), s, desc, n);
            return;
        } else {
            fail(k.get("type"), "unknown shape type '" + type +
                                    "' (known: sphere, plane, polygon, triangle, patch, cone, "
                                    "cylinder, disk, box, mesh, group)");
        }
        desc.shapes.push_back(std::move(s));
    }

    // An axis-aligned box as six outward-facing quads.
    void add_box(const Point3f& lo, const Point3f& hi, const ShapeDesc& proto, SceneDesc& desc,
                 const YAML::Node& n) {
        if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z))
            fail(n, "box 'min' must be smaller than 'max' on every axis");
        auto corner = [&](int i) {
            return Point3f(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
        };
        // Counter-clockwise seen from outside.
        static const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                        {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
        for (const auto& f : faces) {
            ShapeDesc q = proto;
            q.kind = ShapeDesc::Kind::Polygon;
            for (int c : f) q.points.push_back(corner(c));
            desc.shapes.push_back(std::move(q));
        }
    }

    std::string m_file;
    std::vector<std::string>* m_warnings;
    std::vector<std::string> m_include_stack;  ///< Canonical paths of the files being read.
};

}  // namespace

SceneDesc parse_yaml_scene(const std::string& text, const std::string& filename,
                           std::vector<std::string>* warnings, std::optional<double> frame) {
    try {
        return YamlParser(filename, warnings).parse(text, frame);
    } catch (const YAML::Exception& e) {
        throw Error(SourceLoc{filename, e.mark.line + 1, e.mark.column + 1}, e.msg);
    }
}

SceneDesc read_yaml_scene(const std::string& path, std::vector<std::string>* warnings,
                          std::optional<double> frame) {
    return parse_yaml_scene(read_text_file(path), path, warnings, frame);
}

}  // namespace lucent
