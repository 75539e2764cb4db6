#include "llum/MeshExport.h"

#include "llum/AtomicFile.h"
#include "llum/Error.h"
#include "llum/Version.h"

#include <bit>
#include <cctype>
#include <cstring>

namespace llum {

namespace {

static_assert(std::endian::native == std::endian::little,
              "plyBytes() writes the host's floats as binary_little_endian");

template <class T> void put(std::string& out, const T& value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

} // namespace

MeshFormat meshFormatOf(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".obj")
        return MeshFormat::Obj;
    if (ext == ".ply")
        return MeshFormat::Ply;
    throw UsageError(path.string() + ": a mesh is written as .obj or .ply, not \"" +
                     path.extension().string() + "\"");
}

std::string plyBytes(const Mesh& mesh, const std::string& where, std::uint64_t maxVertices) {
    const std::size_t n = mesh.vertexCount();
    if (n > maxVertices)
        throw Error(where + ": " + std::to_string(n) +
                    " vertices, more than a PLY's int indices "
                    "hold (" +
                    std::to_string(maxVertices) + "); write it as .obj");
    const bool withNormals = mesh.normals.size() == n && n > 0;
    std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by llum ";
    out += VERSION;
    out += "\nelement vertex " + std::to_string(n) +
           "\nproperty float x\nproperty float y\nproperty float z\n";
    if (withNormals)
        out += "property float nx\nproperty float ny\nproperty float nz\n";
    out += "element face " + std::to_string(mesh.triangleCount()) +
           "\nproperty list uchar int vertex_indices\nend_header\n";
    out.reserve(out.size() + n * (withNormals ? 24 : 12) + mesh.triangleCount() * 13);
    for (std::size_t v = 0; v < n; ++v) {
        put(out, mesh.positions[v]);
        if (withNormals)
            put(out, mesh.normals[v]);
    }
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        put(out, std::uint8_t{3});
        for (int k = 0; k < 3; ++k)
            put(out, static_cast<std::int32_t>(mesh.indices[3 * f + k]));
    }
    return out;
}

void writeMesh(const Mesh& mesh, const std::filesystem::path& path, ObjNormals normals,
               bool materials) {
    if (meshFormatOf(path) == MeshFormat::Obj)
        writeObj(mesh, path, normals, materials);
    else
        writeFileAtomically(path, plyBytes(mesh, path.string()));
}

} // namespace llum
