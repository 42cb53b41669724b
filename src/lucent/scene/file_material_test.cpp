// SPDX-License-Identifier: MIT
// Mesh files' own materials: glTF's metallic-roughness (files beside the model and images inside
// a GLB) and MTL's PBR keys, normal, bump and alpha maps, as they reach the runtime scene.
#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "lucent/io/assimp_reader.h"
#include "lucent/io/mesh_reader.h"
#include "lucent/scene/build_scene.h"
#include "lucent/scene/surface_maps.h"
#include "test_scenes.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;
using testing::camera_scene;

fs::path fresh_dir(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("lucent-file-material-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void append_bytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}

// A w x h PNG of `channels` channels, every texel `texel`.
std::string png(int w, int h, int channels, std::vector<unsigned char> texel) {
    std::vector<unsigned char> pixels;
    for (int i = 0; i < w * h; ++i) pixels.insert(pixels.end(), texel.begin(), texel.end());
    std::string out;
    EXPECT_NE(
        stbi_write_png_to_func(append_bytes, &out, w, h, channels, pixels.data(), w * channels), 0);
    return out;
}

void write(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

void put_f32(std::string& s, float f) {
    char b[4];
    std::memcpy(b, &f, 4);
    s.append(b, 4);
}
void put_u32(std::string& s, uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
}

// The unit square in z = 0 with uvs: 48 bytes of positions, 32 of uvs, 12 of indices (+2 pad).
std::string square_buffer() {
    std::string b;
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) put_f32(b, x);
    for (float x : {0.f, 1.f, 1.f, 1.f, 1.f, 0.f, 0.f, 0.f}) put_f32(b, x);
    for (uint16_t i : {0, 1, 2, 0, 2, 3}) b.append(reinterpret_cast<const char*>(&i), 2);
    b.append(2, '\0');
    return b;
}

// glTF JSON for the square with material `material` and images `images` (a JSON list);
// `buffer` is the buffers[0] object, `extra_views` more bufferViews after the three.
std::string square_gltf(const std::string& material, const std::string& images,
                        const std::string& buffer, const std::string& extra_views = "") {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},)"
           R"("indices":2,"material":0}]}],"materials":[)" +
           material + R"(],"textures":[{"source":0},{"source":1},{"source":2},{"source":3}],)" +
           R"("images":)" + images + R"(,"buffers":[)" + buffer +
           R"(],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},)"
           R"({"buffer":0,"byteOffset":48,"byteLength":32},)"
           R"({"buffer":0,"byteOffset":80,"byteLength":12})" +
           extra_views +
           R"(],"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3",)"
           R"("min":[0,0,0],"max":[1,1,0]},{"bufferView":1,"componentType":5126,"count":4,)"
           R"("type":"VEC2"},{"bufferView":2,"componentType":5123,"count":6,"type":"SCALAR"}]})";
}

const char* kMetalRough =
    R"({"name":"m","pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,0.8],)"
    R"("metallicFactor":0.7,"roughnessFactor":0.3,"baseColorTexture":{"index":0},)"
    R"("metallicRoughnessTexture":{"index":1}},"normalTexture":{"index":2,"scale":0.5},)"
    R"("emissiveTexture":{"index":3},"emissiveFactor":[1,0.5,0.25],"alphaMode":"MASK",)"
    R"("alphaCutoff":0.3})";

// The scene of one mesh file with its own materials.
std::unique_ptr<Scene> scene_of(const fs::path& file) {
    SceneDesc d = camera_scene(4, 4, 40, {0.5f, 0.5f, 3}, {0.5f, 0.5f, 0}, {0, 1, 0}, 1);
    ShapeDesc mesh;
    mesh.kind = ShapeDesc::Kind::Mesh;
    mesh.file = file.string();
    d.shapes.push_back(mesh);
    return build_scene(d);
}

const ImageTexture& image_texture(const Scene& scene, int index) {
    EXPECT_GE(index, 0);
    return std::get<ImageTexture>(scene.textures.at(size_t(index)));
}

// glTF's metallic-roughness material, every map: what each becomes.
void expect_metal_rough(const Scene& scene) {
    ASSERT_GE(scene.materials.size(), 2u);  // the file's, then one for faces without
    const Material& m = scene.materials[0];
    EXPECT_EQ(scene.material_names[0].substr(scene.material_names[0].size() - 2), ":m");
    const auto* p = std::get_if<PrincipledBsdf>(&m.bsdf);
    ASSERT_NE(p, nullptr) << bsdf_name(m.bsdf);
    EXPECT_TRUE(m.typed);
    EXPECT_FLOAT_EQ(p->base_color.r, 0.5f);
    EXPECT_FLOAT_EQ(p->base_color.g, 0.25f);
    EXPECT_FLOAT_EQ(p->base_color.b, 1);
    EXPECT_FLOAT_EQ(p->metallic, 0.7f);
    EXPECT_FLOAT_EQ(p->roughness, 0.3f);
    EXPECT_FLOAT_EQ(m.roughness, 0.3f);
    EXPECT_FLOAT_EQ(p->eta, 1.5f);
    // The base colour is factor times texture.
    const ImageTexture& color = image_texture(scene, m.texture);
    EXPECT_FLOAT_EQ(color.tint.g, 0.25f);
    // One image, roughness from green and metallic from blue, as data.
    const ImageTexture& rough = image_texture(scene, m.roughness_texture);
    const ImageTexture& metal = image_texture(scene, m.metallic_texture);
    EXPECT_EQ(rough.channel, 1);
    EXPECT_EQ(metal.channel, 2);
    EXPECT_EQ(rough.image, metal.image);
    EXPECT_NEAR(rough.image->at(0, 0).g, 100 / 255.0f, 1e-6f);  // not sRGB-decoded
    const ImageTexture& normal = image_texture(scene, m.normal_texture);
    EXPECT_NEAR(normal.image->at(0, 0).r, 128 / 255.0f, 1e-6f);
    EXPECT_FALSE(m.normal_is_bump);
    EXPECT_FLOAT_EQ(m.normal_scale, 0.5f);
    EXPECT_FLOAT_EQ(m.emission.g, 0.5f);
    EXPECT_GE(m.emission_texture, 0);
    // MASK: coverage is the base colour's alpha (0.8 times the texture's 0.2 here) against 0.3.
    EXPECT_FLOAT_EQ(m.alpha, 0.8f);
    EXPECT_FLOAT_EQ(m.alpha_cutoff, 0.3f);
    EXPECT_GE(m.alpha_texture, 0);
    EXPECT_TRUE(scene.has_cutouts);
    SurfaceHit hit;
    ASSERT_TRUE(scene.intersect(Ray{Point3f(0.3f, 0.6f, 1), Vector3f(0, 0, -1)}, &hit));
    EXPECT_TRUE(is_cut_out(scene, m, hit));
}

TEST(FileMaterial, GltfMetallicRoughnessWithImagesBesideTheModel) {
    fs::path dir = fresh_dir("gltf");
    write(dir / "quad.bin", square_buffer());
    write(dir / "base.png", png(2, 2, 4, {255, 255, 255, 51}));
    write(dir / "mr.png", png(2, 2, 3, {0, 100, 200}));
    write(dir / "normal map.png", png(2, 2, 3, {128, 128, 255}));
    write(dir / "emit.png", png(2, 2, 3, {255, 255, 255}));
    std::string images =
        R"([{"uri":"base.png"},{"uri":"mr.png"},{"uri":"normal%20map.png"},{"uri":"emit.png"}])";
    write(dir / "quad.gltf",
          square_gltf(kMetalRough, images, R"({"byteLength":94,"uri":"quad.bin"})"));
    expect_metal_rough(*scene_of(dir / "quad.gltf"));
    fs::remove_all(dir);
}

TEST(FileMaterial, GlbWithEmbeddedImages) {
    std::string bin = square_buffer();
    std::string views, images = "[";
    for (const std::string& image :
         {png(2, 2, 4, {255, 255, 255, 51}), png(2, 2, 3, {0, 100, 200}),
          png(2, 2, 3, {128, 128, 255}), png(2, 2, 3, {255, 255, 255})}) {
        int view = 3 + int(images.size() > 1 ? std::count(images.begin(), images.end(), '{') : 0);
        views += ",{\"buffer\":0,\"byteOffset\":" + std::to_string(bin.size()) +
                 ",\"byteLength\":" + std::to_string(image.size()) + "}";
        images += std::string(images.size() > 1 ? "," : "") +
                  "{\"bufferView\":" + std::to_string(view) + ",\"mimeType\":\"image/png\"}";
        bin += image;
        while (bin.size() % 4 != 0) bin.push_back('\0');
    }
    images += "]";
    std::string json = square_gltf(kMetalRough, images,
                                   "{\"byteLength\":" + std::to_string(bin.size()) + "}", views);
    while (json.size() % 4 != 0) json += ' ';
    std::string glb;
    put_u32(glb, 0x46546C67);  // "glTF"
    put_u32(glb, 2);
    put_u32(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put_u32(glb, uint32_t(json.size()));
    put_u32(glb, 0x4E4F534A);  // "JSON"
    glb += json;
    put_u32(glb, uint32_t(bin.size()));
    put_u32(glb, 0x004E4942);  // "BIN\0"
    glb += bin;
    fs::path dir = fresh_dir("glb");
    write(dir / "quad.glb", glb);
    expect_metal_rough(*scene_of(dir / "quad.glb"));
    fs::remove_all(dir);
}

TEST(FileMaterial, GltfDefaultsAndOpaqueAlpha) {
    // pbrMetallicRoughness left out: glTF's rough white metal; OPAQUE ignores the alpha.
    fs::path dir = fresh_dir("gltf-defaults");
    write(dir / "quad.bin", square_buffer());
    write(dir / "a.png", png(1, 1, 4, {255, 255, 255, 0}));
    std::string images = R"([{"uri":"a.png"},{"uri":"a.png"},{"uri":"a.png"},{"uri":"a.png"}])";
    write(dir / "quad.gltf",
          square_gltf(R"({"name":"plain","pbrMetallicRoughness":{"baseColorFactor":[1,1,1,0]}})",
                      images, R"({"byteLength":94,"uri":"quad.bin"})"));
    auto scene = scene_of(dir / "quad.gltf");
    const Material& m = scene->materials[0];
    const auto& p = std::get<PrincipledBsdf>(m.bsdf);
    EXPECT_FLOAT_EQ(p.metallic, 1);
    EXPECT_FLOAT_EQ(p.roughness, 1);
    EXPECT_EQ(m.texture, -1);
    EXPECT_FALSE(m.has_cutout());
    EXPECT_FALSE(scene->has_cutouts);
    fs::remove_all(dir);
}

// An OBJ square (uvs 0 to 1) using material `name` of the MTL text `mtl`, beside `images`.
fs::path obj_with_mtl(const fs::path& dir, const std::string& mtl) {
    std::ofstream(dir / "square.mtl") << mtl;
    std::ofstream(dir / "square.obj") << "mtllib square.mtl\n"
                                         "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                         "usemtl a\nf 1/1 2/2 3/3 4/4\n";
    return dir / "square.obj";
}

TEST(FileMaterial, MtlPbrKeysMakeAPrincipledMaterial) {
    fs::path dir = fresh_dir("mtl-pbr");
    // The mask is 0 on its left column: u < 0.5 is cut out.
    const unsigned char mask[2] = {0, 255};
    ASSERT_NE(stbi_write_png((dir / "mask.png").c_str(), 2, 1, 1, mask, 2), 0);
    write(dir / "n.png", png(2, 2, 3, {128, 128, 255}));
    write(dir / "rough.png", png(1, 1, 1, {128}));
    fs::path obj = obj_with_mtl(dir,
                                "newmtl a\nKd 0.2 0.4 0.6\nPr 0.25\nPm 1\nNi 1.45\nmap_d mask.png\n"
                                "norm n.png\nmap_Pr rough.png\n");
    std::vector<std::string> warnings;
    TriangleMesh mesh = read_mesh(obj.string(), &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    ASSERT_EQ(mesh.file_materials.size(), 1u);
    EXPECT_TRUE(mesh.file_materials[0].principled);

    auto scene = scene_of(obj);
    const Material& m = scene->materials[0];
    const auto* p = std::get_if<PrincipledBsdf>(&m.bsdf);
    ASSERT_NE(p, nullptr) << bsdf_name(m.bsdf);
    EXPECT_FLOAT_EQ(p->base_color.g, 0.4f);
    EXPECT_FLOAT_EQ(p->metallic, 1);
    EXPECT_FLOAT_EQ(p->roughness, 0.25f);
    EXPECT_FLOAT_EQ(p->eta, 1.45f);
    EXPECT_NEAR(image_texture(*scene, m.roughness_texture).image->at(0, 0).r, 128 / 255.0f, 1e-6f);
    EXPECT_FALSE(m.normal_is_bump);
    EXPECT_NEAR(image_texture(*scene, m.normal_texture).image->at(0, 0).b, 1, 1e-6f);
    EXPECT_GE(m.alpha_texture, 0);
    EXPECT_FLOAT_EQ(m.alpha_cutoff, 0.5f);
    EXPECT_FALSE(m.is_transmissive());
    for (float x : {0.1f, 0.9f}) {
        SurfaceHit hit;
        ASSERT_TRUE(scene->intersect(Ray{Point3f(x, 0.5f, 1), Vector3f(0, 0, -1)}, &hit));
        EXPECT_EQ(is_cut_out(*scene, m, hit), x < 0.5f) << x;
        // A flat normal map: the normal stays +z (8-bit 128 is 0.502: within half a degree).
        EXPECT_GT(mapped_shading_normal(*scene, m, hit).z, 0.9999f);
    }
    fs::remove_all(dir);
}

TEST(FileMaterial, MtlWithoutPbrKeysKeepsWhittedsWeightsAndItsMaps) {
    fs::path dir = fresh_dir("mtl-whitted");
    write(dir / "spec.png", png(1, 1, 3, {255, 255, 255}));
    write(dir / "height.png", png(4, 4, 1, {100}));
    fs::path obj = obj_with_mtl(dir,
                                "newmtl a\nKd 0.5 0.5 0.5\nKs 0.2 0.2 0.2\nNs 50\n"
                                "map_Ks spec.png\nmap_Ns spec.png\nmap_Bump -bm 0.02 height.png\n");
    std::vector<std::string> warnings;
    read_mesh(obj.string(), &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    auto scene = scene_of(obj);
    const Material& m = scene->materials[0];
    EXPECT_FALSE(m.typed);
    EXPECT_TRUE(std::holds_alternative<PlasticBsdf>(m.bsdf)) << bsdf_name(m.bsdf);
    EXPECT_GE(m.specular_texture, 0);
    EXPECT_GE(m.shininess_texture, 0);
    // A grey image is heights: a bump map of -bm's scale.
    EXPECT_TRUE(m.normal_is_bump);
    EXPECT_FLOAT_EQ(m.normal_scale, 0.02f);
    EXPECT_FALSE(scene->has_cutouts);
    fs::remove_all(dir);

    // The same key naming a bluish image of unit vectors is a normal map (Blender writes them so).
    dir = fresh_dir("mtl-bump-normal");
    write(dir / "n.png", png(4, 4, 3, {150, 110, 240}));
    obj = obj_with_mtl(dir, "newmtl a\nKd 1 1 1\nmap_Bump n.png\n");
    scene = scene_of(obj);
    EXPECT_FALSE(scene->materials[0].normal_is_bump);
    EXPECT_GE(scene->materials[0].normal_texture, 0);
    fs::remove_all(dir);
}

TEST(FileMaterial, MissingTextureNamesTheSceneLineAndTheFile) {
    fs::path dir = fresh_dir("mtl-missing");
    fs::path obj = obj_with_mtl(dir, "newmtl a\nKd 1 1 1\nnorm nowhere.png\n");
    SceneDesc d = camera_scene(4, 4, 40, {0.5f, 0.5f, 3}, {0.5f, 0.5f, 0}, {0, 1, 0}, 1);
    ShapeDesc mesh;
    mesh.kind = ShapeDesc::Kind::Mesh;
    mesh.file = obj.string();
    mesh.loc = SourceLoc{"scene.yaml", 7, 3};
    d.shapes.push_back(mesh);
    try {
        build_scene(d);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().file, "scene.yaml");
        EXPECT_EQ(e.loc().line, 7);
        EXPECT_NE(std::string(e.what()).find("nowhere.png"), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace lucent
