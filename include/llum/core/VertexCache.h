#pragma once

#include "llum/core/Mesh.h"

#include <cstddef>

namespace llum {

/// Reorders the mesh's triangles (not its vertices, not a triangle's corners) so that
/// consecutive triangles share vertices: Tom Forsyth's linear-speed vertex cache
/// optimisation ("Linear-Speed Vertex Cache Optimisation", 2006) for a 32-entry LRU cache.
/// A GPU's (or llvmpipe's) post-transform cache then shades each vertex about once instead
/// of once per triangle around it. Triangle winding, provoking vertices and the image drawn
/// are unchanged, up to the order of fragments at exactly equal depth.
void optimizeTriangleOrder(Mesh& mesh);

/// buildObject reorders a model file's triangles (not a primitive's, not face normals')
/// when it has this many.
inline constexpr std::size_t REORDER_MIN_TRIANGLES = 4096;
inline constexpr std::size_t REORDER_MAX_TRIANGLES = 1000000;

/// The average number of vertices a `cacheSize`-entry FIFO cache misses per triangle
/// (ACMR: 3 with no reuse, about 0.5-0.7 for a well-ordered mesh).
double averageCacheMissRatio(const Mesh& mesh, int cacheSize = 32);

} // namespace llum
