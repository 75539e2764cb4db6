#pragma once

#include "llum/core/Camera.h"
#include "llum/core/Material.h"
#include "llum/core/Mesh.h"
#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace llum {

enum class Shading { None, Flat, Gouraud, Phong };
enum class Space { World, Eye };
enum class SpecularModel { Phong, Blinn };
enum class ProvokingVertex { Last, First };
/// The normal flat shading lights a triangle with (docs/shading.md): its face normal, the
/// lecture's flat shading, or its provoking vertex's own normal, as a plain OpenGL `flat`
/// varying gives it (smoothed normals then show the provoking vertex: stripes).
enum class FlatNormal { Face, Provoking };
enum class NormalsMode { Vertex, Face, File };

inline constexpr int MAX_LIGHTS = 8;

struct Light {
    bool directional = false;
    glm::vec3 position{0.0f, 0.0f, 1.0f};  ///< point light (posFocus)
    glm::vec3 direction{0.0f, 0.0f, 1.0f}; ///< towards the light, when directional
    glm::vec3 color{1.0f, 1.0f, 1.0f};     ///< If
    Space space = Space::World;
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f}; ///< c, l, q of 1 / (c + l d + q d^2)
};

/// One step of a scene file's transform list, as written there.
struct TransformStep {
    enum class Kind { Translate, Rotate, Scale, Matrix };
    Kind kind = Kind::Translate;
    glm::vec4 value{0.0f};  ///< translate, scale: x y z; rotate: degrees, then the axis as given
    glm::mat4 matrix{1.0f}; ///< Matrix

    static TransformStep translate(glm::vec3 t) {
        return {Kind::Translate, glm::vec4(t, 0.0f), {}};
    }
    static TransformStep rotate(float degrees, glm::vec3 axis) {
        return {Kind::Rotate, {degrees, axis.x, axis.y, axis.z}, {}};
    }
    static TransformStep scale(glm::vec3 s) { return {Kind::Scale, glm::vec4(s, 0.0f), {}}; }
    static TransformStep fromMatrix(const glm::mat4& m) { return {Kind::Matrix, {}, m}; }
};

/// TG of a transform list: each step multiplies on the right (the scene file's order).
glm::mat4 composeTransform(const std::vector<TransformStep>& steps);

/// Where an object's geometry comes from and how it is prepared; kept so that a viewer can
/// change a parameter and rebuild. A primitive's shape parameters are the PrimitiveShape.
struct ObjectSpec : PrimitiveShape {
    std::optional<Primitive> primitive; ///< none for a mesh
    std::filesystem::path mesh;         ///< resolved model path when there is no primitive
    NormalsMode normals = NormalsMode::Vertex;
    Weighting weighting = Weighting::Uniform;
    std::optional<Material> material; ///< overrides the file's materials
    /// A model alone (SPEC §4): the file's normals where it has them, `normals` otherwise.
    bool preferFileNormals = false;
    /// A model alone found inside out (SPEC §4): its winding is reversed (and its normals
    /// negated) once it is built, on every rebuild too.
    bool turnRightWayOut = false;
    /// The steps the Object's TG was composed from, kept so that a written scene lists them
    /// again; used only while composeTransform(steps) == transform (empty: TG alone).
    std::vector<TransformStep> steps;
};

struct Object {
    ObjectSpec spec;
    glm::mat4 transform{1.0f};      ///< TG
    Mesh mesh;                      ///< ready to draw: normals and materials filled in
    bool fileNormals = false;       ///< mesh.normals are the model file's own
    std::vector<std::string> notes; ///< what the model file has that llum does not use
};

struct ImageSettings {
    int width = 512;
    int height = 512;
    glm::vec3 background{0.0f, 0.0f, 0.0f};
    int samples = 1;
};

inline constexpr int MAX_IMAGE_SIZE = 16384; ///< per side
/// At most 8192 x 8192 in all: colour, depth and read-back buffers of 256 MiB each.
inline constexpr long long MAX_IMAGE_PIXELS = 8192LL * 8192LL;
inline constexpr int MAX_SAMPLES = 16;

struct Scene {
    Camera camera;
    glm::vec3 ambient{0.2f, 0.2f, 0.2f}; ///< Ia
    std::vector<Light> lights;
    Shading shading = Shading::Phong;
    SpecularModel specular = SpecularModel::Phong;
    bool twoSided = false;
    /// Extension: back faces are not drawn (glEnable(GL_CULL_FACE)); SPEC §2 draws both sides.
    bool cullBackFaces = false;
    ProvokingVertex provokingVertex = ProvokingVertex::Last;
    /// Flat shading's normal: by default the provoking vertex's own (OpenGL's flat: the colour
    /// computed at that vertex); Face (extension) lights each triangle with its face normal.
    FlatNormal flatNormal = FlatNormal::Provoking;
    std::vector<Object> objects;
    ImageSettings image;
    /// What loading found and the user should know (an inside-out mesh, a property llum does
    /// not use), one line each; the command line prints them as `llum: note:` lines.
    std::vector<std::string> notes;
};

/// A length for drawn vectors and normals lines: 1.5% of the diagonal of the box around every
/// object's vertices in world space (0.05 for an empty or non-finite scene).
float sceneScale(const Scene& scene);

/// What the viewer's normals overlay needs of a mesh, in its own space: the mean length of its
/// triangles' edges and the diagonal of its bounding box.
struct MeshExtent {
    float meanEdge = 0.0f, diagonal = 0.0f;
};
MeshExtent meshExtent(const Mesh& mesh);

/// The length one object's normals are drawn at: half its mean edge length, at most 5% of its
/// diagonal (a floor of two triangles), times TG's scale (the cube root of |det| of its 3x3);
/// 0.05 for a mesh with no edge. Each object its own, so that a teapot's normals do not take
/// the length of the floor it stands on.
float normalOverlayLength(const MeshExtent& extent, const glm::mat4& tg);

/// True if the scene is drawn lit with face normals whatever its meshes' normals: flat shading
/// with `flatNormal` Face. Both renderers then draw facetedMesh() of each object.
bool litWithFaceNormals(const Scene& scene);

/// What flat shading with face normals draws of `mesh`: each triangle its own three vertices
/// with the triangle's face normal (expandFlat), the corners' positions and materials kept,
/// in the same triangle order.
Mesh facetedMesh(const Mesh& mesh);

/// `scene` with every object's mesh faceted when litWithFaceNormals(scene), else a copy.
Scene facetedForDrawing(const Scene& scene);

const char* toString(Shading s);
/// Parses none|flat|gouraud|phong; throws UsageError otherwise.
Shading parseShading(const std::string& s);

} // namespace llum
