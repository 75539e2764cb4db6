#pragma once

#include "llum/core/Scene.h"
#include "llum/scene/ViewChoice.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace llum {

/// What the command line overrides while a scene or a model is loaded (SPEC §4).
struct LoadOptions {
    /// Every mesh's `normals` (and every primitive's, but for `file`: a primitive has none).
    std::optional<NormalsMode> normals;
    bool twoSided = false; ///< `--two-sided`: the scene's two_sided
    /// `--up`: a model alone's up axis (Auto: autoUpAxis); for a scene, the camera's up
    /// (Auto: the scene's own).
    UpAxis up = UpAxis::Auto;
    /// `--view`: the camera around its target (a model alone: from the front when none).
    std::optional<ViewAngles> view;
};

/// Reads a scene file (SPEC §3). Throws IoError if it cannot be read and ParseError for
/// malformed JSON ("file:line:col: ..."), unknown keys, wrong types and values out of range
/// ("file:line:col: objects[1].material.shininess: ..."). Meshes are loaded and prepared.
Scene loadScene(const std::filesystem::path& path, const LoadOptions& options = {});

/// Parses scene text; relative mesh paths resolve against `baseDir`; `sourceName` names the
/// text in error messages.
Scene parseScene(std::string_view text, const std::filesystem::path& baseDir,
                 std::string_view sourceName, const LoadOptions& options = {});

/// The built-in default scene: a lit teapot on a quad under a close light.
Scene defaultScene();

/// What buildObject spent, for a caller that times it (llum bench).
struct BuildTimes {
    double loadMs = 0.0;    ///< reading the model file, or generating the primitive
    double normalsMs = 0.0; ///< the material and the normals
};

/// A model alone: camera framed on its bounding sphere, one white light at the eye (eye
/// space), the default material unless the file has its own, the file's normals where it has
/// them (smoothed vertex normals otherwise; `options.normals` overrides). A mesh wound inside
/// out is turned the right way out, with a note saying so. `times`, if given, gets what
/// building the object took.
Scene sceneForModel(const std::filesystem::path& model, const LoadOptions& options = {},
                    BuildTimes* times = nullptr);

/// The same framing around an object already built (its mesh ready to draw), and the same
/// inside-out check, seen from `placement`.
Scene sceneForObject(Object object, const CameraPlacement& placement = {});

/// Where a model alone is seen from: `options.up` (Auto: autoUpAxis on the mesh's extent) as
/// the file's axis, in the mesh's space (meshDirection), and `options.view`.
CameraPlacement placementForModel(const std::filesystem::path& model, const Mesh& mesh,
                                  const LoadOptions& options);

/// `--view` and `--up` on a scene's camera (not a model alone's): with `--up` the camera's up
/// is that axis and azimuth 0 looks from its front (frontFor); without, the camera keeps its
/// up and azimuth 0 is its own direction laid level. The distance stays unless given.
/// Nothing happens when neither is given.
void applyView(Camera& camera, const LoadOptions& options);

/// `camera.fit` (SPEC §3): the camera keeps its direction (eye - target), up, projection and
/// fovy, and moves to see the bounding sphere of every object with a 10% margin (for an
/// orthographic camera, `height` grows to it); near and far follow the sphere. Nothing
/// happens without objects.
void fitCamera(Scene& scene);

/// The finding when a mesh object is wound inside out as the camera sees it (SPEC §4),
/// without a trailing full stop; none otherwise. A mesh drawn with file normals that point
/// against its winding is not inside out (the normals say where out is); with normals that
/// follow the winding it is judged as any other.
std::optional<std::string> insideOutFinding(const Object& object, const Camera& camera,
                                            const ImageSettings& image);

/// (Re)builds `object.mesh` from `object.spec`: generates or loads, applies the material and
/// computes normals as the spec says, validates it and, for a model file, orders its
/// triangles for the vertex cache. Throws ParseError/IoError.
void buildObject(Object& object, BuildTimes* times = nullptr);

/// A scene file (loadScene) or, for any other path, a model alone (sceneForModel), as every
/// command that takes either reads it. The scene's findings are in `Scene::notes`.
Scene loadInput(const std::filesystem::path& path, const LoadOptions& options = {});

/// True if the path names a scene file (.json) rather than a model.
bool isSceneFile(const std::filesystem::path& path);

} // namespace llum
