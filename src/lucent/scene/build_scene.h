// SPDX-License-Identifier: MIT
// Validation of a SceneDesc and construction of the runtime Scene.
#pragma once

#include <memory>

#include "lucent/scene/scene.h"
#include "lucent/scene/scene_desc.h"

namespace lucent {

/// Which accelerator traces the rays.
/// Lucent's BVH (spatial splits for meshes with large triangles), the same with object
/// splits only or spatial splits for every mesh, the brute-force scan, or Embree 3.
enum class AccelKind { Bvh, Linear, Embree, BvhObjectSplits, BvhSpatialSplits };

/// The accelerator of the given kind over shapes (threads = 0: all cores, for the build).
std::unique_ptr<Accel> make_accel(const ShapeSet& shapes, AccelKind kind, int threads = 0);

/// The bounds of every bounded shape (planes are not), moving ones over their whole motion.
Bounds3f shape_set_bounds(const ShapeSet& shapes);

/// Checks every entity (throwing Error at its SourceLoc) and builds the runtime scene.
std::unique_ptr<Scene> build_scene(const SceneDesc& desc, AccelKind accel = AccelKind::Bvh);

/// build_scene, freeing desc's polygon list before the accelerator is built (a lower peak).
std::unique_ptr<Scene> build_scene(SceneDesc&& desc, AccelKind accel = AccelKind::Bvh);

}  // namespace lucent
