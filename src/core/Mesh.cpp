#include "llum/core/Mesh.h"

#include "FloatBits.h"
#include "llum/core/Error.h"

#include <cmath>
#include <cstdint>

namespace llum {

void Mesh::setMaterial(const Material& m) {
    const std::size_t n = positions.size();
    ambient.assign(n, m.ambient);
    diffuse.assign(n, m.diffuse);
    specular.assign(n, m.specular);
    shininess.assign(n, m.shininess);
}

namespace {

// Bitwise, not ==: 0.0 and -0.0 compare equal but need not give the same pixel, and the
// uniform path must draw exactly what the per-vertex path draws.
bool sameBits(float a, float b) {
    return floatBits(a) == floatBits(b);
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) {
    return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z);
}

} // namespace

std::optional<Material> Mesh::uniformMaterial() const {
    const std::size_t n = positions.size();
    if (n == 0 || ambient.size() != n || diffuse.size() != n || specular.size() != n ||
        shininess.size() != n)
        return std::nullopt;
    for (std::size_t i = 1; i < n; ++i)
        if (!sameBits(ambient[i], ambient[0]) || !sameBits(diffuse[i], diffuse[0]) ||
            !sameBits(specular[i], specular[0]) || !sameBits(shininess[i], shininess[0]))
            return std::nullopt;
    return Material{ambient[0], diffuse[0], specular[0], shininess[0]};
}

void Mesh::append(const Mesh& other) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    const bool idsHere = !positionIds.empty() || positions.empty();
    std::uint32_t idBase = 0;
    for (std::uint32_t id : positionIds)
        idBase = std::max(idBase, id + 1);
    positions.insert(positions.end(), other.positions.begin(), other.positions.end());
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
    ambient.insert(ambient.end(), other.ambient.begin(), other.ambient.end());
    diffuse.insert(diffuse.end(), other.diffuse.begin(), other.diffuse.end());
    specular.insert(specular.end(), other.specular.begin(), other.specular.end());
    shininess.insert(shininess.end(), other.shininess.begin(), other.shininess.end());
    indices.reserve(indices.size() + other.indices.size());
    for (std::uint32_t i : other.indices)
        indices.push_back(base + i);
    // Position ids stay meaningful only if both sides have them.
    if (idsHere && !other.positionIds.empty()) {
        for (std::uint32_t id : other.positionIds)
            positionIds.push_back(idBase + id);
    } else {
        positionIds.clear();
    }
}

void Mesh::validate(const std::string& where) const {
    const std::size_t n = positions.size();
    if (indices.empty())
        throw ParseError(where + ": the mesh has no triangles");
    if (indices.size() % 3 != 0)
        throw ParseError(where + ": the index count is not a multiple of 3");
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3& p = positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw ParseError(where + ": vertex " + std::to_string(i + 1) +
                             " has a coordinate that is not a finite number");
    }
    for (std::size_t i = 0; i < indices.size(); ++i)
        if (indices[i] >= n)
            throw ParseError(where + ": triangle " + std::to_string(i / 3 + 1) +
                             " refers to vertex " + std::to_string(indices[i] + 1) + " of " +
                             std::to_string(n));
    auto sized = [n](std::size_t s) { return s == 0 || s == n; };
    if (!sized(normals.size()) || !sized(ambient.size()) || !sized(diffuse.size()) ||
        !sized(specular.size()) || !sized(shininess.size()) || !sized(positionIds.size()))
        throw ParseError(where + ": per-vertex attribute arrays differ in size");
}

} // namespace llum
