#pragma once

#include "llum/core/Material.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace llum {

/// An indexed triangle mesh with the lecture's per-vertex attributes. All per-vertex arrays
/// have positions.size() entries once the mesh is ready to draw (normals may be empty before
/// normals are computed).
struct Mesh {
    std::vector<glm::vec3> positions;   ///< `vertex`
    std::vector<glm::vec3> normals;     ///< `normal`, empty until computed or read
    std::vector<glm::vec3> ambient;     ///< `matamb` (ka)
    std::vector<glm::vec3> diffuse;     ///< `matdiff` (kd)
    std::vector<glm::vec3> specular;    ///< `matspec` (ks)
    std::vector<float> shininess;       ///< `matshin` (n)
    std::vector<std::uint32_t> indices; ///< three per triangle

    /// Optional: vertices with equal ids share one position of the source (an OBJ `v` index).
    /// A hint that saves work: two ids of one position are still welded together. Empty means
    /// "weld by exact position". Same size as positions when present.
    std::vector<std::uint32_t> positionIds;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return indices.size() / 3; }

    /// Sets every vertex's material attributes to `m`.
    void setMaterial(const Material& m);

    /// The material when every vertex has the same one, bit for bit (ka, kd, ks and n); none
    /// when they differ or the mesh has no vertices. The GPU renderer then feeds it as
    /// uniforms instead of per-vertex attributes: the same values, fewer varyings.
    std::optional<Material> uniformMaterial() const;

    /// Appends `other` (indices offset).
    void append(const Mesh& other);

    /// Throws ParseError naming `where` if a coordinate is NaN or infinite, an index is out of
    /// range, attribute arrays disagree in size or there are no triangles.
    void validate(const std::string& where) const;
};

} // namespace llum
