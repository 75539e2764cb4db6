#pragma once

#include "llum/Scene.h"

#include <filesystem>
#include <string_view>

namespace llum {

/// Reads a scene file (SPEC §3). Throws IoError if it cannot be read and ParseError for
/// malformed JSON ("file:line:col: ..."), unknown keys, wrong types and values out of range
/// ("file:line:col: objects[1].material.shininess: ..."). Meshes are loaded and prepared.
Scene loadScene(const std::filesystem::path& path);

/// Parses scene text; relative mesh paths resolve against `baseDir`; `sourceName` names the
/// text in error messages.
Scene parseScene(std::string_view text, const std::filesystem::path& baseDir,
                 std::string_view sourceName);

/// The built-in default scene: a lit teapot on a quad under a close light.
Scene defaultScene();

/// A model alone: camera framed on its bounding sphere, one white light at the eye (eye
/// space), the default material unless the file has its own.
Scene sceneForModel(const std::filesystem::path& model);

/// The same framing around an object already built (its mesh ready to draw).
Scene sceneForObject(Object object);

/// (Re)builds `object.mesh` from `object.spec`: generates or loads, applies the material and
/// computes normals as the spec says. Throws ParseError/IoError.
void buildObject(Object& object);

/// True if the path names a scene file (.json) rather than a model.
bool isSceneFile(const std::filesystem::path& path);

} // namespace llum
