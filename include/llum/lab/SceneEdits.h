#pragma once

// llum_lab: the scene edits both front ends make (the viewer's script and panel, the page's
// controls), each validated here with its range and its one error message (UsageError), so
// that a value one front end refuses the other refuses with the same words. They change the
// scene's description (lights, materials, an object's spec); the caller rebuilds a mesh whose
// spec changed (buildObject) and draws again.
#include "llum/core/Material.h"
#include "llum/core/Scene.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace llum::lab::edit {

/// Light `i` of the scene: "light 3: the scene has 2 light(s), numbered from 0".
Light& light(Scene& scene, int i);
/// Object `i` of the scene: "object 3: the scene has 2 object(s), numbered from 0".
Object& object(Scene& scene, int i);

/// A colour (a light's, ka, kd, ks): three finite numbers, none negative.
glm::vec3 colour(const glm::vec3& c);
/// A point light at `p` (a directional one becomes a point light): finite.
void setPosition(Light& l, const glm::vec3& p);
/// A directional light along `d`, normalised: finite and not the zero vector.
void setDirection(Light& l, const glm::vec3& d);
/// A light's position as the page's sliders move it: finite; a directional light stays one.
void movePosition(Light& l, const glm::vec3& p);
void setColour(Light& l, const glm::vec3& c);
/// Attaching a light to the camera makes it an eye-space light where it is now (it then
/// moves with the camera); detaching makes it a world light where it is now.
void attach(Light& l, const Camera& camera, bool attached);
/// A white point light at the eye, in world space; its index. Throws at MAX_LIGHTS.
std::size_t addLight(Scene& scene);
void removeLight(Scene& scene, int i);

/// Material `m` checked: colours as colour(), the shininess n finite and not negative.
Material material(const Material& m);
/// Material from the page's ten numbers (ka rgb, kd rgb, ks rgb, n), checked as material().
Material material(const std::vector<float>& values);
/// Object `i`'s material: the override the scene file would carry, and the mesh's own.
void setMaterial(Object& o, const Material& m);

/// An object's normals: a primitive has no file normals.
void setNormals(ObjectSpec& spec, NormalsMode mode);
/// A quad's or an icosphere's subdivisions, in the primitive's range ("subdivisions apply to a
/// quad (1..1024) or an icosphere (0..8), not 9"); any other object takes none.
void setSubdivisions(ObjectSpec& spec, int n);
/// Whether the object's primitive takes subdivisions.
bool takesSubdivisions(const ObjectSpec& spec);

// The page's controls act on every object, each rebuilt (buildObject) after the edit.

/// Face or vertex normals for every object ("normals are face or vertex, not \"file\""): what
/// `--normals` does; a model's own normals are dropped.
void setNormals(Scene& scene, const std::string& mode);
/// uniform, area or angle for every object: how vertex normals sum the faces around a vertex.
void setWeighting(Scene& scene, const std::string& mode);
/// The subdivisions of every object whose primitive takes them (setSubdivisions); throws when
/// no object takes them.
void setSubdivisions(Scene& scene, int n);

} // namespace llum::lab::edit
