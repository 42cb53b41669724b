// SPDX-License-Identifier: MIT
// OBJ through tinyobjloader: (position, normal, uv) index triples become shared vertices.
#include "lucent/io/mesh_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string_view>
#include <unordered_map>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "lucent/core/error.h"
#include "lucent/core/memory_budget.h"
#include "lucent/io/assimp_reader.h"
#include "lucent/io/file_io.h"
#include "lucent/io/obj_check.h"
#include "lucent/io/ply_reader.h"

namespace lucent {
namespace fs = std::filesystem;

bool is_mesh_file(const std::string& path) {
    std::string ext = lower_extension(path);
    return ext == ".obj";
}

namespace {

struct KeyHash {
    size_t operator()(const std::array<int, 3>& k) const {
        return (size_t(uint32_t(k[0])) * 73856093u) ^ (size_t(uint32_t(k[1])) * 19349663u) ^
               (size_t(uint32_t(k[2])) * 83492791u);
    }
};

// What the mesh is made from, however the file was parsed: the check's values (the attribute
// arrays and the corners' 0-based indices, -1 for none, in chunks in file order), or LoadObj's
// in the same form, and the faces' materials.
struct ObjData : ObjValues {
    std::vector<int> material_ids;  ///< A face's material (file order); empty without materials.
};

// Builds the mesh from the parsed attributes and corners (the same for either parser).
TriangleMesh assemble_mesh(const std::string& path, const ObjData& d, TriangleMesh mesh) {
    SourceLoc loc{path, 0, 0};
    size_t n_positions = d.positions.size() / 3;
    size_t n_normals = d.normals.size() / 3;
    size_t n_uvs = d.uvs.size() / 2;
    for (float v : d.positions)
        if (!std::isfinite(v)) throw Error(loc, "vertex coordinate is not a finite number");

    // Normals and uvs are kept only if every corner of every face has them.
    bool all_normals = n_normals > 0, all_uvs = n_uvs > 0;
    size_t n_corners = 0;
    for (const ObjValues::Array<ObjCorner>& chunk : d.corners) {
        n_corners += chunk.size();
        for (const ObjCorner& c : chunk) {
            if (c.position < 0 || size_t(c.position) >= n_positions)
                throw Error(loc, fmt::format("face refers to vertex {} of {}", c.position + 1,
                                             n_positions));
            if (c.normal < 0 || size_t(c.normal) >= n_normals) all_normals = false;
            if (c.uv < 0 || size_t(c.uv) >= n_uvs) all_uvs = false;
        }
    }
    if (n_corners == 0) throw Error(loc, "the OBJ file has no faces");
    if (n_corners % 3 != 0) throw Error(loc, "faces did not triangulate");

    // Corners become shared vertices, numbered in the order they are first met. Nearly every
    // position is met with one (normal, uv) pair: the first is kept beside the position, and
    // only other pairs go to a hash map (a map for every corner cost a sixth of loading).
    constexpr uint32_t kUnseen = 0xFFFFFFFFu;
    struct First {
        uint32_t vertex = kUnseen;
        int normal = -1, uv = -1;
    };
    ObjValues::Array<First> first(n_positions);
    std::unordered_map<std::array<int, 3>, uint32_t, KeyHash> others;
    mesh.indices.reserve(n_corners);
    mesh.positions.reserve(n_positions);
    auto add_vertex = [&](int v, int n, int t) {
        auto index = static_cast<uint32_t>(mesh.positions.size());
        const float* p = &d.positions[3 * size_t(v)];
        mesh.positions.emplace_back(p[0], p[1], p[2]);
        if (all_normals) {
            const float* q = &d.normals[3 * size_t(n)];
            Normal3f nn(q[0], q[1], q[2]);
            float len = length(nn);
            mesh.normals.push_back(len > 0 && std::isfinite(len) ? nn * (1 / len)
                                                                 : Normal3f(0, 0, 0));
        }
        if (all_uvs) {
            const float* q = &d.uvs[2 * size_t(t)];
            mesh.uvs.push_back({q[0], q[1]});
        }
        return index;
    };
    if (!mesh.file_materials.empty())
        for (int id : d.material_ids)
            mesh.materials.push_back(id >= 0 && size_t(id) < mesh.file_materials.size() ? id : -1);
    for (const ObjValues::Array<ObjCorner>& chunk : d.corners) {
        for (const ObjCorner& c : chunk) {
            const int v = c.position, n = all_normals ? c.normal : -1, t = all_uvs ? c.uv : -1;
            First& f = first[size_t(v)];
            if (f.vertex == kUnseen) {
                f = First{add_vertex(v, n, t), n, t};
                mesh.indices.push_back(f.vertex);
            } else if (f.normal == n && f.uv == t) {
                mesh.indices.push_back(f.vertex);
            } else {
                auto [it, inserted] = others.try_emplace(std::array<int, 3>{v, n, t}, 0);
                if (inserted) it->second = add_vertex(v, n, t);
                mesh.indices.push_back(it->second);
            }
        }
    }
    if (!mesh.file_materials.empty() && mesh.materials.size() != mesh.triangle_count())
        throw Error(loc, "material ids do not match the faces");
    return mesh;
}

}  // namespace

TriangleMesh read_mesh(const std::string& path, std::vector<std::string>* warnings,
                       ObjParser parser) {
    SourceLoc loc{path, 0, 0};
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(loc, "no such file");
    if (!is_mesh_file(path)) throw Error(loc, "unknown mesh format (Lucent reads .obj)");
    // tinyobjloader reads a word as 0 and 1e999 as infinity, with no line: check first.
    auto file = std::make_unique<FileText>(path);
    std::string_view text = file->view();
    // Chunks for files over a MiB; always, when asked for (tests).
    const int parts = parser == ObjParser::Chunks || text.size() > (1 << 20) ? kObjChunks : 1;
    // A file of triangles without materials (most large meshes) is read as it is checked: its
    // values (12 bytes a vertex and 36 a triangle) are kept then, once check_obj has checked
    // the memory they need.
    ObjData d;
    ObjCounts counts = check_obj(text, path, parts, parser == ObjParser::LoadObj ? nullptr : &d);
    file.reset();
    check_memory(loc,
                 fmt::format("reading {} vertices and {} triangles", counts.positions,
                             counts.triangles),
                 kObjBytesPerVertex * counts.positions + kObjBytesPerTriangle * counts.triangles);
    TriangleMesh mesh;
    mesh.name = fs::path(path).filename().string();
    const bool triangles_only = counts.corners == 3 * counts.triangles && !counts.materials;
    if (parser == ObjParser::Chunks && !triangles_only)
        throw Error(loc, "the chunked OBJ reader reads triangles without materials only");
    if (parser != ObjParser::LoadObj && triangles_only)
        return assemble_mesh(path, d, std::move(mesh));  // the check kept the values in d
    // Any other file goes to tinyobjloader's LoadObj, which triangulates polygons and reads
    // materials, called as tinyobj::ObjReader::ParseFromFile calls it (materials beside the
    // file). Its arrays are copied into ObjData's and freed as they are.
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    const size_t slash = path.find_last_of("/\\");
    const std::string mtl_dir = slash == std::string::npos ? std::string() : path.substr(0, slash);
    const bool triangulate = true, vertex_colors = false;
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(),
                          mtl_dir.c_str(), triangulate, vertex_colors)) {
        while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
        throw Error(loc, "cannot read OBJ: " + (err.empty() ? std::string("unknown error") : err));
    }
    if (warnings && !warn.empty()) {
        while (!warn.empty() && (warn.back() == '\n' || warn.back() == '\r')) warn.pop_back();
        warnings->push_back(path + ": warning: " + warn);
    }
    d.positions.assign(attrib.vertices.begin(), attrib.vertices.end());
    d.normals.assign(attrib.normals.begin(), attrib.normals.end());
    d.uvs.assign(attrib.texcoords.begin(), attrib.texcoords.end());
    attrib = tinyobj::attrib_t();
    for (tinyobj::shape_t& shape : shapes) {
        ObjValues::Array<ObjCorner>& corners = d.corners.emplace_back();
        corners.reserve(shape.mesh.indices.size());
        for (const tinyobj::index_t& i : shape.mesh.indices)
            corners.push_back({i.vertex_index, i.texcoord_index, i.normal_index});
        d.material_ids.insert(d.material_ids.end(), shape.mesh.material_ids.begin(),
                              shape.mesh.material_ids.end());
        shape = tinyobj::shape_t();  // freed as it is joined
    }
    for (const tinyobj::material_t& m : materials) {
        FileMaterial f;
        f.name = m.name;
        for (int k = 0; k < 3; ++k) {
            f.kd[k] = m.diffuse[k];
            f.ks[k] = m.specular[k];
            f.ke[k] = m.emission[k];
        }
        f.ns = m.shininess;
        f.ni = m.ior;
        f.dissolve = m.dissolve;
        f.illum = m.illum;
        const fs::path folder = fs::path(path).parent_path();
        auto texture = [&](const std::string& name, const tinyobj::texture_option_t& option) {
            FileTexture t;
            if (name.empty()) return t;
            t.file = (folder / name).lexically_normal().string();
            t.wrap = option.clamp ? "clamp" : "repeat";
            t.scale_u = option.scale[0];
            t.scale_v = option.scale[1];
            return t;
        };
        f.map_kd = texture(m.diffuse_texname, m.diffuse_texopt);
        f.map_ks = texture(m.specular_texname, m.specular_texopt);
        f.map_ns = texture(m.specular_highlight_texname, m.specular_highlight_texopt);
        f.map_ke = texture(m.emissive_texname, m.emissive_texopt);
        f.map_alpha = texture(m.alpha_texname, m.alpha_texopt);
        f.alpha_mask = !f.map_alpha.empty();
        // `norm` is a tangent-space normal map; map_Bump and bump hold heights, or a normal map
        // (as Blender writes them), which build_scene tells apart by the image.
        f.map_normal = texture(m.normal_texname, m.normal_texopt);
        if (f.map_normal.empty()) {
            f.map_bump = texture(m.bump_texname, m.bump_texopt);
            f.normal_scale = m.bump_texopt.bump_multiplier;
        }
        // The PBR extension (exocortex.com/blog/extending_wavefront_mtl_to_support_pbr):
        // tinyobjloader reads absent Pr and Pm as 0, so any of these non-zero or mapped counts.
        f.map_roughness = texture(m.roughness_texname, m.roughness_texopt);
        f.map_metallic = texture(m.metallic_texname, m.metallic_texopt);
        f.principled = m.roughness > 0 || m.metallic > 0 || !f.map_roughness.empty() ||
                       !f.map_metallic.empty() || !f.map_ke.empty();
        // A map alone stands for the whole range: it scales a factor of 1.
        f.roughness = m.roughness > 0 || f.map_roughness.empty() ? m.roughness : 1.0f;
        f.metallic = m.metallic > 0 || f.map_metallic.empty() ? m.metallic : 1.0f;
        if (!f.map_ke.empty() && f.ke[0] == 0 && f.ke[1] == 0 && f.ke[2] == 0)
            f.ke[0] = f.ke[1] = f.ke[2] = 1;
        // Fields Lucent does not use yet are named, so that a user knows why a look differs.
        const std::pair<const char*, const std::string*> unsupported[] = {
            {"map_Ka", &m.ambient_texname},   {"disp", &m.displacement_texname},
            {"refl", &m.reflection_texname},  {"map_Ps", &m.sheen_texname}};
        for (const auto& [field, value] : unsupported)
            if (warnings && !value->empty())
                warnings->push_back(path + ": warning: material '" + m.name + "': " + field +
                                    " is not supported (ignored)");
        if (warnings && !m.normal_texname.empty() && !m.bump_texname.empty())
            warnings->push_back(path + ": warning: material '" + m.name +
                                "': both norm and map_Bump given; map_Bump is ignored");
        mesh.file_materials.push_back(f);
    }
    return assemble_mesh(path, d, std::move(mesh));
}

bool is_any_mesh_file(const std::string& path) {
    return is_mesh_file(path) || is_assimp_mesh_file(path);
}

TriangleMesh read_any_mesh(const std::string& path, std::vector<std::string>* warnings) {
    std::string ext = lower_extension(path);
    // assimp 5.2 keeps one triangle of each strip, so strips take Lucent's own PLY reader.
    if (ext == ".ply" && ply_has_triangle_strips(path)) return read_ply(path);
    if (is_assimp_mesh_file(path)) return read_assimp_mesh(path, warnings);
    return read_mesh(path, warnings);
}

}  // namespace lucent
