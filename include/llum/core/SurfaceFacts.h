#pragma once

#include "llum/core/Mesh.h"

#include <glm/vec3.hpp>

namespace llum {

/// What a mesh's connectivity and orientation say about which of its faces can be seen,
/// computed once per mesh (GlRenderer: at upload). Positions are welded as `weldIds` welds
/// them (the mesh's positionIds, or exact position); a triangle with two equal welded corners
/// covers no pixel and is left out.
struct SurfaceFacts {
    bool closed = false;   ///< every edge is shared by exactly two triangles
    bool oriented = false; ///< closed, and each edge traversed in opposite directions by the two
    /// Oriented, and every connected component encloses a positive signed volume (its faces'
    /// counter-clockwise fronts point outwards), clearly above rounding (a flat, two-layer
    /// sheet encloses none and does not count).
    bool outward = false;
    glm::vec3 center{0.0f}; ///< a sphere holding every vertex (object space)
    float radius = 0.0f;

    /// True when no back face can be seen from outside the bounding sphere, so culling them
    /// there draws the same image in exact arithmetic (on the rasteriser's snapped geometry a
    /// back face can still win at the outline: GlRenderer::setExactCulling keeps the back
    /// faces near it). Assumed beyond what is checked: no
    /// component passes through itself inside out (not tested: self-intersection).
    bool backFacesHiddenFromOutside() const { return outward; }
};

/// The facts of `mesh` (O(triangles log triangles)).
SurfaceFacts surfaceFacts(const Mesh& mesh);

} // namespace llum
