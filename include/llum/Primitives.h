#pragma once

#include "llum/Mesh.h"

namespace llum {

// Every primitive comes with positions, indices (counter-clockwise front faces), the default
// material and no normals: normals are computed by the caller as the scene asks.
// Arguments out of range throw ParseError.

/// The square [-1,1]^2 in the XY plane, facing +Z, as n x n cells of two triangles:
/// (n+1)^2 vertices, 2 n^2 triangles.
Mesh makeQuad(int subdivisions = 1);

/// The cube [-1,1]^3: 24 vertices (4 per face), 12 triangles.
Mesh makeCube();

/// A UV sphere of radius 1: `slices` around Y, `stacks` from pole to pole.
Mesh makeSphere(int slices = 32, int stacks = 16);

/// A subdivided icosahedron of radius 1 (subdivisions 0 is the icosahedron: 20 triangles;
/// each level multiplies the triangle count by 4).
Mesh makeIcosphere(int subdivisions = 2);

/// A torus around the Y axis: ring radius `major`, tube radius `minor`.
Mesh makeTorus(float major = 0.7f, float minor = 0.3f, int rings = 48, int sides = 24);

/// The Utah teapot (Newell's 32 bicubic patches), `tessellation` steps per patch side,
/// scaled to fit in [-1,1]^3 and centred.
Mesh makeTeapot(int tessellation = 8);

} // namespace llum
