#pragma once

// llum_lab: a front end's controls over the lab's Session (the page's, web/src/Lab.h): a
// control sends lines of the lab's command language (Script.h), run here as one change, so a
// control and the viewer's script line change the same thing with the same checks and the
// same messages; the edits' meshes rebuilt; a light dragged on the picture; and the values
// the controls show, as JSON.
#include "llum/lab/Session.h"

#include <glm/vec2.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace llum::lab {

/// Runs lines of the lab's command language (docs/viewer.md) on the session as one change:
/// all of them or, on an error, none. Returns "" or the error's message (a malformed line's
/// without the "FILE:LINE: " of a script file). A line that asks a window for something
/// (open, screenshot, mouse, inspect, ...) is refused: controls change the session alone.
std::string runLines(Session& s, std::string_view lines);

/// Rebuilds the meshes of the objects the edits marked (Session::dirty, REBUILD: their
/// normals, weighting or subdivisions) and gives the others marked (MATERIAL) their
/// material, then clears the marks; returns the objects whose mesh changed, for a GPU's copy
/// to follow (after setScene, reuploadAll: all of them, which is the caller's to clear).
/// Every rebuilt mesh is built before any is replaced: when one throws, nothing changed.
std::vector<std::size_t> settleEdits(Session& s);

/// Light `light` dragged on the picture from `from` to `to` (image pixels, row 0 at the top;
/// in a split, of the view the drag starts in): in the plane through the light parallel to
/// the screen, so that it stays under the pointer at its depth (camera::dragPoint). Throws
/// UsageError for no such light, a directional one or one behind the camera, unchanged.
void dragLight(Session& s, int light, glm::vec2 from, glm::vec2 to);

/// What the controls show of the session, as a JSON object: "shading", "specular", "split",
/// "width" and "height" (one view's), the first object's "normals" (face or vertex: a model's
/// own count as vertex; "" without objects) and "weighting" ("" without objects), the first
/// "subdivisions" of an object that takes them (-1: none does), "lights" (each one's
/// "position", "color" and "space") and "materials" (each object's ka rgb, kd rgb, ks rgb, n:
/// its mesh's one material, else the scene file's, else the defaults).
std::string controlsJson(const Session& s);

} // namespace llum::lab
