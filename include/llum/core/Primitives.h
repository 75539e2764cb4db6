#pragma once

#include "llum/core/Mesh.h"

#include <optional>
#include <string_view>
#include <vector>

namespace llum {

/// The shapes llum generates (a scene's "primitive").
enum class Primitive { Quad, Cube, Sphere, Icosphere, Torus, Teapot };

/// The shape parameters of the primitives, each of which takes some of them (PrimitiveInfo).
struct PrimitiveShape {
    int subdivisions = 1;         ///< quad cells per side; icosphere levels (default 2 there)
    int slices = 32, stacks = 16; ///< sphere
    int rings = 48, sides = 24;   ///< torus
    float majorRadius = 0.7f, minorRadius = 0.3f; ///< torus
    int tessellation = 8;                         ///< teapot
};

/// An integer parameter of a primitive: its name (in a scene file and the viewer's script),
/// where it is kept, its default and the range a scene may ask for: wide enough for any
/// lesson, small enough that a typo cannot ask for billions of triangles. `sliderMax` is where
/// the viewer's slider stops.
struct PrimitiveParameter {
    std::string_view name;
    int PrimitiveShape::*field;
    int defaultValue, min, max;
    int sliderMax;
};

/// A positive real parameter of a primitive.
struct PrimitiveRadius {
    std::string_view name;
    float PrimitiveShape::*field;
};

/// One row of the primitives' table.
struct PrimitiveInfo {
    Primitive primitive;
    std::string_view name;
    std::vector<PrimitiveParameter> parameters;
    std::vector<PrimitiveRadius> radii;
    Mesh (*make)(const PrimitiveShape& shape);
};

/// Every primitive, in the order of the enum.
const std::vector<PrimitiveInfo>& primitives();
const PrimitiveInfo& primitiveInfo(Primitive p);
/// The primitive called `name` ("quad", ...), if there is one.
std::optional<Primitive> findPrimitive(std::string_view name);
/// The names of the primitives: "quad, cube, sphere, icosphere, torus, teapot".
std::string primitiveNames();
/// The integer parameter `name` of `p`, or nullptr when `p` does not take it.
const PrimitiveParameter* findParameter(Primitive p, std::string_view name);
/// The primitives that take the parameter `name` and its range in each, for messages:
/// "a quad (1..1024) or an icosphere (0..8)".
std::string parameterRanges(std::string_view name);

/// Generates `p` with the parameters it takes from `shape`.
Mesh makePrimitive(Primitive p, const PrimitiveShape& shape);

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
