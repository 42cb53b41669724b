// SPDX-License-Identifier: MIT
// Unit tests of surface maps: normal maps of known tilt on quads and mesh triangles, maps read as
// linear data, bump maps, and alpha cut-outs that the path tracer sees through exactly.
#include "lucent/scene/surface_maps.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "lucent/io/yaml_reader.h"
#include "lucent/scene/build_scene.h"
#include "test_helpers.h"
#include "test_scenes.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;
using testing::camera_scene;
using testing::contains;
using testing::polygon_shape;
using testing::render;

fs::path fresh_dir(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("lucent-surface-maps-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// A texture of one colour everywhere (a checker whose cells agree), never sRGB-decoded.
TextureDesc constant_texture(const std::string& name, Color c) {
    TextureDesc t;
    t.name = name;
    t.kind = TextureDesc::Kind::Checker;
    t.even = t.odd = c;
    return t;
}

// The tangent-space colour of a unit normal tilted by `degrees` from +z towards +x (+u).
Color tilted(float degrees) {
    float a = degrees * float(M_PI) / 180;
    return Color(0.5f + 0.5f * std::sin(a), 0.5f, 0.5f + 0.5f * std::cos(a));
}

MaterialDesc mapped_material(const std::string& normal_texture) {
    MaterialDesc m;
    m.name = "mapped";
    m.type = "diffuse";
    m.normal_texture = normal_texture;
    return m;
}

// A scene of one square in z = 0 facing +z under a camera on +z; its material is `m`.
SceneDesc square_scene(const MaterialDesc& m) {
    SceneDesc d = camera_scene(4, 4, 40, {0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 1);
    d.materials.push_back(m);
    d.shapes.push_back(polygon_shape({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, m.name));
    return d;
}

// The shading normal at the point where the ray from (x, y, 5) straight down hits the scene.
Normal3f normal_at(const Scene& scene, float x, float y) {
    SurfaceHit hit;
    Ray ray{Point3f(x, y, 5), Vector3f(0, 0, -1)};
    EXPECT_TRUE(scene.intersect(ray, &hit));
    return mapped_shading_normal(scene, scene.materials[hit.material], hit);
}

float degrees_between(const Normal3f& a, const Vector3f& b) {
    float c = dot(to_vector(a), normalize(b));
    return std::acos(std::min(1.0f, std::max(-1.0f, c))) * 180 / float(M_PI);
}

TEST(SurfaceMaps, FlatNormalMapKeepsTheNormal) {
    SceneDesc d = square_scene(mapped_material("flat"));
    d.textures.push_back(constant_texture("flat", Color(0.5f, 0.5f, 1)));
    auto scene = build_scene(d);
    Normal3f n = normal_at(*scene, 0.2f, 0.3f);
    EXPECT_NEAR(n.x, 0, 1e-6f);
    EXPECT_NEAR(n.y, 0, 1e-6f);
    EXPECT_NEAR(n.z, 1, 1e-6f);
}

TEST(SurfaceMaps, TiltedNormalMapOnAQuadTiltsTowardsU) {
    // A polygon's u runs along the first tangent coordinate_system gives its normal: for +z
    // that is +x, and v is +y. The map's (sin 30, 0, cos 30) is the normal 30 degrees towards +x.
    SceneDesc d = square_scene(mapped_material("tilt"));
    d.textures.push_back(constant_texture("tilt", tilted(30)));
    auto scene = build_scene(d);
    Normal3f n = normal_at(*scene, -0.4f, 0.1f);
    EXPECT_NEAR(n.x, 0.5f, 1e-5f);
    EXPECT_NEAR(n.y, 0, 1e-5f);
    EXPECT_NEAR(n.z, std::sqrt(3.0f) / 2, 1e-5f);
    EXPECT_NEAR(length(n), 1, 1e-6f);

    // Green tilts along +v (half a radian here).
    Color green(0.5f, 0.5f + 0.5f * std::sin(0.5f), 0.5f + 0.5f * std::cos(0.5f));
    d.textures[0] = constant_texture("tilt", green);
    scene = build_scene(d);
    n = normal_at(*scene, 0.3f, 0.3f);
    EXPECT_NEAR(degrees_between(n, Vector3f(0, std::sin(0.5f), std::cos(0.5f))), 0, 1e-3f);
}

TEST(SurfaceMaps, NormalMapFollowsTheMeshUvsAndIsReadAsLinearData) {
    // One triangle whose u runs along -y and v along +x (its uvs turned a quarter): the tilt
    // towards +u is a tilt towards -y. The map is an 8-bit PNG: were it sRGB-decoded, 128 would
    // read 0.22 and the normal would lean about 50 degrees the wrong way.
    fs::path dir = fresh_dir("mesh");
    std::ofstream(dir / "tri.obj") << "v -1 -1 0\nv 3 -1 0\nv -1 3 0\n"
                                      "vt 0 0\nvt 0 4\nvt -4 0\n"
                                      "f 1/1 2/2 3/3\n";
    Color c = tilted(30);
    const unsigned char texel[3] = {static_cast<unsigned char>(std::lround(c.r * 255)), 128,
                                    static_cast<unsigned char>(std::lround(c.b * 255))};
    ASSERT_NE(stbi_write_png((dir / "n.png").c_str(), 1, 1, 3, texel, 3), 0);
    SceneDesc d = camera_scene(4, 4, 40, {0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 1);
    TextureDesc t;
    t.name = "n";
    t.kind = TextureDesc::Kind::Image;
    t.file = (dir / "n.png").string();
    d.textures.push_back(t);
    d.materials.push_back(mapped_material("n"));
    ShapeDesc mesh;
    mesh.kind = ShapeDesc::Kind::Mesh;
    mesh.file = (dir / "tri.obj").string();
    mesh.material = "mapped";
    d.shapes.push_back(mesh);
    auto scene = build_scene(d);
    Normal3f n = normal_at(*scene, 0, 0);
    // 8 bits hold the tilt to about a quarter of a degree.
    EXPECT_LT(degrees_between(n, Vector3f(0, -0.5f, std::sqrt(3.0f) / 2)), 0.5f);
    fs::remove_all(dir);
}

TEST(SurfaceMaps, BumpMapOfASlopeTiltsByItsGradient) {
    // Heights h = u on a quad whose u is world x: the surface z = s x with s = bump_scale, of
    // normal (-s, 0, 1) / sqrt(1 + s^2). A noise-free ramp comes from a 2-texel clamped image.
    fs::path dir = fresh_dir("bump");
    const unsigned char ramp[2] = {0, 255};
    ASSERT_NE(stbi_write_png((dir / "ramp.png").c_str(), 2, 1, 1, ramp, 2), 0);
    MaterialDesc m = mapped_material("");
    m.bump_texture = "ramp";
    m.bump_scale = 0.5f;
    SceneDesc d = square_scene(m);
    TextureDesc t;
    t.name = "ramp";
    t.kind = TextureDesc::Kind::Image;
    t.file = (dir / "ramp.png").string();
    t.wrap = "clamp";
    // Between the two texel centres (u = 0.25 and 0.75) the height rises by 1 over half a unit.
    d.textures.push_back(t);
    auto scene = build_scene(d);
    Normal3f n = normal_at(*scene, 0.5f, 0.2f);
    EXPECT_LT(degrees_between(n, Vector3f(-1, 0, 1)), 0.05f);  // slope 2 * 0.5 = 1
    fs::remove_all(dir);
}

// A floor lit by a square light 2 above it, a screen between them at height 1 and the camera
// between screen and floor looking down at the origin (or up at the light).
SceneDesc screened_light(bool with_screen, const TextureDesc& mask, bool look_up = false) {
    SceneDesc d = camera_scene(8, 8, 4, {0, 0, 0.5f}, {0, 0, look_up ? 2.0f : 0.0f}, {1, 0, 0}, 16);
    d.settings.integrator = "path";
    d.settings.max_depth = 3;
    MaterialDesc floor;
    floor.name = "floor";
    floor.type = "diffuse";
    floor.color = Color(0.5f);
    MaterialDesc screen;
    screen.name = "screen";
    screen.type = "diffuse";
    screen.color = Color(0);
    screen.alpha_texture = mask.name;
    d.materials = {floor, screen};
    d.textures = {mask};
    ShapeDesc ground;
    ground.kind = ShapeDesc::Kind::Plane;
    ground.normal = Normal3f(0, 0, 1);
    ground.material = "floor";
    d.shapes.push_back(ground);
    if (with_screen)
        d.shapes.push_back(
            polygon_shape({{-3, -3, 1}, {3, -3, 1}, {3, 3, 1}, {-3, 3, 1}}, "screen"));
    LightDesc light;
    light.kind = LightDesc::Kind::Rect;
    light.corner = Point3f(-1, -1, 2);
    light.edge_u = Vector3f(2, 0, 0);
    light.edge_v = Vector3f(0, 2, 0);
    light.two_sided = true;
    light.color = Color(1);
    d.lights.push_back(light);
    return d;
}

double mean_red(const Film& film) {
    double sum = 0;
    for (const Color& c : film.pixels()) sum += c.r;
    return sum / film.pixels().size();
}

TEST(SurfaceMaps, FullyCutOutScreenIsInvisibleToThePathTracer) {
    TextureDesc none = constant_texture("mask", Color(0));
    for (bool look_up : {false, true}) {
        Film without = render(screened_light(false, none, look_up));
        Film with = render(screened_light(true, none, look_up));
        ASSERT_EQ(with.pixels().size(), without.pixels().size());
        for (size_t i = 0; i < with.pixels().size(); ++i) {
            // The same sample numbers on the same paths; only the points where rays resume
            // after the screen differ, by rounding.
            float expected = without.pixels()[i].r;
            EXPECT_NEAR(with.pixels()[i].r, expected, 1e-4f * expected) << "pixel " << i;
            EXPECT_GT(expected, 0);
        }
        if (look_up) {
            for (const Color& c : with.pixels()) EXPECT_FLOAT_EQ(c.r, 1);  // the light itself
        }
    }
    // Opaque, the screen casts a full shadow (the floor then sees only the black screen).
    Film shadowed = render(screened_light(true, constant_texture("mask", Color(1))));
    EXPECT_EQ(mean_red(shadowed), 0);
}

TEST(SurfaceMaps, HalfCutScreenHalvesTheLight) {
    // A uv checker on the screen, whose u and v are world x and y: the quadrants x < 0 <= y and
    // y < 0 <= x are odd cells, cut. From the floor's origin the planes x = 0 and y = 0 split
    // the light into four mirror-image quarters, two of them seen through the cut quadrants.
    TextureDesc half;
    half.name = "mask";
    half.kind = TextureDesc::Kind::Checker;
    half.solid = false;
    half.even = Color(1);
    half.odd = Color(0);
    half.size = 4;
    SceneDesc open = screened_light(false, half);
    SceneDesc screened = screened_light(true, half);
    for (SceneDesc* d : {&open, &screened}) {
        d->settings.spp = 256;
        d->settings.max_depth = 2;  // direct light only: the screen is black, the light the rest
    }
    double full = mean_red(render(open)), halved = mean_red(render(screened));
    EXPECT_GT(full, 0);
    EXPECT_NEAR(halved / full, 0.5, 0.03);
}

TEST(SurfaceMaps, CutOutFlagOnlyWhenAMaterialHasOne) {
    auto scene = build_scene(screened_light(false, constant_texture("mask", Color(0))));
    EXPECT_TRUE(scene->has_cutouts);  // the screen's material exists, though unused
    SceneDesc d = screened_light(false, constant_texture("mask", Color(0)));
    d.materials[1].alpha_texture.clear();
    EXPECT_FALSE(build_scene(d)->has_cutouts);
}

const std::string kCamera = "camera:\n  from: [0, 0, 5]\n  at: [0, 0, 0]\n";

Error build_error(const std::string& text) {
    return testing::error_from(
        [&] {
            SceneDesc desc = parse_yaml_scene(text, "t.yaml");
            build_scene(desc);
        },
        text);
}

TEST(SurfaceMaps, YamlBadMapReferencesNameTheMaterialLine) {
    for (const char* key : {"normal_texture", "bump_texture", "alpha_texture"}) {
        for (const char* type : {"", "    type: principled\n"}) {
            std::string text = kCamera + "materials:\n  - name: a\n  - name: b\n" + type + "    " +
                               key + ": nowhere\n";
            Error e = build_error(text);
            EXPECT_EQ(e.loc().file, "t.yaml");
            EXPECT_EQ(e.loc().line, 6) << key;
            EXPECT_TRUE(contains(e.message(), "unknown texture 'nowhere'")) << e.message();
        }
    }
    Error e = build_error(kCamera + "materials:\n  - name: a\n    type: diffuse\n" +
                          "    alpha_cutoff: 1.5\n");
    EXPECT_EQ(e.loc().line, 7);
    e = build_error(kCamera +
                    "textures:\n  - name: t\n    type: checker\n"
                    "materials:\n  - name: a\n    normal_texture: t\n    bump_texture: t\n");
    EXPECT_EQ(e.loc().line, 10);
    EXPECT_TRUE(contains(e.message(), "not both")) << e.message();
}

TEST(SurfaceMaps, YamlMapKeysReachTheMaterial) {
    std::string text = kCamera +
                       "textures:\n  - name: t\n    type: checker\n"
                       "materials:\n  - name: a\n    type: plastic\n    normal_texture: t\n"
                       "    alpha_texture: t\n    alpha_cutoff: 0.25\n"
                       "  - name: b\n    bump_texture: t\n    bump_scale: 0.1\n";
    std::vector<std::string> warnings;
    SceneDesc desc = parse_yaml_scene(text, "t.yaml", &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    auto scene = build_scene(desc);
    const Material& a = scene->materials[0];
    EXPECT_EQ(a.normal_texture, 0);
    EXPECT_FALSE(a.normal_is_bump);
    EXPECT_EQ(a.alpha_texture, 0);
    EXPECT_FLOAT_EQ(a.alpha_cutoff, 0.25f);
    const Material& b = scene->materials[1];
    EXPECT_EQ(b.normal_texture, 0);
    EXPECT_TRUE(b.normal_is_bump);
    EXPECT_FLOAT_EQ(b.normal_scale, 0.1f);
}

}  // namespace
}  // namespace lucent
