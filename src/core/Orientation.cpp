#include "llum/core/Orientation.h"

#include "Hash.h"
#include "llum/core/Normals.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace llum {

namespace {

constexpr int GRID = ORIENTATION_GRID;
// A closed mesh whose signed volume is smaller than this fraction of the cube on its bounding
// box's longest side is flat (a sheet listed with both windings): the camera decides.
constexpr double MIN_VOLUME_FRACTION = 1e-6;

// The sum over directed edges (a, b) of h(a, b) - h(b, a): zero when every edge is met once
// in each direction (a closed, consistently wound surface: the boundary of a volume), and,
// but for a chance of 2^-64, not zero otherwise. No table of edges: one pass, no memory.
bool isClosed(const Mesh& mesh, const std::vector<std::uint32_t>& ids) {
    std::uint64_t sum = 0;
    auto edge = [&](std::uint32_t a, std::uint32_t b) {
        sum +=
            detail::mix64(std::uint64_t{a} << 32 | b) - detail::mix64(std::uint64_t{b} << 32 | a);
    };
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        const std::uint32_t a = ids[mesh.indices[3 * f]], b = ids[mesh.indices[3 * f + 1]],
                            c = ids[mesh.indices[3 * f + 2]];
        edge(a, b);
        edge(b, c);
        edge(c, a);
    }
    return sum == 0;
}

} // namespace

Orientation judgeOrientation(const Mesh& mesh, const glm::mat4& tg, const glm::mat4& toClip) {
    Orientation o;
    if (mesh.triangleCount() == 0)
        return o;
    std::uint32_t count = 0;
    const std::vector<std::uint32_t> ids = weldIds(mesh, count);
    o.closed = isClosed(mesh, ids);
    if (o.closed) {
        // About the bounding box's centre: the volume does not depend on the origin, but its
        // rounding does (a model 1e7 away from the origin).
        glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-lo);
        for (const glm::vec3& p : mesh.positions) {
            lo = glm::min(lo, glm::dvec3(p));
            hi = glm::max(hi, glm::dvec3(p));
        }
        const glm::dvec3 centre = 0.5 * (lo + hi);
        double six = 0.0;
        for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
            const glm::dvec3 a = glm::dvec3(mesh.positions[mesh.indices[3 * f]]) - centre;
            const glm::dvec3 b = glm::dvec3(mesh.positions[mesh.indices[3 * f + 1]]) - centre;
            const glm::dvec3 c = glm::dvec3(mesh.positions[mesh.indices[3 * f + 2]]) - centre;
            six += glm::dot(a, glm::cross(b, c));
        }
        const double det = glm::determinant(glm::dmat3(glm::mat3(tg)));
        o.volume = six / 6.0 * (det < 0.0 ? -1.0 : 1.0);
        const double side = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
        if (std::abs(o.volume) > MIN_VOLUME_FRACTION * side * side * side &&
            std::isfinite(o.volume)) {
            o.insideOut = o.volume < 0.0;
            return o;
        }
    }
    // The nearest triangle (by its centroid's depth) in each cell of a coarse grid over the
    // image, front or back by its winding on the screen (which TG's mirroring flips too).
    const glm::mat4 m = toClip * tg;
    std::vector<float> depth(GRID * GRID, std::numeric_limits<float>::infinity());
    std::vector<signed char> facing(GRID * GRID, 0);
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        glm::vec3 ndc[3];
        bool visible = true;
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 c = m * glm::vec4(mesh.positions[mesh.indices[3 * f + k]], 1.0f);
            if (!(c.w > 0.0f)) {
                visible = false;
                break;
            }
            ndc[k] = glm::vec3(c) / c.w;
        }
        if (!visible)
            continue;
        const float area = (ndc[1].x - ndc[0].x) * (ndc[2].y - ndc[0].y) -
                           (ndc[2].x - ndc[0].x) * (ndc[1].y - ndc[0].y);
        if (!(area != 0.0f) || !std::isfinite(area))
            continue;
        const glm::vec3 centroid = (ndc[0] + ndc[1] + ndc[2]) / 3.0f;
        if (!(std::abs(centroid.x) < 1.0f && std::abs(centroid.y) < 1.0f &&
              std::abs(centroid.z) < 1.0f))
            continue;
        const int cx = std::min(GRID - 1, static_cast<int>((centroid.x + 1.0f) * 0.5f * GRID));
        const int cy = std::min(GRID - 1, static_cast<int>((centroid.y + 1.0f) * 0.5f * GRID));
        const std::size_t cell = static_cast<std::size_t>(cy) * GRID + cx;
        if (centroid.z < depth[cell]) {
            depth[cell] = centroid.z;
            facing[cell] = area > 0.0f ? 1 : -1;
        }
    }
    for (signed char s : facing) {
        o.frontSamples += s > 0;
        o.backSamples += s < 0;
    }
    o.insideOut = o.backSamples > o.frontSamples;
    return o;
}

bool normalsFollowWinding(const Mesh& mesh) {
    if (mesh.normals.size() != mesh.positions.size())
        return false;
    double sum = 0.0;
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        const std::uint32_t* i = mesh.indices.data() + 3 * f;
        const glm::dvec3 a(mesh.positions[i[0]]), b(mesh.positions[i[1]]), c(mesh.positions[i[2]]);
        const glm::dvec3 n = glm::dvec3(mesh.normals[i[0]]) + glm::dvec3(mesh.normals[i[1]]) +
                             glm::dvec3(mesh.normals[i[2]]);
        const double d = glm::dot(glm::cross(b - a, c - a), n);
        if (std::isfinite(d))
            sum += d;
    }
    return sum > 0.0;
}

void flipWinding(Mesh& mesh) {
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f)
        std::swap(mesh.indices[3 * f + 1], mesh.indices[3 * f + 2]);
    for (glm::vec3& n : mesh.normals)
        n = -n;
}

} // namespace llum
