#pragma once

#include "llum/core/Mesh.h"

#include <glm/mat4x4.hpp>

namespace llum {

/// The cells per side of the grid over the image that judges an open mesh.
inline constexpr int ORIENTATION_GRID = 64;

/// Which way a mesh's faces are wound, as SPEC §4 judges it.
struct Orientation {
    /// Every edge (positions welded) is met once in each direction: the mesh encloses a
    /// volume and its signed volume decides.
    bool closed = false;
    double volume = 0.0; ///< signed volume in object space times the sign of det(TG) (closed)
    int frontSamples = 0, backSamples = 0; ///< open: the nearest faces the camera sees
    /// Most of what the camera would see are back faces (counter-clockwise = front).
    bool insideOut = false;
};

/// Judges `mesh` drawn with TG `tg` through `toClip` (projection * view): a closed mesh by its
/// signed volume, an open one (or a closed one of no volume) by the faces nearest the camera
/// over a coarse grid of the image.
Orientation judgeOrientation(const Mesh& mesh, const glm::mat4& tg, const glm::mat4& toClip);

/// True when the mesh's normals mostly point the way its windings do: the sum over
/// triangles of (face normal . the mean of its corners' normals), weighted by area, is
/// positive. False without normals.
bool normalsFollowWinding(const Mesh& mesh);

/// Turns the mesh the other way out: each triangle's winding reversed, its normals negated.
void flipWinding(Mesh& mesh);

} // namespace llum
