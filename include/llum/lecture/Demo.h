#pragma once

#include <filesystem>
#include <functional>

namespace llum::lecture {

/// `llum demo`: the built-in default scene (a teapot on a square under a close light) rendered
/// in the four shading modes into `folder` (made if missing) as default-none.png ...
/// default-phong.png, then the scene itself as default.json (phong); `wrote` is told each file
/// once it is written. Throws IoError when the folder cannot be made or a file written.
void writeDemo(const std::filesystem::path& folder,
               const std::function<void(const std::filesystem::path&)>& wrote);

} // namespace llum::lecture
