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

/// What buildObject spent, for a caller that times it (llum bench).
struct BuildTimes {
    double loadMs = 0.0;    ///< reading the model file, or generating the primitive
    double normalsMs = 0.0; ///< the material and the normals
};

/// A model alone: camera framed on its bounding sphere, one white light at the eye (eye
/// space), the default material unless the file has its own.
Scene sceneForModel(const std::filesystem::path& model, BuildTimes* times = nullptr);

/// The same framing around an object already built (its mesh ready to draw).
Scene sceneForObject(Object object);

/// (Re)builds `object.mesh` from `object.spec`: generates or loads, applies the material and
/// computes normals as the spec says, validates it and, for a model file, orders its
/// triangles for the vertex cache. Throws ParseError/IoError.
void buildObject(Object& object, BuildTimes* times = nullptr);

/// A scene file (loadScene) or, for any other path, a model alone (sceneForModel), as every
/// command that takes either reads it.
Scene loadInput(const std::filesystem::path& path);

/// True if the path names a scene file (.json) rather than a model.
bool isSceneFile(const std::filesystem::path& path);

} // namespace llum
