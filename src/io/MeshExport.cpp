#include "llum/io/MeshExport.h"

#include "llum/core/Error.h"
#include "llum/core/Version.h"
#include "llum/io/AtomicFile.h"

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

// Assimp 5.2, which reads llum's PLY files back, skips a newline byte that follows
// `end_header`, so a binary body whose first byte is 0x0a is read one byte off and Assimp
// aborts (PlyRoundTripFuzz found it: about one file in 256). The body's first byte is the low
// byte of the first vertex's first coordinate: pick which vertex goes first and, in the rarer
// case that no vertex will do, which coordinate the header lists first (readers find x, y and
// z by name).
struct PlyLead {
    int axis = 0;
    std::size_t vertex = 0;
};

unsigned char firstByte(float f) { // the low byte, on this little-endian host
    unsigned char b;
    std::memcpy(&b, &f, 1);
    return b;
}

PlyLead plyLead(const Mesh& mesh, const std::string& where) {
    for (int axis = 0; axis < 3; ++axis)
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
            if (firstByte(mesh.positions[v][axis]) != '\n')
                return {axis, v};
    if (mesh.vertexCount() == 0)
        return {};
    throw Error(where + ": the first byte of every coordinate of every vertex is 0x0a, which "
                        "the PLY reader llum uses (Assimp) misreads; write it as .obj");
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
    const PlyLead lead = plyLead(mesh, where);
    // The vertex written first and the one it displaces trade places; every other keeps its own.
    auto fileIndex = [&lead](std::size_t v) {
        return v == 0 ? lead.vertex : v == lead.vertex ? 0 : v;
    };
    static constexpr char AXES[] = {'x', 'y', 'z'};
    std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by llum ";
    out += VERSION;
    out += "\nelement vertex " + std::to_string(n) + "\n";
    for (int k = 0; k < 3; ++k)
        out += std::string("property float ") + AXES[(lead.axis + k) % 3] + "\n";
    if (withNormals)
        out += "property float nx\nproperty float ny\nproperty float nz\n";
    out += "element face " + std::to_string(mesh.triangleCount()) +
           "\nproperty list uchar int vertex_indices\nend_header\n";
    out.reserve(out.size() + n * (withNormals ? 24 : 12) + mesh.triangleCount() * 13);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t v = fileIndex(i);
        for (int k = 0; k < 3; ++k)
            put(out, mesh.positions[v][(lead.axis + k) % 3]);
        if (withNormals)
            put(out, mesh.normals[v]);
    }
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        put(out, std::uint8_t{3});
        for (int k = 0; k < 3; ++k)
            put(out, static_cast<std::int32_t>(fileIndex(mesh.indices[3 * f + k])));
    }
    return out;
}

void writeMesh(const Mesh& mesh, const std::filesystem::path& path, ObjNormals normals,
               bool materials, const MaterialNames* names) {
    if (meshFormatOf(path) == MeshFormat::Obj)
        writeObj(mesh, path, normals, materials, names);
    else
        writeFileAtomically(path, plyBytes(mesh, path.string()));
}

} // namespace llum
