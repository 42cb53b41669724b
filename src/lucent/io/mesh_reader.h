// SPDX-License-Identifier: MIT
// Reading triangle meshes from files (Wavefront OBJ through tinyobjloader).
#pragma once

#include <string>
#include <vector>

#include "lucent/geometry/mesh.h"

namespace lucent {

/// True if the path names a mesh format Lucent reads (by extension).
bool is_mesh_file(const std::string& path);

/// Reads any mesh file Lucent knows (OBJ, PLY, STL, glTF/GLB), by extension.
TriangleMesh read_any_mesh(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// True for the extensions read_any_mesh accepts.
bool is_any_mesh_file(const std::string& path);

/// How read_mesh parses an OBJ: Auto keeps the values of a file of triangles without materials
/// as the strict check reads them, in chunks of lines on all cores (check_obj), and reads the
/// others with tinyobjloader's LoadObj; the other two force one (Chunks only for such files,
/// in chunks whatever the size), for tests and benchmarks.
enum class ObjParser { Auto, Chunks, LoadObj };

/// Reads an OBJ file into one mesh: polygons are triangulated, normals and uvs kept when every
/// face has them. Throws Error naming the file on bad input (bad indices, non-finite numbers).
TriangleMesh read_mesh(const std::string& path, std::vector<std::string>* warnings = nullptr,
                       ObjParser parser = ObjParser::Auto);

}  // namespace lucent
