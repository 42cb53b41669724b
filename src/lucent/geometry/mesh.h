// SPDX-License-Identifier: MIT
// Triangle meshes: shared vertex, normal and uv arrays and many triangles indexing them.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lucent/core/bounds.h"
#include "lucent/core/vector.h"

namespace lucent {

/// An image a mesh file's material refers to: a file beside the mesh, or one inside it (GLB).
struct FileTexture {
    /// The image file, resolved against the mesh's folder; for an embedded image a name that
    /// tells it apart ("MESH#*0"), used in errors and as a cache key.
    std::string file;
    /// The encoded image (PNG, JPEG) when it is inside the mesh file, else null.
    std::shared_ptr<const std::vector<unsigned char>> embedded;
    std::string wrap = "repeat";  ///< repeat, clamp or mirror (glTF samplers, MTL -clamp).
    float scale_u = 1, scale_v = 1;  ///< MTL -s.

    bool empty() const { return file.empty(); }
};

/// A material as a mesh file describes it (OBJ's MTL, glTF's metallic-roughness), before it
/// becomes a Lucent material (docs/scene-format.md gives the mapping).
struct FileMaterial {
    std::string name;
    float kd[3] = {0.8f, 0.8f, 0.8f};  ///< Kd, glTF baseColorFactor's RGB
    float ks[3] = {0, 0, 0};           ///< Ks
    float ke[3] = {0, 0, 0};           ///< Ke (emission), glTF emissiveFactor
    float ns = 0;                      ///< Ns, Phong exponent
    float ni = 1;                      ///< Ni, index of refraction
    float dissolve = 1;                ///< d, or 1 - Tr: 1 is opaque; glTF base colour alpha
    int illum = 2;                     ///< 3 and 5 mirror, 4, 6, 7 and 9 glass
    FileTexture map_kd;                ///< map_Kd, glTF baseColorTexture
    bool kd_scales_map = false;        ///< glTF: the colour is kd times map_kd (MTL: map_kd alone)
    FileTexture map_ks;                ///< map_Ks: scales Ks
    FileTexture map_ns;                ///< map_Ns: scales Ns

    /// Physically based: glTF's metallic-roughness model, or an MTL with Pr, Pm, map_Pr, map_Pm
    /// or map_Ke (the PBR extension); a PrincipledBsdf rather than Whitted's weights.
    bool principled = false;
    float roughness = 1;   ///< Pr, glTF roughnessFactor (perceptual)
    float metallic = 0;    ///< Pm, glTF metallicFactor
    float transmission = 0;  ///< glTF KHR_materials_transmission's factor
    FileTexture map_roughness;  ///< map_Pr; for glTF the metallicRoughness image (roughness: G)
    FileTexture map_metallic;   ///< map_Pm; for glTF the metallicRoughness image (metallic: B)
    bool packed_metallic_roughness = false;  ///< glTF: read G and B of the images above
    FileTexture map_ke;    ///< map_Ke, glTF emissiveTexture: scales Ke
    FileTexture map_normal;  ///< norm, glTF normalTexture, or map_Bump holding a normal map
    FileTexture map_bump;    ///< map_Bump / bump holding heights
    float normal_scale = 1;  ///< glTF normalTexture.scale, or map_Bump's -bm
    FileTexture map_alpha;   ///< map_d (its alpha, or its grey)
    /// Coverage is the base colour image's alpha (glTF alphaMode MASK): map_alpha is map_kd.
    bool alpha_from_color = false;
    bool alpha_mask = false;  ///< Cut out where coverage < alpha_cutoff (map_d, glTF MASK)
    float alpha_cutoff = 0.5f;
};

/// An indexed triangle mesh. Normals and uvs are either empty or one per position.
struct TriangleMesh {
    std::string name;
    std::vector<Point3f> positions;
    std::vector<Normal3f> normals;
    std::vector<std::array<float, 2>> uvs;
    std::vector<uint32_t> indices;  ///< Three per triangle, counter-clockwise seen from the front.
    std::vector<int> materials;     ///< One per triangle, or empty when all use `material`.
    int material = 0;
    /// What the file says about its materials; `materials` indexes this until build_scene maps
    /// them to the scene's materials (-1: none given in the file).
    std::vector<FileMaterial> file_materials;

    size_t triangle_count() const { return indices.size() / 3; }
    const Point3f& vertex(size_t tri, int k) const { return positions[indices[3 * tri + k]]; }
    int material_of(size_t tri) const { return materials.empty() ? material : materials[tri]; }
    Bounds3f bounds() const {
        Bounds3f b;
        for (const Point3f& p : positions) b.extend(p);
        return b;
    }
};

}  // namespace lucent
