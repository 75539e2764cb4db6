#include "llum/ObjExport.h"

#include "llum/AtomicFile.h"
#include "llum/Normals.h"
#include "llum/Version.h"

#include <glm/vec3.hpp>

#include <bit>
#include <cassert>
#include <charconv>
#include <cstring>
#include <limits>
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
    bool operator==(const MaterialKey& o) const {
        return sameBits(ka, o.ka) && sameBits(kd, o.kd) && sameBits(ks, o.ks) &&
               std::bit_cast<std::uint32_t>(n) == std::bit_cast<std::uint32_t>(o.n);
    }
};

MaterialKey keyOf(const Mesh& mesh, std::uint32_t v) {
    return {mesh.ambient[v], mesh.diffuse[v], mesh.specular[v], mesh.shininess[v]};
}

// Each triangle's material number (in order of first use) and the distinct materials.
std::vector<std::uint32_t> triangleMaterials(const Mesh& mesh, std::vector<MaterialKey>& keys) {
    std::vector<std::uint32_t> of(mesh.triangleCount());
    std::uint32_t last = NONE;
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        const MaterialKey k = keyOf(mesh, mesh.indices[3 * f]);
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

} // namespace

std::string mtlText(const Mesh& mesh) {
    if (!hasMaterials(mesh))
        return "";
    std::vector<MaterialKey> keys;
    triangleMaterials(mesh, keys);
    std::string out = "# written by llum ";
    out += VERSION;
    out += "\n";
    for (std::size_t i = 0; i < keys.size(); ++i) {
        out += "newmtl material_" + std::to_string(i + 1) + "\n";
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

std::string objText(const Mesh& mesh, ObjNormals normals, const std::string& mtllib) {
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
    if (!mtllib.empty() && hasMaterials(mesh)) {
        materialOf = triangleMaterials(mesh, keys);
        out += "mtllib " + mtllib + "\n";
    }
    char line[80];
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        if (!materialOf.empty() && (t == 0 || materialOf[t / 3] != materialOf[t / 3 - 1]))
            out += "usemtl material_" + std::to_string(materialOf[t / 3] + 1) + "\n";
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

void writeObj(const Mesh& mesh, const std::filesystem::path& path, ObjNormals normals,
              bool materials) {
    if (materials && hasMaterials(mesh)) {
        std::filesystem::path mtl = path;
        mtl.replace_extension(".mtl");
        std::error_code ec;
        const bool mtlWasThere = std::filesystem::exists(mtl, ec);
        writeFileAtomically(mtl, mtlText(mesh));
        try {
            writeFileAtomically(path, objText(mesh, normals, mtl.filename().string()));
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
