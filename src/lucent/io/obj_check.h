// SPDX-License-Identifier: MIT
// A strict pass over an OBJ file's numbers, before tinyobjloader reads it leniently.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace lucent {

/// What an OBJ file declares, counted while check_obj reads it.
struct ObjCounts {
    uint64_t positions = 0, uvs = 0, normals = 0;
    uint64_t corners = 0;    ///< Vertex references of all faces.
    uint64_t triangles = 0;  ///< Triangles the faces make (n - 2 for a face of n corners).
};

/// Checks every number of the v, vt, vn and f lines, which tinyobjloader would otherwise turn
/// into 0 (a word, a missing number) or infinity (1e999), or accept out of range (an index past
/// the vertices): coordinates must be finite floats, face indices must name defined vertices,
/// uvs and normals. Throws Error at the offending line; `path` names the file in errors.
ObjCounts check_obj(std::string_view text, const std::string& path);

}  // namespace lucent
