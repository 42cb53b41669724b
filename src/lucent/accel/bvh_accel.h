// SPDX-License-Identifier: MIT
// Lucent's accelerator: a two-level BVH of 8-wide nodes. Each mesh has its own bottom-level tree
// with packed triangle leaves (Triangle16 with AVX-512, Triangle8 with AVX, else Triangle4),
// and the polygons, spheres, moving spheres, cones and disks one each with Polygon4, Sphere16
// (Sphere8 with AVX alone, Sphere4 with SSE), moving spheres as wide, Cone4 and Disk4 leaves; a
// top-level tree over those instances joins them (up to four are tested one after the other
// instead). Planes are unbounded and tested on their own.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "lucent/accel/accel.h"
#include "lucent/accel/bvh_node.h"
#include "lucent/accel/cone4.h"
#include "lucent/accel/disk4.h"
#include "lucent/accel/polygon4.h"
#include "lucent/accel/sphere_packet.h"
#include "lucent/accel/triangle_packet.h"
#include "lucent/core/bounds.h"

namespace lucent {

/// Bounds of one non-mesh shape (planes give an empty box: they are not put in the hierarchy);
/// for a moving shape, of its whole motion.
Bounds3f shape_bounds(const ShapeSet& shapes, PrimRef ref);

/// World bounds of a mesh placement from the mesh's own bounds; for a moving instance, of its
/// whole motion.
Bounds3f instance_bounds(const MeshInstance& instance, const Bounds3f& object_bounds);

/// How the meshes' trees split their triangles: object splits only (binned SAH), spatial splits
/// as well (SBVH: more references, tighter boxes where large triangles overlap small ones), or
/// (Auto) spatial splits for the meshes that has_large_triangles picks.
enum class BvhSplits { Auto, Object, Spatial };

/// Auto's test: whether the largest thousandth of the triangles (at least one) holds more than
/// kLargeTriangleShare of the surface area of all the triangles' boxes. Measured
/// (docs/performance.md): spatial splits build 5 to 8 times slower and change rays little on
/// evenly tessellated meshes (bunny, teapot, suzanne: shares of 0.002 to 0.011), and take a
/// mesh with large triangles among small ones (the bunny with walls across it: 0.61) from
/// 0.77x to 1.13x Embree's speed on camera rays.
inline constexpr float kLargeTriangleShare = 0.05f;
bool has_large_triangles(const TriangleMesh& mesh);

/// Bytes the BVH over `primitives` takes while it is built, the largest bottom-level tree
/// (`largest` primitives, the biggest mesh) being built last. Kept: 64 a primitive, triangle
/// packets (at most 160 bytes per 4, reserved for one in 3 of 4 lanes), sphere packets
/// (160 bytes per 4 or per 8, for one in 3) and 256-byte wide nodes. While a
/// tree is built: its BuildPrims (48) and the binary nodes it touches; with spatial splits (for
/// meshes with large triangles) also the references of a node and its children (measured: 58
/// to 88 bytes a triangle more at the peak, from the bunny to three of them), counted for the
/// largest mesh whichever way it is built.
/// Measured: four meshes of 2 million triangles built one after another add 533 MB to the peak
/// RSS, this estimate 640.
inline uint64_t bvh_bytes(uint64_t primitives, uint64_t largest) {
    return 64 * primitives + 64 * largest + 96 * largest;
}

/// Bytes the polygons' tree takes beyond bvh_bytes' 64 a primitive: the 144-byte Polygon4 blocks
/// and their outlines' 32 bytes a corner, counted for blocks a little under half full. Measured
/// (all of the tree, over all its polygons): 119 bytes a polygon for outlines of 4 to 10
/// corners, 138 for stars of 10; with bvh_bytes' 64, this estimate gives 244 and 304.
inline uint64_t polygon_tree_bytes(uint64_t polygons, uint64_t corners) {
    return 80 * polygons + 16 * corners;
}

class BvhAccel final : public Accel {
public:
    /// Builds over the shapes, which must outlive the accelerator; threads = 0 uses all cores.
    explicit BvhAccel(const ShapeSet& shapes, int threads = 0,
                      BvhSplits splits = BvhSplits::Auto);
    // Not copied: the polygon packets point into this accelerator's outlines.
    BvhAccel(const BvhAccel&) = delete;
    BvhAccel& operator=(const BvhAccel&) = delete;
    bool intersect(const Ray& ray, PrimHit* hit) const override;
    bool occluded(const Ray& ray) const override;
    bool occluded_cached(const Ray& ray, ShadowCache* cache) const override;
    /// intersect, also adding the nodes visited (interior and leaf, both levels; planes are
    /// outside the tree) to *nodes: for the bvh_nodes debug image, off the rendering path.
    bool intersect_counting(const Ray& ray, PrimHit* hit, uint32_t* nodes) const;

    /// Memory of nodes and leaves.
    size_t bytes() const;
    /// Triangle references in the meshes' leaves: the triangles, and the copies spatial splits
    /// made.
    size_t triangle_references() const;
    size_t node_count() const;

private:
    struct MeshTree {
        WideBvh bvh;
        std::vector<MeshPacket, HugePageAllocator<MeshPacket>> packets;
    };
    /// A bottom-level tree placed in the scene: a mesh instance index, or one of these.
    static constexpr uint32_t kPolygonsInstance = 0xFFFFFFFFu;
    static constexpr uint32_t kSpheresInstance = 0xFFFFFFFEu;
    static constexpr uint32_t kConesInstance = 0xFFFFFFFDu;
    static constexpr uint32_t kDisksInstance = 0xFFFFFFFCu;
    static constexpr uint32_t kMovingSpheresInstance = 0xFFFFFFFAu;
    /// ShadowCache::tree of a plane (m_unbounded[offset]).
    static constexpr uint32_t kUnboundedTree = 0xFFFFFFFBu;
    /// The tie rule's prim for a tree (take_closest_lane): no hit at t_far may win, or any may.
    static constexpr uint32_t kNoTies = 0;
    static constexpr uint32_t kTiesWin = 0xFFFFFFFFu;

    /// The closest hit in one bottom-level tree before hit->t, or at hit->t where tie_prim is
    /// kTiesWin (hit holds another tree's hit that the scan tests later), else kNoTies.
    bool intersect_instance(uint32_t instance, const Ray& ray, LazyShearedRay& sheared,
                            PrimHit* hit, uint32_t tie_prim) const;
    /// intersect and intersect_instance, counting nodes into *nodes when kCount is true.
    template <bool kCount>
    bool intersect_with(const Ray& ray, PrimHit* hit, uint32_t* nodes) const;
    template <bool kCount>
    bool intersect_instance_with(uint32_t instance, const Ray& ray, LazyShearedRay& sheared,
                                 PrimHit* hit, uint32_t* nodes, uint32_t tie_prim) const;
    /// Where a tree's shapes come in the linear scan's order (accel/linear_accel.cpp): kinds
    /// in PrimKind's order, then mesh instances by index. A tie between trees goes to the first.
    uint64_t scan_rank(uint32_t instance) const;
    /// Any hit in one bottom-level tree; the leaf that has it goes to *blocked (if not null).
    bool occluded_instance(uint32_t instance, const Ray& ray, const ShearedRay& sheared,
                           ShadowCache* blocked) const;
    bool occluded_with(const Ray& ray, ShadowCache* cache) const;
    /// True if the cached leaf blocks the ray (false for a leaf this tree does not have).
    bool cached_leaf_blocks(const ShadowCache& cache, const Ray& ray,
                            const ShearedRay& sheared) const;

    const ShapeSet& m_shapes;
    WideBvh m_polygon_bvh;
    std::vector<Polygon4, HugePageAllocator<Polygon4>> m_polygon_packets;
    std::vector<float> m_polygon_outlines;  ///< The packets' outlines (Polygon4::outline).
    WideBvh m_sphere_bvh;
    std::vector<TreeSpheres, HugePageAllocator<TreeSpheres>> m_sphere_packets;
    WideBvh m_moving_sphere_bvh;
    std::vector<TreeMovingSpheres, HugePageAllocator<TreeMovingSpheres>> m_moving_sphere_packets;
    WideBvh m_cone_bvh;
    std::vector<Cone4, HugePageAllocator<Cone4>> m_cone_packets;
    WideBvh m_disk_bvh;
    std::vector<Disk4, HugePageAllocator<Disk4>> m_disk_packets;
    std::vector<MeshTree> m_meshes;
    WideBvh m_top;
    std::vector<uint32_t> m_instances;  ///< Leaves of m_top index this.
    std::vector<PrimRef> m_unbounded;

    /// The trees of one kind's SIMD packets, named by their instance ids.
    static constexpr uint32_t kPacketTrees[] = {kPolygonsInstance, kSpheresInstance,
                                                kMovingSpheresInstance, kConesInstance,
                                                kDisksInstance};
    /// Calls f(bvh, packets, kind) on the packet tree that `instance` names and gives its
    /// answer; nothing for any other instance (a mesh). The shadow cache,
    /// the top level's build and the sizes go through it; the flattened traversals name the
    /// trees themselves (bvh_accel.cpp says why).
    template <typename F>
    auto with_packet_tree(uint32_t instance, F&& f) const
        -> std::optional<decltype(f(m_sphere_bvh, m_sphere_packets, PrimKind::Sphere))>;
};

}  // namespace lucent
