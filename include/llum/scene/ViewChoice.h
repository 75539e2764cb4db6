#pragma once

#include "llum/core/Camera.h"

#include <glm/vec3.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace llum {

/// `--up`: which of the model file's axes points up; Auto picks it (autoUpAxis).
enum class UpAxis { Auto, X, Y, Z };

/// `--view AZIMUTH,ELEVATION[,DISTANCE]`: where the camera looks from, around its target.
/// Azimuth turns about the up axis (degrees, 0 = from the front, 90 = from the right),
/// elevation above the horizontal plane (degrees, below 90 either way); distance from the
/// target, in the scene's units (for a model alone: in radii of its bounding sphere). None:
/// the distance the camera has (a model alone: the framing's).
struct ViewAngles {
    float azimuth = 0.0f, elevation = 0.0f;
    std::optional<float> distance;
};

/// "30,20" or "30,20,4"; throws UsageError naming `--view` and the text otherwise (not
/// numbers, |elevation| >= 90, a distance not above 0).
ViewAngles parseViewAngles(const std::string& text);
/// "x", "y", "z" or "auto"; throws UsageError otherwise.
UpAxis parseUpAxis(const std::string& text);
const char* toString(UpAxis axis);

/// The up axis a model file's format stands for: Z for .3ds, .blend and .stl (3ds Max,
/// Blender, 3D printing), Y for every other (.obj, .ply, .off, .gltf, .glb: OpenGL's).
UpAxis formatUpAxis(const std::filesystem::path& model);

/// `--up auto` for a model: the format's axis (formatUpAxis), unless the model is shortest
/// along it and longer by over 5% along the other of Y and Z: then that other one (a model made
/// Y-up and saved as .3ds, or Z-up and saved as .obj, stands on its feet). `extent` is the
/// model's bounding box size along the file's own axes.
UpAxis autoUpAxis(const std::filesystem::path& model, const glm::vec3& extent);

/// A direction along the file's axes as it is in the mesh llum reads from it: the same but for
/// .3ds, whose importer (Assimp) turns the file's Z-up into Y-up: file (x, y, z) is mesh
/// (x, z, -y). fileDirection goes the other way.
glm::vec3 meshDirection(const std::filesystem::path& model, const glm::vec3& fileDirection);
glm::vec3 fileDirection(const std::filesystem::path& model, const glm::vec3& meshDirection);

/// The unit vector of an axis (X, Y, Z; Auto: Y), and the front that goes with it as up:
/// +Z for Y (and X) up, -Y for Z up (Blender's front view looks from -Y).
glm::vec3 axisVector(UpAxis axis);
glm::vec3 frontFor(UpAxis axis);

/// Where a model alone's camera looks from: its up and front in the mesh's space, and the
/// angles around it. The default is the framing llum always had: from +Z, Y up.
struct CameraPlacement {
    glm::vec3 up{0.0f, 1.0f, 0.0f}, front{0.0f, 0.0f, 1.0f};
    ViewAngles angles;
};

/// Puts the camera at `angles` around its target: `up` is the camera's up, `front` (made
/// orthogonal to up) the direction from the target to the eye at azimuth 0 and elevation 0,
/// and azimuth 90 the direction up x front (from the right, seen from the front). The
/// distance is `angles.distance` or the camera's current one; near and far scale with it.
void placeCamera(Camera& camera, const glm::vec3& up, const glm::vec3& front,
                 const ViewAngles& angles);

} // namespace llum
