#pragma once

#include "llum/core/Mesh.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace llum {

/// How the face normals around a vertex are summed (SPEC §3 `weighting`).
enum class Weighting {
    Uniform, ///< the lecture: normalize(sum of unit face normals)
    Area,    ///< each face normal weighted by the triangle's area
    Angle,   ///< each face normal weighted by the corner angle at the vertex
};

/// The normal a vertex gets when no face around it has a usable normal (documented).
inline constexpr glm::vec3 FALLBACK_NORMAL{0.0f, 0.0f, 1.0f};

/// Unit normal of the triangle (a, b, c), counter-clockwise front; the zero vector if the
/// triangle is degenerate (zero area or not finite).
glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

/// One unit (or zero, for degenerate triangles) normal per triangle.
std::vector<glm::vec3> faceNormals(const Mesh& mesh);

/// Ids such that two vertices have the same id exactly when they share a position: the
/// mesh's positionIds when present (ids that name the same position merged: a source may list
/// a position twice), otherwise a weld by exact position (-0 and +0 are one). Ids are dense,
/// 0..count-1, numbered in order of first appearance. Returns the count in `count`.
std::vector<std::uint32_t> weldIds(const Mesh& mesh, std::uint32_t& count);

/// Smoothed per-vertex normals ("suavitzat d'arestes"): for each welded vertex (weldIds: by
/// position, across the source's duplicate positions and across materials) the
/// normalised weighted sum of the unit normals of the faces around it. Degenerate faces add
/// nothing; a vertex without a usable face gets FALLBACK_NORMAL. Never NaN.
void computeVertexNormals(Mesh& mesh, Weighting weighting);

/// Each triangle its own three vertices carrying its face normal (normals: "face").
/// Degenerate triangles get FALLBACK_NORMAL.
Mesh expandFlat(const Mesh& mesh);

} // namespace llum
