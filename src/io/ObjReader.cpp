#include "ReaderSupport.h"
#include "Readers.h"
#include "llum/core/Error.h"

// Only the MTL reader of tinyobjloader is used (Debian's library carries the implementation).
// Its OBJ parser was measured 3x slower than this one on large files (one allocation per
// face) and reads `nan`, `inf` or a missing coordinate as 0 without a word.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <string_view>
#include <vector>

namespace llum::io {

namespace {

constexpr std::uint32_t NONE = std::numeric_limits<std::uint32_t>::max();

std::string readWhole(const std::filesystem::path& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                         std::fclose);
    if (!file)
        throw IoError(path.string() + ": cannot open: " + std::strerror(errno));
    std::string text;
    std::error_code ec;
    if (const auto size = std::filesystem::file_size(path, ec); !ec)
        text.reserve(size);
    char chunk[1 << 16];
    std::size_t n;
    while ((n = std::fread(chunk, 1, sizeof chunk, file.get())) > 0)
        text.append(chunk, n);
    if (std::ferror(file.get()))
        throw IoError(path.string() + ": cannot read: " + std::strerror(errno));
    return text;
}

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

/// 'text' (built by appending: GCC 12 warns falsely on "'" + std::string).
std::string quoted(std::string_view text) {
    std::string out(1, '\'');
    out += text;
    out += '\'';
    return out;
}

bool finite3(const float* v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/// One (v, vn, material) corner per vertex; chains per position (nearly always of length
/// one) are cheaper than a hash map over millions of corners.
struct VertexTable {
    std::vector<std::uint32_t> firstAt; ///< per file position
    std::vector<std::uint32_t> next;    ///< per vertex
    std::vector<std::int32_t> normal, material, position;

    std::uint32_t find(std::uint32_t v, std::int32_t vn, std::int32_t mat) {
        if (v >= firstAt.size())
            firstAt.resize(std::max<std::size_t>(v + 1, firstAt.size() * 2), NONE);
        std::uint32_t id = firstAt[v];
        while (id != NONE && (normal[id] != vn || material[id] != mat))
            id = next[id];
        if (id != NONE)
            return id;
        id = static_cast<std::uint32_t>(next.size());
        next.push_back(firstAt[v]);
        firstAt[v] = id;
        normal.push_back(vn);
        material.push_back(mat);
        position.push_back(static_cast<std::int32_t>(v));
        return id;
    }
};

class ObjParser {
  public:
    ObjParser(const std::filesystem::path& path, std::string_view text)
        : path_(path), name_(path.string()), text_(text) {}

    ImportedModel parse() {
        const char* p = text_.data();
        const char* const end = p + text_.size();
        for (line_ = 1; p < end; ++line_) {
            const char* eol = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
            if (!eol)
                eol = end;
            parseLine(p, eol);
            p = eol + 1;
        }
        return finish();
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw ParseError(name_ + ":" + std::to_string(line_) + ": " + what);
    }

    std::string_view token(const char*& p, const char* eol) const {
        while (p < eol && isBlank(*p))
            ++p;
        const char* start = p;
        while (p < eol && !isBlank(*p))
            ++p;
        return {start, std::size_t(p - start)};
    }

    float number(const char*& p, const char* eol, const char* keyword) const {
        const std::string_view t = token(p, eol);
        if (t.empty())
            fail(std::string("`") + keyword + "` needs three coordinates");
        const char* first = t.data();
        const char* last = first + t.size();
        if (*first == '+' && last - first > 1 && first[1] != '-')
            ++first; // isFloatText, as from_chars, takes no '+'
        if (!isFloatText(first, last))
            fail(quoted(t) + " is not a number");
        // Out of range, strtof says which way: +-HUGE_VALF or ~0. llum never calls setlocale,
        // so the decimal point is '.'.
        const float value = std::strtof(std::string(first, last).c_str(), nullptr);
        if (!std::isfinite(value))
            fail(quoted(t) + " is not a finite number");
        return value;
    }

    /// A 1-based or negative (relative) OBJ index into `count` items, as 0-based.
    std::uint32_t index(std::string_view t, const char*& p, const char* last, std::size_t count,
                        const char* what) const {
        long long i = 0;
        const auto [ptr, ec] = std::from_chars(p, last, i);
        if (ec != std::errc() || (ptr != last && *ptr != '/'))
            fail(quoted(t) + " is not a face corner");
        p = ptr;
        const long long resolved = i < 0 ? static_cast<long long>(count) + i : i - 1;
        if (i == 0 || resolved < 0 || resolved >= static_cast<long long>(count))
            fail("`f` refers to " + std::string(what) + " " + std::to_string(i) +
                 ", which does not exist (" + std::to_string(count) + " defined before it)");
        return static_cast<std::uint32_t>(resolved);
    }

    void parseLine(const char* p, const char* eol) {
        const std::string_view keyword = token(p, eol);
        if (keyword == "v") {
            for (int k = 0; k < 3; ++k)
                positions_.push_back(number(p, eol, "v"));
            vertexColor(p, eol);
        } else if (keyword == "vn") {
            for (int k = 0; k < 3; ++k)
                normals_.push_back(number(p, eol, "vn"));
        } else if (keyword == "f") {
            face(p, eol);
        } else if (keyword == "usemtl") {
            const std::string_view n = token(p, eol);
            const auto it = materialIds_.find(std::string(n));
            material_ = it == materialIds_.end() ? -1 : it->second;
        } else if (keyword == "mtllib") {
            for (std::string_view file = token(p, eol); !file.empty(); file = token(p, eol))
                loadMtl(std::string(file));
        } else if (keyword == "vt") {
            hasTexcoords_ = true;
        }
        // vp, l, p, g, o, s, comments and the rest carry nothing llum draws.
    }

    // After x y z: nothing, w (ignored, as the weight of a rational curve is), or r g b (the
    // vertex colour extension of MeshLab, Blender and others).
    void vertexColor(const char* p, const char* eol) {
        float extra[4];
        int count = 0;
        for (std::string_view t = token(p, eol); !t.empty(); t = token(p, eol)) {
            if (count == 4)
                fail("`v` has more than 6 numbers: x y z, then w or r g b");
            const char* q = t.data();
            extra[count++] = number(q, q + t.size(), "v");
        }
        if (count == 2 || count == 4)
            fail("`v` has " + std::to_string(3 + count) +
                 " numbers: x y z, then w or r g b (a colour needs all three)");
        const std::size_t v = positions_.size() / 3 - 1;
        if (count == 3 && !(extra[0] >= 0.0f && extra[1] >= 0.0f && extra[2] >= 0.0f))
            fail("`v` colour (the 4th to 6th numbers) must not be negative");
        if (count == 3) {
            if (colors_.size() < 3 * v)
                colors_.resize(3 * v, -1.0f); // earlier `v` lines without a colour
            colors_.insert(colors_.end(), extra, extra + 3);
        } else if (!colors_.empty()) {
            colors_.insert(colors_.end(), {-1.0f, -1.0f, -1.0f});
        }
        hasWeight_ = hasWeight_ || count == 1;
    }

    void face(const char* p, const char* eol) {
        corners_.clear();
        const std::size_t positionCount = positions_.size() / 3;
        const std::size_t normalCount = normals_.size() / 3;
        for (std::string_view t = token(p, eol); !t.empty(); t = token(p, eol)) {
            const char* c = t.data();
            const char* last = c + t.size();
            const std::uint32_t v = index(t, c, last, positionCount, "vertex");
            std::int32_t vn = -1;
            if (c < last && *c == '/') {
                ++c;
                if (c < last && *c != '/')
                    index(t, c, last, texcoordCountUnknown(), "texture coordinate");
                if (c < last && *c == '/') {
                    ++c;
                    if (c < last)
                        vn = static_cast<std::int32_t>(index(t, c, last, normalCount, "normal"));
                }
            }
            if (c != last)
                fail(quoted(t) + " is not a face corner");
            everyCornerHasNormal_ = everyCornerHasNormal_ && vn >= 0;
            corners_.push_back(vertices_.find(v, vn, material_));
        }
        if (corners_.size() < 3)
            fail("a face needs at least three vertices");
        hasMaterial_ = hasMaterial_ || material_ >= 0;
        for (std::size_t k = 2; k < corners_.size(); ++k) // a fan keeps the winding
            indices_.insert(indices_.end(), {corners_[0], corners_[k - 1], corners_[k]});
    }

    // Texture coordinates are not kept; any index that parses is accepted.
    static std::size_t texcoordCountUnknown() { return std::numeric_limits<std::uint32_t>::max(); }

    void loadMtl(const std::string& file) {
        // As tinyobjloader and Assimp do, a missing MTL leaves its materials undefined: the
        // faces that use them get the default material.
        std::ifstream in(path_.parent_path() / file);
        if (!in)
            return;
        const std::size_t before = objMaterials_.size();
        std::string warn, err;
        tinyobj::LoadMtl(&materialIds_, &objMaterials_, &in, &warn, &err);
        for (std::size_t i = before; i < objMaterials_.size(); ++i) {
            const tinyobj::material_t& m = objMaterials_[i];
            hasTextures_ = hasTextures_ || !m.diffuse_texname.empty() ||
                           !m.ambient_texname.empty() || !m.specular_texname.empty() ||
                           !m.bump_texname.empty() || !m.normal_texname.empty();
            if (!finite3(m.ambient) || !finite3(m.diffuse) || !finite3(m.specular) ||
                !std::isfinite(m.shininess) || m.shininess < 0.0f)
                throw ParseError(name_ + ": material '" + m.name + "' in " + file +
                                 ": Ka, Kd, Ks must be finite, Ns finite and not negative");
            Material out;
            out.ambient = {m.ambient[0], m.ambient[1], m.ambient[2]};
            out.diffuse = {m.diffuse[0], m.diffuse[1], m.diffuse[2]};
            out.specular = {m.specular[0], m.specular[1], m.specular[2]};
            out.shininess = m.shininess;
            materials_.push_back(out);
        }
    }

    ImportedModel finish() {
        ImportedModel model;
        model.hasFileMaterials = hasMaterial_;
        model.hasFileNormals = everyCornerHasNormal_ && !indices_.empty();
        if (!model.hasFileNormals) {
            // Normals on some corners only are dropped, so split vertices must merge again.
            VertexTable merged;
            std::vector<std::uint32_t> remap(vertices_.next.size(), NONE);
            for (std::uint32_t& i : indices_) {
                if (remap[i] == NONE)
                    remap[i] = merged.find(std::uint32_t(vertices_.position[i]), -1,
                                           vertices_.material[i]);
                i = remap[i];
            }
            vertices_ = std::move(merged);
        }
        Mesh& mesh = model.mesh;
        const std::size_t n = vertices_.next.size();
        mesh.positions.resize(n);
        mesh.positionIds.resize(n);
        if (model.hasFileNormals)
            mesh.normals.resize(n);
        mesh.setMaterial(Material::defaults());
        for (std::size_t i = 0; i < n; ++i) {
            const auto v = std::size_t(vertices_.position[i]);
            mesh.positions[i] = {positions_[3 * v], positions_[3 * v + 1], positions_[3 * v + 2]};
            mesh.positionIds[i] = static_cast<std::uint32_t>(v);
            if (model.hasFileNormals) {
                const auto vn = std::size_t(vertices_.normal[i]);
                mesh.normals[i] = {normals_[3 * vn], normals_[3 * vn + 1], normals_[3 * vn + 2]};
            }
            if (const std::int32_t m = vertices_.material[i]; m >= 0) {
                mesh.ambient[i] = materials_[std::size_t(m)].ambient;
                mesh.diffuse[i] = materials_[std::size_t(m)].diffuse;
                mesh.specular[i] = materials_[std::size_t(m)].specular;
                mesh.shininess[i] = materials_[std::size_t(m)].shininess;
            }
            // A vertex colour is kd (SPEC §3), over the MTL's Kd; ks and n stay.
            if (3 * v + 2 < colors_.size() && colors_[3 * v] >= 0.0f) {
                const glm::vec3 kd(colors_[3 * v], colors_[3 * v + 1], colors_[3 * v + 2]);
                mesh.diffuse[i] = kd;
                mesh.ambient[i] = Material::ambientFor(kd);
                model.hasVertexColors = true;
            }
        }
        if (hasTextures_)
            model.notes.push_back(name_ + ": its textures are not used (llum draws materials "
                                          "and vertex colours only)");
        else if (hasTexcoords_)
            model.notes.push_back(name_ + ": its texture coordinates (vt) are not used");
        if (hasWeight_)
            model.notes.push_back(name_ + ": the w of its `v` lines is not used");
        if (hasMaterial_) {
            for (const tinyobj::material_t& m : objMaterials_)
                model.materialNames.names.push_back(m.name);
            model.materialNames.ofTriangle.reserve(indices_.size() / 3);
            for (std::size_t t = 0; t + 2 < indices_.size(); t += 3)
                model.materialNames.ofTriangle.push_back(vertices_.material[indices_[t]]);
        }
        mesh.indices = std::move(indices_);
        return model;
    }

    const std::filesystem::path& path_;
    const std::string name_;
    std::string_view text_;
    std::size_t line_ = 0;

    std::vector<float> positions_, normals_; ///< the file's `v` and `vn`, xyz each
    /// `v` colours, rgb each, -1 for a `v` without one; empty when no `v` has one
    std::vector<float> colors_;
    bool hasTexcoords_ = false, hasWeight_ = false, hasTextures_ = false;
    std::map<std::string, int> materialIds_;
    std::vector<tinyobj::material_t> objMaterials_;
    std::vector<Material> materials_; ///< parallel to objMaterials_
    std::int32_t material_ = -1;      ///< the current `usemtl`
    bool hasMaterial_ = false;
    bool everyCornerHasNormal_ = true;

    VertexTable vertices_;
    std::vector<std::uint32_t> corners_, indices_;
};

} // namespace

ImportedModel readObj(const std::filesystem::path& path) {
    const std::string text = readWhole(path);
    return ObjParser(path, text).parse();
}

} // namespace llum::io
