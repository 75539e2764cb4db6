#include "llum/core/SurfaceFacts.h"

#include "llum/core/Normals.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace llum {

namespace {

// An edge between welded vertices, stored once per triangle side: the smaller id first, and
// whether the triangle runs it from the larger id to the smaller.
struct HalfEdge {
    std::uint64_t key;
    bool reversed;
    bool operator<(const HalfEdge& o) const {
        return key != o.key ? key < o.key : reversed < o.reversed;
    }
};

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t v) {
    while (parent[v] != v) {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    return v;
}

} // namespace

SurfaceFacts surfaceFacts(const Mesh& mesh) {
    SurfaceFacts facts;
    if (mesh.positions.empty())
        return facts;

    glm::dvec3 lo(mesh.positions[0]), hi(mesh.positions[0]);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 c = (lo + hi) * 0.5;
    double r2 = 0.0;
    for (const glm::vec3& p : mesh.positions) {
        const glm::dvec3 d = glm::dvec3(p) - c;
        r2 = std::max(r2, glm::dot(d, d));
    }
    facts.center = glm::vec3(c);
    // Rounded up, and by more than the float centre moved: the sphere holds every vertex.
    const double cShift = glm::length(glm::dvec3(facts.center) - c);
    facts.radius = float((std::sqrt(r2) + cShift) * (1.0 + 1e-6) + 1e-30);
    if (!std::isfinite(facts.radius))
        return facts;

    std::uint32_t count = 0;
    const std::vector<std::uint32_t> id = weldIds(mesh, count);
    std::vector<HalfEdge> edges;
    std::vector<std::uint32_t> tris; // the triangles that cover something
    edges.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t v[3] = {id[mesh.indices[t]], id[mesh.indices[t + 1]],
                                    id[mesh.indices[t + 2]]};
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
            continue; // zero area: no pixel, no edge that matters
        tris.push_back(std::uint32_t(t));
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t a = v[e], b = v[(e + 1) % 3];
            edges.push_back({(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), a > b});
        }
    }
    if (tris.empty())
        return facts;
    std::sort(edges.begin(), edges.end());
    // Closed: each edge exactly twice; oriented: once each way.
    facts.closed = edges.size() % 2 == 0;
    bool opposite = true;
    for (std::size_t i = 0; i < edges.size() && facts.closed; i += 2) {
        facts.closed = edges[i].key == edges[i + 1].key &&
                       (i + 2 == edges.size() || edges[i + 2].key != edges[i].key);
        opposite = opposite && edges[i].reversed != edges[i + 1].reversed;
    }
    facts.oriented = facts.closed && opposite;
    if (!facts.oriented)
        return facts;

    // Connected components over the edges, then each one's signed volume (divergence theorem,
    // about the sphere's centre to keep the terms small).
    std::vector<std::uint32_t> parent(count);
    std::iota(parent.begin(), parent.end(), 0u);
    for (const HalfEdge& e : edges) {
        const std::uint32_t a = findRoot(parent, std::uint32_t(e.key >> 32));
        const std::uint32_t b = findRoot(parent, std::uint32_t(e.key & 0xffffffffu));
        if (a != b)
            parent[a] = b;
    }
    std::vector<double> volume(count, 0.0);
    std::vector<bool> used(count, false);
    for (std::uint32_t t : tris) {
        const glm::dvec3 a = glm::dvec3(mesh.positions[mesh.indices[t]]) - c;
        const glm::dvec3 b = glm::dvec3(mesh.positions[mesh.indices[t + 1]]) - c;
        const glm::dvec3 d = glm::dvec3(mesh.positions[mesh.indices[t + 2]]) - c;
        const std::uint32_t root = findRoot(parent, id[mesh.indices[t]]);
        volume[root] += glm::dot(a, glm::cross(b, d)) / 6.0;
        used[root] = true;
    }
    // A component must enclose clearly more than rounding could make of nothing: 1e-9 of the
    // bounding sphere's cube (a flat two-layer sheet has zero volume, and its coincident
    // layers tie in depth).
    const double minVolume = 1e-9 * r2 * std::sqrt(r2);
    facts.outward = true;
    for (std::uint32_t v = 0; v < count; ++v)
        if (used[v] && !(volume[v] > minVolume))
            facts.outward = false;
    return facts;
}

} // namespace llum
