#include "llum/core/Primitives.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <unordered_map>

namespace llum {

namespace {

constexpr int MAX_SUBDIVISIONS = 4096;
constexpr int MAX_ICOSPHERE_LEVEL = 8;

void checkRange(const char* what, const char* name, int value, int lo, int hi) {
    if (value < lo || value > hi)
        throw ParseError(std::string(what) + ": " + name + " must be between " +
                         std::to_string(lo) + " and " + std::to_string(hi) + ", not " +
                         std::to_string(value));
}

// Two counter-clockwise triangles for the cell a -> b -> c -> d (in order around it).
void pushCell(std::vector<std::uint32_t>& indices, std::uint32_t a, std::uint32_t b,
              std::uint32_t c, std::uint32_t d) {
    indices.insert(indices.end(), {a, b, c, a, c, d});
}

// cos and sin of 2 pi k / n, with the quarter turns exact so that the seams and poles land on
// exactly the same coordinates every time (the weld relies on bitwise equality).
std::array<float, 2> turn(int k, int n) {
    k %= n;
    if (4 * k == n)
        return {0.0f, 1.0f};
    if (2 * k == n)
        return {-1.0f, 0.0f};
    if (4 * k == 3 * n)
        return {0.0f, -1.0f};
    const double a = 2.0 * std::numbers::pi * k / n;
    return {static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))};
}

} // namespace

Mesh makeQuad(int subdivisions) {
    checkRange("quad", "subdivisions", subdivisions, 1, MAX_SUBDIVISIONS);
    const int n = subdivisions;
    const auto side = static_cast<std::uint32_t>(n + 1);
    Mesh mesh;
    mesh.positions.reserve(static_cast<std::size_t>(side) * side);
    // Coordinates from integer steps so that the borders are exactly -1 and 1.
    auto coord = [n](int i) { return i == n ? 1.0f : -1.0f + 2.0f * static_cast<float>(i) / n; };
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            mesh.positions.emplace_back(coord(i), coord(j), 0.0f);
    mesh.indices.reserve(static_cast<std::size_t>(n) * n * 6);
    for (std::uint32_t j = 0; j < side - 1; ++j) {
        for (std::uint32_t i = 0; i < side - 1; ++i) {
            const std::uint32_t a = j * side + i;
            pushCell(mesh.indices, a, a + 1, a + side + 1, a + side);
        }
    }
    mesh.setMaterial(Material::defaults());
    return mesh;
}

Mesh makeCube() {
    struct Face {
        glm::vec3 n, u, v; // u x v = n, so (u, v) runs counter-clockwise seen from outside
    };
    static constexpr Face FACES[] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    static constexpr float S[4] = {-1, 1, 1, -1};
    static constexpr float T[4] = {-1, -1, 1, 1};
    Mesh mesh;
    for (const Face& f : FACES) {
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (int k = 0; k < 4; ++k)
            mesh.positions.push_back(f.n + S[k] * f.u + T[k] * f.v);
        // The diagonal runs from corner (-1,-1) to corner (1,1) of each face.
        pushCell(mesh.indices, base, base + 1, base + 2, base + 3);
    }
    mesh.setMaterial(Material::defaults());
    return mesh;
}

Mesh makeSphere(int slices, int stacks) {
    checkRange("sphere", "slices", slices, 3, MAX_SUBDIVISIONS);
    checkRange("sphere", "stacks", stacks, 2, MAX_SUBDIVISIONS);
    const auto cols = static_cast<std::uint32_t>(slices + 1); // the seam column is repeated
    Mesh mesh;
    mesh.positions.reserve(static_cast<std::size_t>(stacks + 1) * cols);
    for (int i = 0; i <= stacks; ++i) {
        // theta = pi i / stacks from the north pole: half a turn of 2 stacks.
        const auto [cosT, sinT] = turn(i, 2 * stacks);
        const float y = i == 0 ? 1.0f : (i == stacks ? -1.0f : cosT);
        const float r = (i == 0 || i == stacks) ? 0.0f : sinT;
        for (int j = 0; j <= slices; ++j) {
            const auto [cosP, sinP] = turn(j, slices);
            mesh.positions.emplace_back(r * cosP + 0.0f, y, -r * sinP + 0.0f);
        }
    }
    // Rows 0 and `stacks` are the poles, one copy per column: each pole cell has one triangle.
    mesh.indices.reserve(static_cast<std::size_t>(slices) * (stacks - 1) * 6);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(stacks); ++i) {
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
            const std::uint32_t a = i * cols + j; // (i, j): down the stacks, then along slices
            const std::uint32_t b = a + cols;
            const std::uint32_t c = b + 1;
            const std::uint32_t d = a + 1;
            if (i != 0)
                mesh.indices.insert(mesh.indices.end(), {a, b, d});
            if (i + 1 != static_cast<std::uint32_t>(stacks))
                mesh.indices.insert(mesh.indices.end(), {d, b, c});
        }
    }
    mesh.setMaterial(Material::defaults());
    return mesh;
}

Mesh makeIcosphere(int subdivisions) {
    checkRange("icosphere", "subdivisions", subdivisions, 0, MAX_ICOSPHERE_LEVEL);
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    Mesh mesh;
    for (glm::vec3 p :
         {glm::vec3(-1, t, 0), glm::vec3(1, t, 0), glm::vec3(-1, -t, 0), glm::vec3(1, -t, 0),
          glm::vec3(0, -1, t), glm::vec3(0, 1, t), glm::vec3(0, -1, -t), glm::vec3(0, 1, -t),
          glm::vec3(t, 0, -1), glm::vec3(t, 0, 1), glm::vec3(-t, 0, -1), glm::vec3(-t, 0, 1)})
        mesh.positions.push_back(glm::normalize(p));
    mesh.indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                    4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                    6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    for (int level = 0; level < subdivisions; ++level) {
        std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
        midpoints.reserve(mesh.indices.size() / 2);
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
            auto [it, inserted] =
                midpoints.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
            if (inserted)
                mesh.positions.push_back(glm::normalize(mesh.positions[a] + mesh.positions[b]));
            return it->second;
        };
        std::vector<std::uint32_t> next;
        next.reserve(mesh.indices.size() * 4);
        for (std::size_t f = 0; f < mesh.indices.size(); f += 3) {
            const std::uint32_t a = mesh.indices[f], b = mesh.indices[f + 1],
                                c = mesh.indices[f + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        mesh.indices = std::move(next);
    }
    mesh.setMaterial(Material::defaults());
    return mesh;
}

Mesh makeTorus(float major, float minor, int rings, int sides) {
    if (!(major > 0.0f) || !std::isfinite(major))
        throw ParseError("torus: the major radius must be a positive number");
    if (!(minor > 0.0f) || !(minor < major))
        throw ParseError("torus: the minor radius must be positive and less than the major "
                         "radius");
    checkRange("torus", "rings", rings, 3, MAX_SUBDIVISIONS);
    checkRange("torus", "sides", sides, 3, MAX_SUBDIVISIONS);
    const auto cols = static_cast<std::uint32_t>(sides + 1);
    Mesh mesh;
    mesh.positions.reserve(static_cast<std::size_t>(rings + 1) * cols);
    for (int i = 0; i <= rings; ++i) {
        const auto [cosU, sinU] = turn(i, rings); // around Y
        for (int j = 0; j <= sides; ++j) {
            const auto [cosV, sinV] = turn(j, sides); // around the tube
            const float r = major + minor * cosV;
            mesh.positions.emplace_back(r * cosU + 0.0f, minor * sinV + 0.0f, -r * sinU + 0.0f);
        }
    }
    mesh.indices.reserve(static_cast<std::size_t>(rings) * sides * 6);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(rings); ++i) {
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(sides); ++j) {
            const std::uint32_t a = i * cols + j; // (i, j): around Y, then around the tube
            pushCell(mesh.indices, a, a + cols, a + cols + 1, a + 1);
        }
    }
    mesh.setMaterial(Material::defaults());
    return mesh;
}

const std::vector<PrimitiveInfo>& primitives() {
    using S = PrimitiveShape;
    static const std::vector<PrimitiveInfo> table = {
        {Primitive::Quad,
         format(Primitive::Quad),
         {{"subdivisions", &S::subdivisions, 1, 1, 1024, 256}},
         {},
         [](const S& s) { return makeQuad(s.subdivisions); }},
        {Primitive::Cube, format(Primitive::Cube), {}, {}, [](const S&) { return makeCube(); }},
        {Primitive::Sphere,
         format(Primitive::Sphere),
         {{"slices", &S::slices, 32, 3, 2048, 256}, {"stacks", &S::stacks, 16, 2, 2048, 256}},
         {},
         [](const S& s) { return makeSphere(s.slices, s.stacks); }},
        {Primitive::Icosphere,
         format(Primitive::Icosphere),
         {{"subdivisions", &S::subdivisions, 2, 0, 8, 6}},
         {},
         [](const S& s) { return makeIcosphere(s.subdivisions); }},
        {Primitive::Torus,
         format(Primitive::Torus),
         {{"rings", &S::rings, 48, 3, 2048, 256}, {"sides", &S::sides, 24, 3, 2048, 256}},
         {{"major_radius", &S::majorRadius}, {"minor_radius", &S::minorRadius}},
         [](const S& s) { return makeTorus(s.majorRadius, s.minorRadius, s.rings, s.sides); }},
        {Primitive::Teapot,
         format(Primitive::Teapot),
         {{"tessellation", &S::tessellation, 8, 1, 128, 64}},
         {},
         [](const S& s) { return makeTeapot(s.tessellation); }},
    };
    return table;
}

const PrimitiveInfo& primitiveInfo(Primitive p) {
    return primitives().at(static_cast<std::size_t>(p));
}

std::optional<Primitive> findPrimitive(std::string_view name) {
    return parse<Primitive>(name);
}

std::string primitiveNames() {
    return joinedNames<Primitive>();
}

const PrimitiveParameter* findParameter(Primitive p, std::string_view name) {
    for (const PrimitiveParameter& q : primitiveInfo(p).parameters)
        if (q.name == name)
            return &q;
    return nullptr;
}

Mesh makePrimitive(Primitive p, const PrimitiveShape& shape) {
    return primitiveInfo(p).make(shape);
}

std::string parameterRanges(std::string_view name) {
    std::string text;
    for (const PrimitiveInfo& info : primitives())
        if (const PrimitiveParameter* p = findParameter(info.primitive, name)) {
            const bool vowel =
                std::string_view("aeiou").find(info.name[0]) != std::string_view::npos;
            text += std::string(text.empty() ? "" : " or ") + (vowel ? "an " : "a ") +
                    std::string(info.name) + " (" + std::to_string(p->min) + ".." +
                    std::to_string(p->max) + ")";
        }
    return text;
}

} // namespace llum
