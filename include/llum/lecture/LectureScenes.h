#pragma once

#include "llum/core/Scene.h"

#include <glm/vec2.hpp>

#include <filesystem>
#include <string>

namespace llum::lecture {

/// Where the lecture's real model lives (glmark2-data's bunny).
inline const std::filesystem::path BUNNY = "/usr/share/glmark2/models/bunny.obj";

/// The real model of the figures: $LLUM_REAL_MODEL if set (tests: a missing one), else BUNNY.
std::filesystem::path realModel();

/// The lecture's square ([-1,1]^2 in the plane z = 0, facing +z) as `subdivisions` x
/// `subdivisions` cells, in its orange material, built.
Object lectureSquare(int subdivisions);

/// The lecture's square ([-1,1]^2, facing the camera on its axis) as `subdivisions` x
/// `subdivisions` cells, under one white point light at `lightHeight` above its centre,
/// moved by `lightOffset` in the square's plane.
Scene squareUnderLight(float lightHeight, Shading shading, int subdivisions, int size,
                       glm::vec2 lightOffset = {0.0f, 0.0f});

/// One object (primitive name or a model path) framed in front of the camera, lit by one
/// white light above, to the right and in front.
Scene objectScene(const std::string& primitiveOrModel, Shading shading, NormalsMode normals,
                  int size);

/// The built-in default scene (teapot on a square under a close light) at `size`.
Scene finalScene(Shading shading, int size);

} // namespace llum::lecture
