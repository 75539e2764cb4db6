#pragma once

// Shared by the fuzz targets: inputs that must be files are written to a scratch folder in
// memory (/dev/shm where there is one) under a name with the extension the target asks.

#include "llum/core/Error.h"
#include "llum/core/Mesh.h"
#include "llum/core/Normals.h"
#include "llum/io/ModelImport.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unistd.h>

namespace llum::fuzz {

inline std::filesystem::path scratchFolder() {
    static const std::filesystem::path dir = [] {
        std::filesystem::path base = std::filesystem::exists("/dev/shm")
                                         ? "/dev/shm"
                                         : std::filesystem::temp_directory_path();
        auto d = base / ("llum-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

inline std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size,
                                        const std::string& name) {
    const std::filesystem::path path = scratchFolder() / name;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return path;
}

/// The round-trip targets' start: the input read as an OBJ and smoothed (uniform weights), or
/// nothing when llum refuses it (a clear llum::Error is a right answer to a bad file).
inline std::optional<Mesh> smoothedObj(const std::uint8_t* data, std::size_t size) {
    const auto in = writeInput(data, size, "in.obj");
    Mesh mesh;
    try {
        mesh = importModel(in).mesh;
    } catch (const Error&) {
        return std::nullopt;
    }
    computeVertexNormals(mesh, Weighting::Uniform);
    return mesh;
}

} // namespace llum::fuzz
