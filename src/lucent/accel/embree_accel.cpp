// SPDX-License-Identifier: MIT
// Embree scene construction and the user-geometry callbacks.
#include "lucent/accel/embree_accel.h"

#include <embree3/rtcore.h>

#include <atomic>
#include <limits>
#include <string>
#include <vector>

#include "lucent/accel/bvh_accel.h"
#include "lucent/core/error.h"
#include "lucent/core/parallel.h"
#include "lucent/core/shared_library.h"

namespace lucent {

namespace {

// Embree's functions, from libembree3 opened on first use (core/shared_library.h): the
// program does not link Embree, which took 4 ms of every start. Members are named as Embree's.
#define LUCENT_EMBREE_FUNCTIONS(X) \
    X(rtcAttachGeometry) \
    X(rtcCommitGeometry) \
    X(rtcCommitScene) \
    X(rtcIntersect1) \
    X(rtcNewDevice) \
    X(rtcNewGeometry) \
    X(rtcNewScene) \
    X(rtcOccluded1) \
    X(rtcReleaseDevice) \
    X(rtcReleaseGeometry) \
    X(rtcReleaseScene) \
    X(rtcSetDeviceMemoryMonitorFunction) \
    X(rtcSetGeometryBoundsFunction) \
    X(rtcSetGeometryInstancedScene) \
    X(rtcSetGeometryIntersectFunction) \
    X(rtcSetGeometryOccludedFunction) \
    X(rtcSetGeometryTimeStepCount) \
    X(rtcSetGeometryTransform) \
    X(rtcSetGeometryUserData) \
    X(rtcSetGeometryUserPrimitiveCount) \
    X(rtcSetNewGeometryBuffer) \
    X(rtcSetSceneFlags)

LUCENT_LIBRARY_API(EmbreeApi, embree_api, LUCENT_EMBREE_FUNCTIONS,
                   LUCENT_EMBREE_SONAME, "libembree3-3")

// What an Embree geometry id stands for.
struct GeometryInfo {
    enum class Kind { Mesh, Spheres, Shapes } kind;
    uint32_t index = 0;  ///< Mesh instance index.
};

struct UserShapes {
    const ShapeSet* shapes;
    std::vector<PrimRef> refs;
};

void bounds_function(const RTCBoundsFunctionArguments* args) {
    const auto* user = static_cast<const UserShapes*>(args->geometryUserPtr);
    Bounds3f b = shape_bounds(*user->shapes, user->refs[args->primID]);
    args->bounds_o->lower_x = b.min.x;
    args->bounds_o->lower_y = b.min.y;
    args->bounds_o->lower_z = b.min.z;
    args->bounds_o->upper_x = b.max.x;
    args->bounds_o->upper_y = b.max.y;
    args->bounds_o->upper_z = b.max.z;
}

Ray to_ray(const RTCRay& r) {
    return Ray{Point3f(r.org_x, r.org_y, r.org_z), Vector3f(r.dir_x, r.dir_y, r.dir_z), r.tnear,
               r.tfar, r.time};
}

void intersect_function(const RTCIntersectFunctionNArguments* args) {
    if (!args->valid[0]) return;
    const auto* user = static_cast<const UserShapes*>(args->geometryUserPtr);
    auto* rayhit = reinterpret_cast<RTCRayHit*>(args->rayhit);  // N == 1 for rtcIntersect1
    Ray ray = to_ray(rayhit->ray);
    PrimHit hit;
    hit.t = rayhit->ray.tfar;
    if (!user->shapes->intersect(user->refs[args->primID], ray, &hit)) return;
    rayhit->ray.tfar = hit.t;
    rayhit->hit.geomID = args->geomID;
    rayhit->hit.primID = args->primID;
    rayhit->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rayhit->hit.u = rayhit->hit.v = 0;
}

void occluded_function(const RTCOccludedFunctionNArguments* args) {
    if (!args->valid[0]) return;
    const auto* user = static_cast<const UserShapes*>(args->geometryUserPtr);
    auto* ray = reinterpret_cast<RTCRay*>(args->ray);
    PrimHit hit;
    hit.t = ray->tfar;
    if (user->shapes->intersect(user->refs[args->primID], to_ray(*ray), &hit))
        ray->tfar = -std::numeric_limits<float>::infinity();
}

bool memory_monitor(void* user, ssize_t bytes, bool) {
    static_cast<std::atomic<long long>*>(user)->fetch_add(bytes);
    return true;
}

}  // namespace

bool embree_available() {
    try {
        embree_api();
        return true;
    } catch (const Error&) {
        return false;
    }
}

struct EmbreeAccel::Impl {
    const EmbreeApi& api = embree_api();  // throws where libembree3 cannot be loaded
    const ShapeSet& shapes;
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<GeometryInfo> geometries;
    UserShapes user;
    std::vector<PrimRef> planes;
    std::atomic<long long> bytes{0};

    explicit Impl(const ShapeSet& s) : shapes(s) { user.shapes = &s; }
    ~Impl() {
        if (scene) api.rtcReleaseScene(scene);
        if (device) api.rtcReleaseDevice(device);
    }
};

EmbreeAccel::EmbreeAccel(const ShapeSet& shapes, int threads, bool robust)
    : m_impl(std::make_unique<Impl>(shapes)) {
    Impl& im = *m_impl;
    const EmbreeApi& api = im.api;
    std::string config = "threads=" + std::to_string(threads > 0 ? threads : hardware_threads());
    im.device = api.rtcNewDevice(config.c_str());
    if (!im.device) throw Error("cannot create an Embree device");
    api.rtcSetDeviceMemoryMonitorFunction(im.device, memory_monitor, &im.bytes);
    // ROBUST: Embree's robust triangle test (watertight on edges) and no shortcuts that lose
    // accuracy.
    auto new_scene = [&] {
        RTCScene scene = api.rtcNewScene(im.device);
        if (robust) api.rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
        return scene;
    };
    im.scene = new_scene();

    auto attach = [&](RTCGeometry g, GeometryInfo info) {
        api.rtcCommitGeometry(g);  // committing again is harmless
        unsigned id = api.rtcAttachGeometry(im.scene, g);
        api.rtcReleaseGeometry(g);
        if (im.geometries.size() <= id) im.geometries.resize(id + 1);
        im.geometries[id] = info;
    };

    // A mesh placed once without a transform goes straight into the scene; others become an
    // Embree scene of their own, placed by instance geometries (which share it).
    std::vector<int> uses(shapes.meshes.size(), 0);
    for (const MeshInstance& inst : shapes.instances) uses[inst.mesh] += inst.identity ? 1 : 2;
    std::vector<RTCScene> child(shapes.meshes.size(), nullptr);
    auto make_mesh_geometry = [&](const TriangleMesh& mesh) {
        RTCGeometry g = api.rtcNewGeometry(im.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(api.rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
        for (size_t i = 0; i < mesh.positions.size(); ++i) {
            v[3 * i] = mesh.positions[i].x;
            v[3 * i + 1] = mesh.positions[i].y;
            v[3 * i + 2] = mesh.positions[i].z;
        }
        auto* idx = static_cast<unsigned*>(api.rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangle_count()));
        std::copy(mesh.indices.begin(), mesh.indices.end(), idx);
        api.rtcCommitGeometry(g);
        return g;
    };
    for (uint32_t i = 0; i < shapes.instances.size(); ++i) {
        const MeshInstance& inst = shapes.instances[i];
        const TriangleMesh& mesh = shapes.meshes[inst.mesh];
        if (mesh.triangle_count() == 0) continue;
        if (uses[inst.mesh] == 1) {
            RTCGeometry g = make_mesh_geometry(mesh);
            attach(g, {GeometryInfo::Kind::Mesh, i});
            continue;
        }
        if (!child[inst.mesh]) {
            child[inst.mesh] = new_scene();
            RTCGeometry g = make_mesh_geometry(mesh);
            api.rtcAttachGeometry(child[inst.mesh], g);
            api.rtcReleaseGeometry(g);
            api.rtcCommitScene(child[inst.mesh]);
        }
        RTCGeometry g = api.rtcNewGeometry(im.device, RTC_GEOMETRY_TYPE_INSTANCE);
        api.rtcSetGeometryInstancedScene(g, child[inst.mesh]);
        // A moving instance has a transform at each end of [0, 1]; Embree interpolates the
        // matrices entrywise, as Lucent's BVH does.
        if (inst.moving) api.rtcSetGeometryTimeStepCount(g, 2);
        for (unsigned step = 0; step < (inst.moving ? 2u : 1u); ++step) {
            float xfm[12];  // 3x4 row-major
            const Matrix4& m =
                (step ? inst.world_from_object_end : inst.world_from_object).matrix();
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 4; ++c) xfm[r * 4 + c] = m.m[r][c];
            api.rtcSetGeometryTransform(g, step, RTC_FORMAT_FLOAT3X4_ROW_MAJOR, xfm);
        }
        attach(g, {GeometryInfo::Kind::Mesh, i});
    }
    for (RTCScene c : child)
        if (c) api.rtcReleaseScene(c);  // the instances hold their own references
    if (!shapes.spheres.empty()) {
        RTCGeometry g = api.rtcNewGeometry(im.device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(api.rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), shapes.spheres.size()));
        for (size_t i = 0; i < shapes.spheres.size(); ++i) {
            const Sphere& s = shapes.spheres[i];
            v[4 * i] = s.center.x;
            v[4 * i + 1] = s.center.y;
            v[4 * i + 2] = s.center.z;
            v[4 * i + 3] = s.radius;
        }
        attach(g, {GeometryInfo::Kind::Spheres, 0});
    }
    for (uint32_t i = 0; i < shapes.polygons.size(); ++i)
        im.user.refs.push_back(make_prim_ref(PrimKind::Polygon, i));
    for (uint32_t i = 0; i < shapes.cones.size(); ++i)
        im.user.refs.push_back(make_prim_ref(PrimKind::Cone, i));
    for (uint32_t i = 0; i < shapes.disks.size(); ++i)
        im.user.refs.push_back(make_prim_ref(PrimKind::Disk, i));
    // Moving spheres: static user primitives bounded by their whole motion, tested at the
    // ray's time by the callbacks.
    for (uint32_t i = 0; i < shapes.moving_spheres.size(); ++i)
        im.user.refs.push_back(make_prim_ref(PrimKind::MovingSphere, i));
    for (uint32_t i = 0; i < shapes.planes.size(); ++i)
        im.planes.push_back(make_prim_ref(PrimKind::Plane, i));
    if (!im.user.refs.empty()) {
        RTCGeometry g = api.rtcNewGeometry(im.device, RTC_GEOMETRY_TYPE_USER);
        api.rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(im.user.refs.size()));
        api.rtcSetGeometryUserData(g, &im.user);
        api.rtcSetGeometryBoundsFunction(g, bounds_function, nullptr);
        api.rtcSetGeometryIntersectFunction(g, intersect_function);
        api.rtcSetGeometryOccludedFunction(g, occluded_function);
        attach(g, {GeometryInfo::Kind::Shapes, 0});
    }
    api.rtcCommitScene(im.scene);
}

EmbreeAccel::~EmbreeAccel() = default;

static RTCRay make_rtc_ray(const Ray& ray, float t_far) {
    RTCRay r;
    r.org_x = ray.o.x;
    r.org_y = ray.o.y;
    r.org_z = ray.o.z;
    r.dir_x = ray.d.x;
    r.dir_y = ray.d.y;
    r.dir_z = ray.d.z;
    // Embree's interval is closed at tnear; Lucent's is open, which only matters at t = t_min.
    r.tnear = ray.t_min;
    r.tfar = t_far;
    r.time = clamp(ray.time, 0.0f, 1.0f);  // Embree's time steps span [0, 1]; Lucent clamps too
    r.mask = 0xFFFFFFFFu;
    r.id = 0;
    r.flags = 0;
    return r;
}

bool EmbreeAccel::intersect(const Ray& ray, PrimHit* hit) const {
    const Impl& im = *m_impl;
    const EmbreeApi& api = im.api;
    hit->t = ray.t_max;
    bool found = false;
    for (PrimRef ref : im.planes) found |= im.shapes.intersect(ref, ray, hit);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    rh.ray = make_rtc_ray(ray, hit->t);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    api.rtcIntersect1(im.scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return found;
    // For an instanced mesh the top-level geometry is the instance.
    unsigned top_id = rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID ? rh.hit.instID[0] : rh.hit.geomID;
    const GeometryInfo& info = im.geometries[top_id];
    hit->t = rh.ray.tfar;
    switch (info.kind) {
        case GeometryInfo::Kind::Mesh:
            hit->prim = make_prim_ref(PrimKind::Triangle, rh.hit.primID);
            hit->instance = info.index;
            hit->b1 = rh.hit.u;
            hit->b2 = rh.hit.v;
            break;
        case GeometryInfo::Kind::Spheres:
            hit->prim = make_prim_ref(PrimKind::Sphere, rh.hit.primID);
            break;
        case GeometryInfo::Kind::Shapes:
            hit->prim = im.user.refs[rh.hit.primID];
            break;
    }
    return true;
}

bool EmbreeAccel::occluded(const Ray& ray) const {
    const Impl& im = *m_impl;
    const EmbreeApi& api = im.api;
    PrimHit hit;
    hit.t = ray.t_max;
    for (PrimRef ref : im.planes)
        if (im.shapes.intersect(ref, ray, &hit)) return true;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r = make_rtc_ray(ray, ray.t_max);
    api.rtcOccluded1(im.scene, &context, &r);
    return r.tfar < 0;
}

size_t EmbreeAccel::bytes() const { return static_cast<size_t>(std::max(0LL, m_impl->bytes.load())); }

}  // namespace lucent
