#include "llum/io/ObjExport.h"

#include "llum/core/Error.h"
#include "llum/core/Normals.h"
#include "llum/core/Version.h"
#include "llum/io/AtomicFile.h"

#include <glm/vec3.hpp>

#include <bit>
#include <cassert>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <vector>

namespace llum {

namespace {

constexpr std::uint32_t NONE = std::numeric_limits<std::uint32_t>::max();

// Nine significant digits identify every float. Shortest round-trip output (to_chars without
// a precision) is prettier, but sits at the edge of the float's interval, and tinyobjloader's
// approximate parser reads a few such numbers (large exponents) one ulp off; nine digits read
// back bit-exact with it, with Assimp and with strtof.
void appendVec(std::string& out, const char* keyword, const glm::vec3& v) {
    char buf[64];
    char* p = buf;
    for (const char* k = keyword; *k; ++k)
        *p++ = *k;
    for (int i = 0; i < 3; ++i) {
        *p++ = ' ';
        p = std::to_chars(p, buf + sizeof buf, v[i], std::chars_format::general, 9).ptr;
    }
    *p++ = '\n';
    out.append(buf, p);
}

void appendUint(char*& p, std::uint32_t value) {
    p = std::to_chars(p, p + 10, value).ptr;
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool hasMaterials(const Mesh& mesh) {
    const std::size_t n = mesh.vertexCount();
    return n > 0 && mesh.ambient.size() == n && mesh.diffuse.size() == n &&
           mesh.specular.size() == n && mesh.shininess.size() == n;
}

struct MaterialKey {
    glm::vec3 ka, kd, ks;
    float n;
    std::int32_t name; ///< the file's material's number, or -1
    bool operator==(const MaterialKey& o) const {
        return sameBits(ka, o.ka) && sameBits(kd, o.kd) && sameBits(ks, o.ks) &&
               std::bit_cast<std::uint32_t>(n) == std::bit_cast<std::uint32_t>(o.n) &&
               name == o.name;
    }
};

bool usable(const MaterialNames* names, const Mesh& mesh) {
    return names != nullptr && !names->empty() && names->ofTriangle.size() == mesh.triangleCount();
}

MaterialKey keyOf(const Mesh& mesh, std::size_t f, const MaterialNames* names) {
    const std::uint32_t v = mesh.indices[3 * f];
    std::int32_t name = -1;
    if (usable(names, mesh) && names->ofTriangle[f] >= 0 &&
        std::size_t(names->ofTriangle[f]) < names->names.size())
        name = names->ofTriangle[f];
    return {mesh.ambient[v], mesh.diffuse[v], mesh.specular[v], mesh.shininess[v], name};
}

// Each triangle's material number (in order of first use) and the distinct materials: by
// value, and by the file's name where it has one (two names of one value stay two).
std::vector<std::uint32_t> triangleMaterials(const Mesh& mesh, std::vector<MaterialKey>& keys,
                                             const MaterialNames* names) {
    std::vector<std::uint32_t> of(mesh.triangleCount());
    std::uint32_t last = NONE;
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        const MaterialKey k = keyOf(mesh, f, names);
        // Faces of one material come in runs: the last one first, then the few others.
        if (last == NONE || !(keys[last] == k)) {
            last = NONE;
            for (std::uint32_t i = 0; i < keys.size() && last == NONE; ++i)
                if (keys[i] == k)
                    last = i;
            if (last == NONE) {
                last = static_cast<std::uint32_t>(keys.size());
                keys.push_back(k);
            }
        }
        of[f] = last;
    }
    return of;
}

// The name each material is written under: the file's (a second material of one name, split
// by vertex colours, gets `_2`, `_3`...), else material_K.
std::vector<std::string> materialNames(const std::vector<MaterialKey>& keys,
                                       const MaterialNames* names) {
    std::vector<std::string> out;
    std::map<std::string, int> used;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        std::string name = keys[i].name >= 0 ? names->names[std::size_t(keys[i].name)]
                                             : "material_" + std::to_string(i + 1);
        if (const int n = ++used[name]; n > 1)
            name += "_" + std::to_string(n);
        out.push_back(name);
    }
    return out;
}

} // namespace

std::string mtlText(const Mesh& mesh, const MaterialNames* names) {
    if (!hasMaterials(mesh))
        return "";
    std::vector<MaterialKey> keys;
    triangleMaterials(mesh, keys, names);
    const std::vector<std::string> written = materialNames(keys, names);
    std::string out = std::string(MTL_HEADER) + VERSION + "\n";
    for (std::size_t i = 0; i < keys.size(); ++i) {
        out += "newmtl " + written[i] + "\n";
        appendVec(out, "Ka", keys[i].ka);
        appendVec(out, "Kd", keys[i].kd);
        appendVec(out, "Ks", keys[i].ks);
        char buf[32];
        char* end =
            std::to_chars(buf, buf + sizeof buf, keys[i].n, std::chars_format::general, 9).ptr;
        out += "Ns ";
        out.append(buf, end);
        out += "\n";
    }
    return out;
}

std::string objText(const Mesh& mesh, ObjNormals normals, const std::string& mtllib,
                    const MaterialNames* names) {
    const std::size_t n = mesh.vertexCount();
    const bool withNormals = !mesh.normals.empty();
    assert((!withNormals || mesh.normals.size() == n) && "objText(): normals and positions differ");

    std::uint32_t positionCount = 0;
    const std::vector<std::uint32_t> weld = weldIds(mesh, positionCount);

    // One `v` per welded position (first vertex of each id), one `vn` per distinct normal of
    // a welded position: per vertex for smoothed normals, per corner for face normals.
    std::vector<std::uint32_t> representative(positionCount, NONE), vnOf(n, NONE);
    for (std::size_t i = 0; i < n; ++i)
        if (representative[weld[i]] == NONE)
            representative[weld[i]] = static_cast<std::uint32_t>(i);
    std::vector<std::uint32_t> normalSource; // vertex whose normal each `vn` writes
    const bool perCorner = withNormals && normals == ObjNormals::PerCorner;
    if (perCorner) {
        // Corners are numbered in face order; vnOf is unused.
        normalSource.reserve(mesh.indices.size());
        for (std::uint32_t v : mesh.indices)
            normalSource.push_back(v);
    } else if (withNormals) {
        // Chains of the vertices with a `vn` per welded position: nearly always one or a few.
        std::vector<std::uint32_t> firstAt(positionCount, NONE), next(n, NONE);
        normalSource.reserve(positionCount);
        for (std::size_t i = 0; i < n; ++i) {
            std::uint32_t j = firstAt[weld[i]];
            while (j != NONE && !sameBits(mesh.normals[j], mesh.normals[i]))
                j = next[j];
            if (j != NONE) {
                vnOf[i] = vnOf[j];
                continue;
            }
            vnOf[i] = static_cast<std::uint32_t>(normalSource.size());
            normalSource.push_back(static_cast<std::uint32_t>(i));
            next[i] = firstAt[weld[i]];
            firstAt[weld[i]] = static_cast<std::uint32_t>(i);
        }
    }

    std::string out;
    out.reserve(std::size_t(positionCount) * 40 + normalSource.size() * 40 +
                mesh.triangleCount() * 40 + 128);
    out += "# written by llum ";
    out += VERSION;
    out += ": " + std::to_string(positionCount) + " v, " + std::to_string(normalSource.size()) +
           " vn, " + std::to_string(mesh.triangleCount()) + " f\n";
    for (std::uint32_t id = 0; id < positionCount; ++id)
        appendVec(out, "v", mesh.positions[representative[id]]);
    for (std::uint32_t source : normalSource)
        appendVec(out, "vn", mesh.normals[source]);
    std::vector<MaterialKey> keys;
    std::vector<std::uint32_t> materialOf;
    std::vector<std::string> written;
    if (!mtllib.empty() && hasMaterials(mesh)) {
        materialOf = triangleMaterials(mesh, keys, names);
        written = materialNames(keys, names);
        out += "mtllib " + mtllib + "\n";
    }
    char line[80];
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        if (!materialOf.empty() && (t == 0 || materialOf[t / 3] != materialOf[t / 3 - 1]))
            out += "usemtl " + written[materialOf[t / 3]] + "\n";
        char* p = line;
        *p++ = 'f';
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t vertex = mesh.indices[t + k];
            *p++ = ' ';
            appendUint(p, weld[vertex] + 1);
            if (withNormals) {
                *p++ = '/';
                *p++ = '/';
                appendUint(p, perCorner ? std::uint32_t(t + k + 1) : vnOf[vertex] + 1);
            }
        }
        *p++ = '\n';
        out.append(line, p);
    }
    return out;
}

bool writtenByLlum(const std::filesystem::path& mtl) {
    std::ifstream in(mtl, std::ios::binary);
    std::string head(std::strlen(MTL_HEADER), '\0');
    in.read(head.data(), std::streamsize(head.size()));
    return in && head == MTL_HEADER;
}

void writeObj(const Mesh& mesh, const std::filesystem::path& path, ObjNormals normals,
              bool materials, const MaterialNames* names) {
    if (materials && hasMaterials(mesh)) {
        std::filesystem::path mtl = path;
        mtl.replace_extension(".mtl");
        std::error_code ec;
        const bool mtlWasThere = std::filesystem::exists(mtl, ec);
        // Someone's own .mtl (the model's, beside it) is never replaced: only one whose first
        // line says llum wrote it.
        if (mtlWasThere && !writtenByLlum(mtl))
            throw IoError(mtl.string() +
                          ": exists and was not written by llum (its first line "
                          "is not \"" +
                          std::string(MTL_HEADER) +
                          "...\"): not overwritten; give the output another name");
        writeFileAtomically(mtl, mtlText(mesh, names));
        try {
            writeFileAtomically(path, objText(mesh, normals, mtl.filename().string(), names));
        } catch (...) {
            // Nothing written when the command fails: a .mtl made for it goes too.
            if (!mtlWasThere)
                std::filesystem::remove(mtl, ec);
            throw;
        }
        return;
    }
    writeFileAtomically(path, objText(mesh, normals));
}

} // namespace llum
