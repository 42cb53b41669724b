// SPDX-License-Identifier: MIT
// Recording the events of the recursion as a tree.
#include "lucent/render/ray_tree.h"

namespace lucent {

void RayTreeRecorder::begin_ray(RayKind kind, const Ray& ray, int depth, const Color& weight) {
    RayNode node;
    node.kind = kind;
    node.ray = ray;
    node.depth = depth;
    node.weight = weight;
    node.parent = m_open.empty() ? -1 : m_open.back();
    int index = static_cast<int>(m_nodes.size());
    if (node.parent >= 0) m_nodes[node.parent].children.push_back(index);
    m_nodes.push_back(std::move(node));
    m_open.push_back(index);
}

void RayTreeRecorder::hit(const SurfaceHit& hit, const Normal3f& normal, bool entering) {
    if (m_open.empty()) return;
    RayNode& node = m_nodes[m_open.back()];
    node.has_hit = true;
    node.hit = hit;
    node.normal = normal;
    node.entering = entering;
}

void RayTreeRecorder::miss(const Color&) {}

void RayTreeRecorder::shadow(int light, const LightSample& sample, const Ray& shadow_ray,
                             bool traced, const Color& visible, const Color& contribution) {
    if (m_open.empty()) return;
    m_nodes[m_open.back()].shadows.push_back(
        ShadowRecord{light, sample, shadow_ray, traced, visible, contribution});
}

void RayTreeRecorder::shade(const Color& local, const Color& kr, const Color& reflected,
                            const Color& kt, const Color& transmitted) {
    if (m_open.empty()) return;
    RayNode& node = m_nodes[m_open.back()];
    node.shaded = true;
    node.local = local;
    node.kr = kr;
    node.reflected = reflected;
    node.kt = kt;
    node.transmitted = transmitted;
}

void RayTreeRecorder::end_ray(const Color& radiance) {
    if (m_open.empty()) return;
    m_nodes[m_open.back()].radiance = radiance;
    m_open.pop_back();
}

PathRecord* RayTreeRecorder::open_path() {
    if (m_open.empty()) return nullptr;
    RayNode& node = m_nodes[m_open.back()];
    node.is_path = true;
    return &node.path;
}

void RayTreeRecorder::path_vertex(int, const SurfaceHit&, const Bsdf& bsdf,
                                  const Color& throughput) {
    if (PathRecord* p = open_path()) {
        p->vertex = true;
        p->bsdf = bsdf_name(bsdf);
        p->throughput = throughput;
    }
}

void RayTreeRecorder::path_emission(int light, const Color& Le, float mis_weight,
                                    const Color& contribution) {
    if (PathRecord* p = open_path()) {
        p->emission = true;
        p->emission_light = light;
        p->emitted = Le;
        p->emission_weight = mis_weight;
        p->emission_contribution = contribution;
    }
}

void RayTreeRecorder::path_light(int light, float pmf, const LightLiSample& sample, bool traced,
                                 bool visible, float mis_weight, const Color& contribution) {
    if (PathRecord* p = open_path()) {
        p->light_sample = true;
        p->light_traced = traced;
        p->light = light;
        p->light_pmf = pmf;
        p->sample = sample;
        p->light_visible = visible;
        p->light_weight = mis_weight;
        p->light_contribution = contribution;
    }
}

void RayTreeRecorder::path_scatter(const BsdfSample& sample, const Vector3f& wi,
                                   const Color& throughput) {
    if (PathRecord* p = open_path()) {
        p->scattered = true;
        p->scatter = sample;
        p->direction = wi;
        p->throughput_after = throughput;
    }
}

void RayTreeRecorder::path_roulette(float q, bool survived) {
    if (PathRecord* p = open_path()) {
        p->roulette = true;
        p->roulette_q = q;
        p->survived = survived;
    }
}

}  // namespace lucent
