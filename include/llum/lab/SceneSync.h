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

/// Calls `uploadAll` once when the whole scene is new, else `uploadObject(i)` for each dirty
/// object once it is rebuilt, in order, clearing the marks as it goes. Throws what
/// buildObject throws: that object keeps the mesh it was drawn with, the objects after it keep
/// their marks.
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
