// SPDX-License-Identifier: MIT
// A strict pass over an OBJ file's numbers, before tinyobjloader reads it leniently.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lucent/core/huge_page_allocator.h"

namespace lucent {

/// What an OBJ file declares, counted while check_obj reads it.
struct ObjCounts {
    uint64_t positions = 0, uvs = 0, normals = 0;
    uint64_t corners = 0;    ///< Vertex references of all faces.
    uint64_t triangles = 0;  ///< Triangles the faces make (n - 2 for a face of n corners).
    bool materials = false;  ///< A usemtl or mtllib line.
};

/// A face corner's 0-based indices (OBJ's v/vt/vn), -1 where the corner has none.
struct ObjCorner {
    int position = -1, uv = -1, normal = -1;
};

/// The values of a file of triangles without materials, read by check_obj as it checks them,
/// so that such a file (most large meshes) is read once: xyz, uv and xyz in file order, and
/// the corners of each chunk of lines (joined in file order, they are the file's).
struct ObjValues {
    template <typename T>
    using Array = std::vector<T, HugePageAllocator<T>>;  ///< Fewer page faults as it fills.
    Array<float> positions, uvs, normals;
    std::vector<Array<ObjCorner>> corners;
};

/// Checks every number of the v, vt, vn and f lines, which tinyobjloader would otherwise turn
/// into 0 (a word, a missing number) or infinity (1e999), or accept out of range (an index past
/// the vertices): coordinates must be finite floats, face indices must name defined vertices,
/// uvs and normals. Throws Error at the offending line; `path` names the file in errors.
/// Files over a MiB are checked in kObjChunks chunks of lines on all cores, with the same
/// result; parts > 0 asks for that many chunks whatever the size (for tests). With `values`,
/// a file whose faces are all triangles, without usemtl or mtllib, has its values kept there
/// (a coordinate as the float nearest its double, as tinyobjloader rounds it); any other file
/// leaves `values` empty. Before keeping anything it checks the memory that reading needs
/// (check_memory, from the lines that start with v and f), and throws Error if it is too much.
ObjCounts check_obj(std::string_view text, const std::string& path, int parts = 0,
                    ObjValues* values = nullptr);

/// The peak memory of reading an OBJ file, a vertex and a triangle at a time, for the memory
/// check: measured on OBJ grids and triangle soups (the values kept or tinyobjloader's arrays,
/// then the TriangleMesh).
inline constexpr uint64_t kObjBytesPerVertex = 48;
inline constexpr uint64_t kObjBytesPerTriangle = 160;

/// Chunks of whole lines that check_obj and the OBJ parser split a large file into.
inline constexpr int kObjChunks = 8;

/// The text split into about `parts` chunks of whole lines, each ending after a \n (a \r\n
/// pair stays together; a file without \n is one chunk).
std::vector<std::string_view> obj_line_chunks(std::string_view text, int parts);

}  // namespace lucent
