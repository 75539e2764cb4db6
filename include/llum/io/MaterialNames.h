#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace llum {

/// A model file's own material names (an OBJ's `usemtl red`), kept for writing the mesh
/// again: the names by number and each triangle's number (-1: none). Empty when the file
/// names none.
struct MaterialNames {
    std::vector<std::string> names;
    std::vector<std::int32_t> ofTriangle;

    bool empty() const { return names.empty(); }
};

} // namespace llum
