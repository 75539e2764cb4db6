#pragma once

#include "llum/core/Scene.h"

#include <filesystem>
#include <string>

namespace llum {

/// The scene as a version 1 scene file (SPEC §3) that parseScene reads back to the same
/// scene: every setting written out, each object's TG as its 16-number matrix (the steps it
/// was built from are not kept), numbers as the floats they are. A mesh path inside
/// `baseDir` (the folder the file will be in) is written relative to it, any other absolute.
std::string sceneJson(const Scene& scene, const std::filesystem::path& baseDir);

/// Writes sceneJson(scene, path's folder) whole or not at all. Throws IoError.
void writeScene(const Scene& scene, const std::filesystem::path& path);

} // namespace llum
