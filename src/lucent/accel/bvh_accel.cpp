// SPDX-License-Identifier: MIT
// Building the two levels and the leaf tests that traversal calls.
#include "lucent/accel/bvh_accel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lucent/accel/bvh_build.h"
#include "lucent/accel/bvh_spatial.h"
#include "lucent/accel/bvh_traverse.h"
#include "lucent/core/parallel.h"

#if defined(__GNUC__)
#define LUCENT_FLATTEN __attribute__((flatten))
#else
#define LUCENT_FLATTEN
#endif

namespace lucent {
namespace {

Bounds3f disc_bounds(const Point3f& c, const Vector3f& axis, float r) {
    // A disc of radius r perpendicular to the unit axis reaches r * sqrt(1 - axis_i^2) along i.
    Vector3f e(r * std::sqrt(std::max(0.0f, 1 - axis.x * axis.x)),
               r * std::sqrt(std::max(0.0f, 1 - axis.y * axis.y)),
               r * std::sqrt(std::max(0.0f, 1 - axis.z * axis.z)));
    Bounds3f b;
    b.extend(c - e);
    b.extend(c + e);
    return b;
}

// Packs a binary leaf's triangles into packets; the leaf references the packets.
template <typename Packets>
NodeRef pack_triangles(const TriangleMesh& mesh, const BuildPrims& prims, uint32_t first,
                       uint32_t count, Packets& packets) {
    auto offset = static_cast<uint32_t>(packets.size());
    for (uint32_t i = 0; i < count; i += kTriangleLanes) {
        MeshPacket block{};
        for (int lane = 0; lane < kTriangleLanes; ++lane) {
            if (i + lane < count) {
                uint32_t tri = prims[first + i + lane].id;
                for (int k = 0; k < 3; ++k) {
                    const Point3f& p = mesh.vertex(tri, k);
                    for (int axis = 0; axis < 3; ++axis) block.v[k][axis][lane] = p[axis];
                }
                block.prim[lane] = tri;
            } else {
                block.prim[lane] = kInvalidPrim;  // all-zero vertices: never hit
            }
        }
        packets.push_back(block);
    }
    return make_leaf_ref(offset, static_cast<uint32_t>(packets.size()) - offset);
}

// Lanes of a packet type: its kLanes, else four (Cone4, Disk4).
template <typename Packet>
constexpr int lanes_of() {
    if constexpr (requires { Packet::kLanes; })
        return Packet::kLanes;
    else
        return 4;
}

// A bottom-level tree over n primitives of one kind in SIMD packets: leaves of up to
// max_packets packets. fill(packet, lane, index) writes primitive `index` into a lane, or with
// index -1 marks the lane unused.
template <typename Packet, typename BoundsFn, typename FillFn>
WideBvh build_packet_tree(size_t n, BuildSettings settings, int max_packets, BoundsFn&& bounds,
                          FillFn&& fill, std::vector<Packet, HugePageAllocator<Packet>>& packets) {
    constexpr int kLanes = lanes_of<Packet>();
    BuildPrims prims;
    prims.reserve(n);
    for (uint32_t i = 0; i < n; ++i) prims.push_back(BuildPrim(bounds(i), i));
    settings.max_leaf_size = max_packets * kLanes;
    settings.leaf_block = kLanes;
    std::vector<BinaryNode> binary = build_binary_bvh(prims, settings);
    packets.reserve(4 * n / (3 * kLanes) + 1);
    return collapse_to_wide(binary, settings, [&](uint32_t first, uint32_t count) {
        auto offset = static_cast<uint32_t>(packets.size());
        for (uint32_t i = 0; i < count; i += kLanes) {
            Packet block;
            for (int lane = 0; lane < kLanes; ++lane)
                fill(block, lane, i + lane < count ? int64_t(prims[first + i + lane].id) : -1);
            packets.push_back(block);
        }
        return make_leaf_ref(offset, static_cast<uint32_t>(packets.size()) - offset);
    });
}

}  // namespace

bool has_large_triangles(const TriangleMesh& mesh) {
    const size_t n = mesh.triangle_count();
    if (n == 0) return false;
    std::vector<float> area(n);
    double total = 0;
    for (size_t t = 0; t < n; ++t) {
        Bounds3f b;
        for (int k = 0; k < 3; ++k) b.extend(mesh.vertex(uint32_t(t), k));
        area[t] = b.area();
        total += area[t];
    }
    if (!(total > 0)) return false;
    const size_t top = std::max<size_t>(1, n / 1000);
    std::nth_element(area.begin(), area.begin() + (n - top), area.end());
    double largest = 0;
    for (size_t i = n - top; i < n; ++i) largest += area[i];
    return largest > kLargeTriangleShare * total;
}

Bounds3f instance_bounds(const MeshInstance& inst, const Bounds3f& object_bounds) {
    // The box of the transformed corners bounds the transformed mesh. A moving instance's
    // points move on straight lines (its matrices are interpolated entrywise), so the boxes at
    // both ends bound every time between.
    const Bounds3f& b = object_bounds;
    Bounds3f world;
    for (int end = 0; end < (inst.moving ? 2 : 1); ++end) {
        const Transform& t = end ? inst.world_from_object_end : inst.world_from_object;
        for (int c = 0; c < 8; ++c)
            world.extend(t(Point3f(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y,
                                   c & 4 ? b.max.z : b.min.z)));
    }
    return world;
}

Bounds3f shape_bounds(const ShapeSet& s, PrimRef ref) {
    Bounds3f b;
    switch (kind_of(ref)) {
        case PrimKind::Sphere: {
            const Sphere& sp = s.spheres[ref.index];
            Vector3f r(sp.radius, sp.radius, sp.radius);
            b.extend(sp.center - r);
            b.extend(sp.center + r);
            break;
        }
        case PrimKind::Polygon: {
            const Polygon& p = s.polygons[ref.index];
            for (uint32_t i = 0; i < p.count; ++i) b.extend(s.polygon_vertices[p.first + i]);
            break;
        }
        case PrimKind::Cone: {
            const Cone& c = s.cones[ref.index];
            b.extend(disc_bounds(c.base, c.w, c.base_radius));
            b.extend(disc_bounds(c.base + c.w * c.height, c.w, c.base_radius + c.slope * c.height));
            break;
        }
        case PrimKind::Disk:
            b = bounds(s.disks[ref.index]);
            break;
        case PrimKind::MovingSphere: {
            // The centre moves on a segment, so the boxes at both ends bound the whole sweep.
            const MovingSphere& sp = s.moving_spheres[ref.index];
            Vector3f r(sp.radius, sp.radius, sp.radius);
            for (const Point3f& c : {sp.center0, sp.center1}) {
                b.extend(c - r);
                b.extend(c + r);
            }
            break;
        }
        default:
            break;
    }
    return b;
}

template <typename F>
LUCENT_ALWAYS_INLINE auto BvhAccel::with_packet_tree(uint32_t instance, F&& f) const
    -> std::optional<decltype(f(m_sphere_bvh, m_sphere_packets, PrimKind::Sphere))> {
    switch (instance) {
        case kPolygonsInstance: return f(m_polygon_bvh, m_polygon_packets, PrimKind::Polygon);
        case kSpheresInstance: return f(m_sphere_bvh, m_sphere_packets, PrimKind::Sphere);
        case kMovingSpheresInstance:
            return f(m_moving_sphere_bvh, m_moving_sphere_packets, PrimKind::MovingSphere);
        case kConesInstance: return f(m_cone_bvh, m_cone_packets, PrimKind::Cone);
        case kDisksInstance: return f(m_disk_bvh, m_disk_packets, PrimKind::Disk);
        default: return std::nullopt;
    }
}

BvhAccel::BvhAccel(const ShapeSet& shapes, int threads, BvhSplits splits) : m_shapes(shapes) {
    // What every tree shares; each kind takes a copy with its own leaves and costs.
    BuildSettings settings;
    settings.threads = threads > 0 ? threads : hardware_threads();

    const float nan = std::numeric_limits<float>::quiet_NaN();
    // Bottom level, spheres: leaves of up to 48 spheres (six Sphere8 with AVX, three Sphere16
    // with AVX-512), and a node costed as four packets of eight. Measured with lucent-bench
    // against leaves of 16 and a cost of one: on SPD's shells (5,761 spheres that overlap)
    // camera rays 1.22x, shadow 1.05x and diffuse 1.18x faster; on balls (7,381 apart) the
    // same, with 25% less memory. Since the least-cost collapse, a node cost of two: 1-3%
    // faster on both (lucent-bench, three alternated rounds), for 23.6 bytes a sphere on balls
    // instead of 22.7 (shells the same); moving spheres keep four (cost two was 3-4% slower on
    // bench/bouncing_balls.py). With sixteen lanes, leaves of 32 and 64 spheres were within 3%
    // of 48 on shells and balls.
    constexpr int kSphereLeafPackets = 48 / kSphereLanes;
    BuildSettings sphere_settings = settings;
    sphere_settings.traversal_cost = 2;
    BuildSettings moving_sphere_settings = settings;
    moving_sphere_settings.traversal_cost = 4;
    if (!shapes.spheres.empty()) {
        m_sphere_bvh = build_packet_tree(
            shapes.spheres.size(), sphere_settings, kSphereLeafPackets,
            [&](uint32_t i) { return shape_bounds(shapes, make_prim_ref(PrimKind::Sphere, i)); },
            [&](TreeSpheres& block, int lane, int64_t index) {
                bool used = index >= 0;
                const Sphere& sp = shapes.spheres[used ? index : 0];
                for (int k = 0; k < 3; ++k) block.c[k][lane] = used ? sp.center[k] : nan;
                block.r[lane] = used ? sp.radius : 0;
                block.prim[lane] = used ? uint32_t(index) : kInvalidPrim;
            },
            m_sphere_packets);
    }

    // Bottom level, moving spheres: the same packets with both ends of each centre, in the
    // boxes of their whole motion, built as the still spheres' tree is.
    if (!shapes.moving_spheres.empty()) {
        m_moving_sphere_bvh = build_packet_tree(
            shapes.moving_spheres.size(), moving_sphere_settings, kSphereLeafPackets,
            [&](uint32_t i) {
                return shape_bounds(shapes, make_prim_ref(PrimKind::MovingSphere, i));
            },
            [&](TreeMovingSpheres& block, int lane, int64_t index) {
                bool used = index >= 0;
                const MovingSphere& sp = shapes.moving_spheres[used ? index : 0];
                for (int k = 0; k < 3; ++k) {
                    block.c0[k][lane] = used ? sp.center0[k] : nan;
                    block.c1[k][lane] = used ? sp.center1[k] : nan;
                }
                block.r[lane] = used ? sp.radius : 0;
                block.prim[lane] = used ? uint32_t(index) : kInvalidPrim;
            },
            m_moving_sphere_packets);
    }

    // Bottom level, cones and cylinders: Cone4 leaves of up to 8 (two blocks).
    if (!shapes.cones.empty()) {
        m_cone_bvh = build_packet_tree(
            shapes.cones.size(), settings, 2,
            [&](uint32_t i) { return shape_bounds(shapes, make_prim_ref(PrimKind::Cone, i)); },
            [&](Cone4& block, int lane, int64_t index) {
                set_lane(block, lane, index >= 0 ? &shapes.cones[index] : nullptr);
                block.prim[lane] = index >= 0 ? uint32_t(index) : kInvalidPrim;
            },
            m_cone_packets);
    }

    // Bottom level, disks and rings: Disk4 leaves of up to 8 (two blocks).
    if (!shapes.disks.empty()) {
        m_disk_bvh = build_packet_tree(
            shapes.disks.size(), settings, 2,
            [&](uint32_t i) { return shape_bounds(shapes, make_prim_ref(PrimKind::Disk, i)); },
            [&](Disk4& block, int lane, int64_t index) {
                set_lane(block, lane, index >= 0 ? &shapes.disks[index] : nullptr);
                block.prim[lane] = index >= 0 ? uint32_t(index) : kInvalidPrim;
            },
            m_disk_packets);
    }

    // Bottom level, polygons: Polygon4 leaves of one block. Measured with lucent-bench (three
    // alternated rounds) on 3,000 polygons of 4 to 10 corners scattered in a cube and on the
    // 10,000 stars of bench/polygon_grid.py 100: camera rays 1.2-1.4x and 1.25x faster than one
    // polygon at a time in leaves of up to four; two blocks a leaf, or a node cost of 0.5, were
    // no faster, and blocks costed by the polygon (leaves of mostly one) took 2.5 to 4 times
    // the memory for a few per cent.
    constexpr int kPolygonLeafPackets = 1;
    if (!shapes.polygons.empty()) {
        m_polygon_bvh = build_packet_tree(
            shapes.polygons.size(), settings, kPolygonLeafPackets,
            [&](uint32_t i) { return shape_bounds(shapes, make_prim_ref(PrimKind::Polygon, i)); },
            [&](Polygon4& block, int lane, int64_t index) {
                set_lane(block, lane, index >= 0 ? &shapes.polygons[index] : nullptr,
                         uint32_t(index));
            },
            m_polygon_packets);
        // The outlines once the packets are full; pointed at once they are all in (the array
        // grows meanwhile).
        std::vector<size_t> offsets;
        offsets.reserve(m_polygon_packets.size());
        for (Polygon4& block : m_polygon_packets) {
            block.polygons = shapes.polygons.data();
            block.vertices = shapes.polygon_vertices.data();
            offsets.push_back(add_outline(block, m_polygon_outlines));
        }
        for (size_t i = 0; i < m_polygon_packets.size(); ++i)
            if (m_polygon_packets[i].corners != 0)
                m_polygon_packets[i].outline = m_polygon_outlines.data() + offsets[i];
    }
    for (uint32_t i = 0; i < shapes.planes.size(); ++i)
        m_unbounded.push_back(make_prim_ref(PrimKind::Plane, i));

    // Bottom level, meshes: leaves of up to two triangle packets (MeshPacket: 16 lanes with
    // AVX-512, 8 with AVX).
    m_meshes.resize(shapes.meshes.size());
    for (size_t m = 0; m < shapes.meshes.size(); ++m) {
        const TriangleMesh& mesh = shapes.meshes[m];
        BuildPrims prims;
        prims.reserve(mesh.triangle_count());
        for (uint32_t t = 0; t < mesh.triangle_count(); ++t) {
            Bounds3f b;
            for (int k = 0; k < 3; ++k) b.extend(mesh.vertex(t, k));
            prims.push_back(BuildPrim(b, t));
        }
        // Two packets a leaf at most. Measured on the bunny (lucent-bench): with eight lanes, 16
        // triangles were as fast as 8, 24 or 32, and 10% smaller than 8; with sixteen lanes, 32
        // were within 3% of 16 and 7% smaller (46 bytes a triangle).
        // A node costs half a packet test. Measured with the least-cost collapse (lucent-bench,
        // three to six alternated rounds): against 1, rays 1-12% faster on the bunny, the teapot
        // and 15 bunnies, for 46.9 bytes a triangle instead of 45.3; 0.25 and 2 were slower.
        BuildSettings mesh_settings = settings;
        mesh_settings.max_leaf_size = 2 * kTriangleLanes;
        mesh_settings.leaf_block = kTriangleLanes;
        mesh_settings.traversal_cost = 0.5f;
        std::vector<BinaryNode> binary;
        if (splits == BvhSplits::Spatial ||
            (splits == BvhSplits::Auto && has_large_triangles(mesh))) {
            SpatialSettings spatial;
            binary = build_spatial_bvh(
                prims, mesh_settings, spatial,
                [&](uint32_t t, const Bounds3f& box, int axis, float pos, Bounds3f* l,
                    Bounds3f* r) {
                    split_triangle_bounds(mesh.vertex(t, 0), mesh.vertex(t, 1), mesh.vertex(t, 2),
                                          box, axis, pos, l, r);
                });
        } else {
            binary = build_binary_bvh(prims, mesh_settings);
        }
        MeshTree& tree = m_meshes[m];
        // Room for packets three quarters full (they are fuller: no regrowth, and what is not
        // written is never touched).
        tree.packets.reserve(4 * mesh.triangle_count() / (3 * kTriangleLanes) + 1);
        tree.bvh = collapse_to_wide(binary, mesh_settings, [&](uint32_t first, uint32_t count) {
            return pack_triangles(mesh, prims, first, count, tree.packets);
        });
    }

    // Top level over the bottom-level trees.
    BuildPrims top;
    for (uint32_t id : kPacketTrees)
        with_packet_tree(id, [&](const WideBvh& bvh, const auto&, PrimKind) {
            if (bvh.root == kEmptyRef) return false;
            top.push_back(BuildPrim(bvh.bounds, static_cast<uint32_t>(m_instances.size())));
            m_instances.push_back(id);
            return true;
        });
    for (uint32_t i = 0; i < shapes.instances.size(); ++i) {
        const MeshInstance& inst = shapes.instances[i];
        const WideBvh& bvh = m_meshes[inst.mesh].bvh;
        if (bvh.root == kEmptyRef) continue;
        Bounds3f b = bvh.bounds;
        if (!inst.identity) b = instance_bounds(inst, b);
        top.push_back(BuildPrim(b, static_cast<uint32_t>(m_instances.size())));
        m_instances.push_back(i);
    }
    if (!top.empty()) {
        BuildSettings top_settings = settings;
        top_settings.max_leaf_size = 1;
        std::vector<BinaryNode> binary = build_binary_bvh(top, top_settings);
        std::vector<uint32_t> ordered;
        for (const BuildPrim& p : top) ordered.push_back(m_instances[p.id]);
        m_instances = std::move(ordered);
        m_top = collapse_to_wide(binary, top_settings, [](uint32_t first, uint32_t count) {
            return make_leaf_ref(first, count);
        });
    }
}

// The leaf test itself (a reference to the temporary, which lives through the traversal call),
// or a copy wrapped to count the nodes visited (intersect_counting).
template <bool kCount, typename LeafFn>
inline decltype(auto) maybe_counting(LeafFn&& leaf, uint32_t* nodes) {
    if constexpr (kCount)
        return CountingLeaf<std::decay_t<LeafFn>>{leaf, nodes};
    else
        return std::forward<LeafFn>(leaf);
}

// Closest and any hit in a tree of one kind's packets (cones, disks): the leaf test is the
// packet's intersect.
template <bool kCount, typename Packets>
inline bool packets_closest(const WideBvh& bvh, const Packets& packets, PrimKind kind,
                            const Ray& ray, PrimHit* hit, uint32_t* nodes, uint32_t tie_prim) {
    uint32_t prim = tie_prim;
    bool found = false;
    traverse_closest(bvh, ray, hit->t, maybe_counting<kCount>([&](uint32_t offset, uint32_t count, float& t_far) {
        for (uint32_t i = 0; i < count; ++i) found |= lucent::intersect(packets[offset + i], ray, t_far, &prim);
    }, nodes));
    if (found) hit->prim = make_prim_ref(kind, prim);
    return found;
}

// Whether the packet has a hit before t_far: its own any-hit test where it has one (spheres),
// else the closest test's answer from a prim of 0.
template <typename Packet>
inline bool packet_occludes(const Packet& packet, const Ray& ray, float t_far) {
    if constexpr (requires { lucent::occludes(packet, ray, t_far); }) {
        return lucent::occludes(packet, ray, t_far);
    } else {
        uint32_t prim = 0;  // ties do not matter to an any-hit test
        return lucent::intersect(packet, ray, t_far, &prim);
    }
}

// Any hit among packets[offset, offset + count).
template <typename Packets>
inline bool packet_leaf_any(const Packets& packets, uint32_t offset, uint32_t count,
                            const Ray& ray, float t_far) {
    for (uint32_t i = 0; i < count; ++i)
        if (packet_occludes(packets[offset + i], ray, t_far)) return true;
    return false;
}

// Any hit among the shapes refs[offset, offset + count).
inline bool shape_leaf_any(const ShapeSet& shapes, const std::vector<PrimRef>& refs,
                           uint32_t offset, uint32_t count, const Ray& ray, float t_far) {
    PrimHit hit;
    for (uint32_t i = 0; i < count; ++i) {
        hit.t = t_far;
        if (shapes.intersect(refs[offset + i], ray, &hit)) return true;
    }
    return false;
}

// A world ray and its ShearedRay as a mesh instance sees them: the same ones, where they lie, for
// an instance placed as it is (the usual case), else made in its object space here.
struct InstanceRay {
    Ray placed;
    ShearedRay placed_sheared;
    const Ray& ray;
    const ShearedRay& sheared;
    InstanceRay(const MeshInstance& inst, const Ray& world, const ShearedRay& world_sheared)
        : ray(object_ray(inst, world, &placed)),
          sheared(inst.identity ? world_sheared : (placed_sheared = ShearedRay(ray))) {}
};

// Any hit among a mesh's triangle packets[offset, offset + count), in its object space.
template <typename Packets>
inline bool triangle_leaf_any(const Packets& packets, uint32_t offset, uint32_t count,
                              const ShearedRay& sheared, const Ray& ray, float t_far) {
    uint32_t prim = 0;
    float b1, b2;
    for (uint32_t i = 0; i < count; ++i)
        if (lucent::intersect(packets[offset + i], sheared, ray, t_far, &prim, &b1, &b2))
            return true;
    return false;
}

// Any hit in a tree of packets; the leaf that has it goes to *blocked (tree, offset, count).
template <typename Packets>
inline bool packets_any(const WideBvh& bvh, const Packets& packets, const Ray& ray,
                        uint32_t tree, ShadowCache* blocked) {
    return traverse_any(bvh, ray, ray.t_max, [&](uint32_t offset, uint32_t count, float t_far) {
        if (!packet_leaf_any(packets, offset, count, ray, t_far)) return false;
        if (blocked) *blocked = ShadowCache{nullptr, tree, offset, count};
        return true;
    });
}

// flatten: inline the traversal loop, the leaf lambda and the triangle packet test into one body.
LUCENT_FLATTEN bool BvhAccel::intersect_instance(uint32_t instance, const Ray& ray,
                                                LazyShearedRay& sheared, PrimHit* hit,
                                                uint32_t tie_prim) const {
    return intersect_instance_with<false>(instance, ray, sheared, hit, nullptr, tie_prim);
}

template <bool kCount>
inline bool BvhAccel::intersect_instance_with(uint32_t instance, const Ray& ray,
                                              LazyShearedRay& sheared, PrimHit* hit,
                                              uint32_t* nodes, uint32_t tie_prim) const {
    bool found = false;
    // The packet trees by name, not through with_packet_tree: through its lambdas GCC's flatten
    // stopped inlining the traversals (shadow rays 10% slower on SPD's balls).
    if (instance == kPolygonsInstance)
        return packets_closest<kCount>(m_polygon_bvh, m_polygon_packets, PrimKind::Polygon, ray,
                                       hit, nodes, tie_prim);
    if (instance == kSpheresInstance)
        return packets_closest<kCount>(m_sphere_bvh, m_sphere_packets, PrimKind::Sphere, ray, hit,
                                       nodes, tie_prim);
    if (instance == kMovingSpheresInstance)
        return packets_closest<kCount>(m_moving_sphere_bvh, m_moving_sphere_packets,
                                       PrimKind::MovingSphere, ray, hit, nodes, tie_prim);
    if (instance == kConesInstance)
        return packets_closest<kCount>(m_cone_bvh, m_cone_packets, PrimKind::Cone, ray, hit,
                                       nodes, tie_prim);
    if (instance == kDisksInstance)
        return packets_closest<kCount>(m_disk_bvh, m_disk_packets, PrimKind::Disk, ray, hit,
                                       nodes, tie_prim);
    const MeshInstance& inst = m_shapes.instances[instance];
    const MeshTree& tree = m_meshes[inst.mesh];
    uint32_t prim = tie_prim;
    float b1 = 0, b2 = 0;
    Ray placed;
    const Ray& object_ray = lucent::object_ray(inst, ray, &placed);
    LazyShearedRay object_lazy(object_ray);
    LazyShearedRay& lazy = inst.identity ? sheared : object_lazy;  // identity: the same ray
    traverse_closest(tree.bvh, object_ray, hit->t, maybe_counting<kCount>([&](uint32_t offset, uint32_t count, float& t_far) {
        const ShearedRay& object_sheared = lazy.get();
        for (uint32_t i = 0; i < count; ++i)
            found |= lucent::intersect(tree.packets[offset + i], object_sheared, object_ray, t_far,
                                       &prim, &b1, &b2);
    }, nodes));
    if (found) {
        hit->prim = make_prim_ref(PrimKind::Triangle, prim);
        hit->instance = instance;
        hit->b1 = b1;
        hit->b2 = b2;
    }
    return found;
}

LUCENT_FLATTEN bool BvhAccel::occluded_instance(uint32_t instance, const Ray& ray,
                                                const ShearedRay& sheared,
                                                ShadowCache* blocked) const {
    auto remember = [&](uint32_t offset, uint32_t count) {
        if (blocked) *blocked = ShadowCache{nullptr, instance, offset, count};
        return true;
    };
    // By name, as in intersect_instance_with.
    if (instance == kPolygonsInstance)
        return packets_any(m_polygon_bvh, m_polygon_packets, ray, instance, blocked);
    if (instance == kSpheresInstance)
        return packets_any(m_sphere_bvh, m_sphere_packets, ray, instance, blocked);
    if (instance == kMovingSpheresInstance)
        return packets_any(m_moving_sphere_bvh, m_moving_sphere_packets, ray, instance, blocked);
    if (instance == kConesInstance)
        return packets_any(m_cone_bvh, m_cone_packets, ray, instance, blocked);
    if (instance == kDisksInstance)
        return packets_any(m_disk_bvh, m_disk_packets, ray, instance, blocked);
    const MeshInstance& inst = m_shapes.instances[instance];
    const MeshTree& tree = m_meshes[inst.mesh];
    const InstanceRay object(inst, ray, sheared);
    return traverse_any(tree.bvh, object.ray, ray.t_max, [&](uint32_t offset, uint32_t count, float t_far) {
        return triangle_leaf_any(tree.packets, offset, count, object.sheared, object.ray, t_far) &&
               remember(offset, count);
    });
}

bool BvhAccel::cached_leaf_blocks(const ShadowCache& c, const Ray& ray,
                                  const ShearedRay& sheared) const {
    // Checked against this accelerator's arrays, so that no cache can make it read out of them.
    auto within = [&c](size_t size) { return size_t(c.offset) + c.count <= size; };
    if (c.tree == kUnboundedTree)
        return within(m_unbounded.size()) &&
               shape_leaf_any(m_shapes, m_unbounded, c.offset, c.count, ray, ray.t_max);
    if (auto packet_hit = with_packet_tree(
            c.tree, [&](const WideBvh&, const auto& packets, PrimKind) {
                return within(packets.size()) &&
                       packet_leaf_any(packets, c.offset, c.count, ray, ray.t_max);
            }))
        return *packet_hit;
    if (c.tree >= m_shapes.instances.size()) return false;
    const MeshInstance& inst = m_shapes.instances[c.tree];
    const MeshTree& tree = m_meshes[inst.mesh];
    if (!within(tree.packets.size())) return false;
    const InstanceRay object(inst, ray, sheared);
    return triangle_leaf_any(tree.packets, c.offset, c.count, object.sheared, object.ray,
                             ray.t_max);
}

// Up to this many bottom-level trees are tested one after the other, without the top level:
// SPD's balls (spheres, and the floor polygon) spent 14% of a render in a top-level node.
constexpr size_t kFewInstances = 4;

// The place of a shape of this kind (and mesh instance) in the linear scan's order.
inline uint64_t scan_rank_of(PrimKind kind, uint32_t instance) {
    return kind == PrimKind::Triangle ? uint64_t(PrimKind::Count) + instance : uint64_t(kind);
}

uint64_t BvhAccel::scan_rank(uint32_t instance) const {
    return with_packet_tree(instance, [](const WideBvh&, const auto&, PrimKind kind) {
               return scan_rank_of(kind, 0);
           }).value_or(scan_rank_of(PrimKind::Triangle, instance));
}

template <bool kCount>
inline bool BvhAccel::intersect_with(const Ray& ray, PrimHit* hit, uint32_t* nodes) const {
    bool found = false;
    // The renderer's path calls the flattened intersect_instance; counting, its twin. A hit at
    // the same t as another tree's goes to the tree the scan tests first, whatever the order of
    // the trees here: the images do not depend on the top level.
    auto instance_hit = [&](uint32_t instance, LazyShearedRay& sheared) {
        const bool later =
            found && scan_rank_of(kind_of(hit->prim), hit->instance) > scan_rank(instance);
        const uint32_t ties = later ? kTiesWin : kNoTies;
        if constexpr (kCount)
            return intersect_instance_with<true>(instance, ray, sheared, hit, nodes, ties);
        else
            return intersect_instance(instance, ray, sheared, hit, ties);
    };
    hit->t = ray.t_max;
    for (PrimRef ref : m_unbounded) found |= m_shapes.intersect(ref, ray, hit);
    if (m_instances.empty()) return found;
    LazyShearedRay sheared(ray);
    if (m_instances.size() <= kFewInstances) {
        // Each tree's root node culls the ray as well as a top level would, for less.
        for (uint32_t instance : m_instances) found |= instance_hit(instance, sheared);
        return found;
    }
    traverse_closest(m_top, ray, hit->t, maybe_counting<kCount>([&](uint32_t offset, uint32_t count, float& t_far) {
        for (uint32_t i = 0; i < count; ++i) {
            hit->t = t_far;
            if (instance_hit(m_instances[offset + i], sheared)) {
                t_far = hit->t;
                found = true;
            }
        }
        hit->t = t_far;
    }, nodes));
    return found;
}

bool BvhAccel::intersect(const Ray& ray, PrimHit* hit) const {
    return intersect_with<false>(ray, hit, nullptr);
}

bool BvhAccel::intersect_counting(const Ray& ray, PrimHit* hit, uint32_t* nodes) const {
    return intersect_with<true>(ray, hit, nodes);
}

bool BvhAccel::occluded(const Ray& ray) const { return occluded_with(ray, nullptr); }

bool BvhAccel::occluded_cached(const Ray& ray, ShadowCache* cache) const {
    return occluded_with(ray, cache);
}

inline bool BvhAccel::occluded_with(const Ray& ray, ShadowCache* cache) const {
    PrimHit hit;
    hit.t = ray.t_max;
    for (uint32_t i = 0; i < m_unbounded.size(); ++i)
        if (m_shapes.intersect(m_unbounded[i], ray, &hit)) {
            if (cache) *cache = ShadowCache{this, kUnboundedTree, i, 1};
            return true;
        }
    if (m_instances.empty()) return false;
    ShearedRay sheared(ray);
    if (cache && cache->owner == this) {
        if (cached_leaf_blocks(*cache, ray, sheared)) return true;
        cache->owner = nullptr;  // the shadow moved on: stop testing that leaf first
    }
    ShadowCache blocked;
    ShadowCache* record = cache ? &blocked : nullptr;
    bool found = false;
    if (m_instances.size() <= kFewInstances) {
        for (uint32_t instance : m_instances)
            if (occluded_instance(instance, ray, sheared, record)) {
                found = true;
                break;
            }
    } else {
        found = traverse_any(m_top, ray, ray.t_max, [&](uint32_t offset, uint32_t count, float) {
            for (uint32_t i = 0; i < count; ++i)
                if (occluded_instance(m_instances[offset + i], ray, sheared, record)) return true;
            return false;
        });
    }
    if (found && cache) {
        *cache = blocked;
        cache->owner = this;
    }
    return found;
}

size_t BvhAccel::triangle_references() const {
    size_t n = 0;
    for (const MeshTree& tree : m_meshes)
        for (const MeshPacket& p : tree.packets)
            for (int lane = 0; lane < kTriangleLanes; ++lane) n += p.prim[lane] != kInvalidPrim;
    return n;
}

size_t BvhAccel::bytes() const {
    size_t b = m_top.bytes() + m_polygon_outlines.size() * sizeof(float);
    for (uint32_t id : kPacketTrees)
        with_packet_tree(id, [&](const WideBvh& bvh, const auto& packets, PrimKind) {
            b += bvh.bytes() + packets.size() * sizeof(packets[0]);
            return true;
        });
    for (const MeshTree& t : m_meshes) b += t.bvh.bytes() + t.packets.size() * sizeof(MeshPacket);
    return b;
}

size_t BvhAccel::node_count() const {
    size_t n = m_top.nodes.size();
    for (uint32_t id : kPacketTrees)
        with_packet_tree(id, [&](const WideBvh& bvh, const auto&, PrimKind) {
            n += bvh.nodes.size();
            return true;
        });
    for (const MeshTree& t : m_meshes) n += t.bvh.nodes.size();
    return n;
}

}  // namespace lucent
