#pragma once

// What a front end's GPU copy of the session's scene must take before the next draw: the whole
// scene after setScene, else each object marked dirty, rebuilt from its spec (REBUILD) or given
// its material again (MATERIAL). The rebuilding is here; the front end uploads.
#include "llum/lab/Session.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include <glm/vec2.hpp>

namespace llum::lab {

/// Settles the edits (settleEdits, Controls.h: every marked mesh rebuilt, or none when one
/// throws, and the marks cleared), then calls `uploadAll` once when the whole scene is new,
/// else `uploadObject(i)` for each object that changed, in order. Throws what buildObject
/// throws: then every object keeps the mesh it was drawn with and its mark.
void syncScene(Session& s, const std::function<void()>& uploadAll,
               const std::function<void(std::size_t)>& uploadObject);

/// A scene file or a model opened in place of the session's scene, and the session's scene
/// saved as a scene file, each saying so in the status line (in the session's language).
/// Throw what loadInput and writeScene throw, the session left as it was.
void openScene(Session& s, const std::filesystem::path& path);
void saveScene(Session& s, const std::filesystem::path& path);

/// `--size WxH` (or `WXH`): the 3D view's size, 1 to 16384 each way. Throws UsageError.
glm::ivec2 parseViewSize(const std::string& text);

} // namespace llum::lab
