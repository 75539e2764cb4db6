#pragma once

// llum_lab: the lab's interaction model, no OpenGL, one for both front ends (the viewer and
// the page). The camera moves here change the scene's own Camera (eye, target, up), so that
// what a front end shows is what `llum render` renders for the saved scene.
#include "llum/core/Camera.h"
#include "llum/core/Scene.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace llum::lab::camera {

/// Turns the eye around the target: `yaw` degrees about `up`, `pitch` degrees about the
/// camera's right axis (kept short of the poles, so the view never flips).
void orbit(Camera& c, float yaw, float pitch);

/// Moves eye and target together by a drag of (dx, dy) pixels (y down) in a view
/// `viewHeight` pixels high: the point under the cursor stays under it at the target's depth.
void pan(Camera& c, float dx, float dy, int viewHeight);

/// Brings the eye `factor` times closer to the target (perspective) or shrinks the view
/// volume `factor` times (orthographic); factor > 1 zooms in.
void zoom(Camera& c, float factor);

/// Points the camera at the scene's bounding sphere from the current direction (frameSphere,
/// as `llum render MODEL` frames a model); nothing changes for a scene without vertices.
void frame(Camera& c, const Scene& scene);

/// Switches the projection keeping the size of things at the target's depth.
void setProjection(Camera& c, Projection p);

/// Where a world point falls in a view of w x h pixels (x right, y down, pixels); z is the
/// window depth in [0, 1] (outside: behind the eye or clipped).
glm::vec3 project(const Camera& c, const glm::vec3& world, int w, int h);

/// The world point under pixel (x, y) (y down) at window depth z, as project() gives it.
glm::vec3 unproject(const Camera& c, const glm::vec3& window, int w, int h);

/// A world point dragged in a view of w x h pixels from pixel `from` to `to` (y down): where
/// it goes in the plane through it parallel to the screen, so that it moves with the cursor.
/// None when the point is behind the eye (it has no place on the screen).
std::optional<glm::vec3> dragPoint(const Camera& c, const glm::vec3& world, glm::vec2 from,
                                   glm::vec2 to, int w, int h);

/// A light's position in world space (one given in eye space, SCO, goes with the camera).
glm::vec3 lightWorldPosition(const Camera& c, const Light& l);
/// Puts the light at world point `world`, in its own space.
void placeLight(const Camera& c, Light& l, const glm::vec3& world);

} // namespace llum::lab::camera
