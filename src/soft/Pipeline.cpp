#include "Pipeline.h"

#include "llum/core/Error.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <thread>

namespace llum::soft {

Material vertexMaterial(const Mesh& mesh, std::uint32_t v) {
    return Material{mesh.ambient[v], mesh.diffuse[v], mesh.specular[v], mesh.shininess[v]};
}

namespace {

// Runs fn(begin, end) over [0, n) split into `threads` contiguous parts.
template <class F> void parallelFor(std::size_t n, int threads, F&& fn) {
    const std::size_t parts =
        std::min<std::size_t>(std::size_t(std::max(threads, 1)), n / 4096 + 1);
    if (parts <= 1) {
        fn(std::size_t(0), n);
        return;
    }
    std::vector<std::thread> pool;
    for (std::size_t p = 1; p < parts; ++p)
        pool.emplace_back([&, p] { fn(n * p / parts, n * (p + 1) / parts); });
    fn(0, n / parts);
    for (std::thread& t : pool)
        t.join();
}

} // namespace

Frame vertexStage(const Scene& scene, int threads) {
    Frame f;
    const ImageSettings& img = scene.image;
    f.view = scene.camera.view();
    f.proj = scene.camera.proj(float(img.width) / float(img.height));
    f.lights = eyeLights(scene, f.view);
    if (f.lights.size() > std::size_t(MAX_LIGHTS))
        f.lights.resize(MAX_LIGHTS);
    for (EyeLight& l : f.lights)
        if (l.position.w == 0.0f)
            l.attenuation =
                glm::vec3(1, 0, 0); // as GlRenderer: directional lights are not attenuated
    const bool lit = scene.shading == Shading::Flat || scene.shading == Shading::Gouraud;
    f.vertices.resize(scene.objects.size());
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const Object& obj = scene.objects[o];
        const Mesh& m = obj.mesh;
        if (m.normals.size() != m.vertexCount() || m.diffuse.size() != m.vertexCount())
            throw Error("SoftRenderer::render(): an object's mesh has no normals or materials");
        const glm::mat4 modelView = f.view * obj.transform;
        const glm::mat3 nm = shaderNormalMatrix(f.view, obj.transform);
        f.normalMatrices.push_back(nm);
        std::vector<VertexOut>& out = f.vertices[o];
        out.resize(m.vertexCount());
        parallelFor(m.vertexCount(), threads, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                VertexOut& v = out[i];
                const glm::vec4 sco = modelView * glm::vec4(m.positions[i], 1.0f);
                v.clip = f.proj * sco;
                v.sco = glm::vec3(sco);
                v.normal = nm * m.normals[i];
                if (lit) {
                    const glm::vec3 N = glm::normalize(v.normal);
                    const Material mat = vertexMaterial(m, std::uint32_t(i));
                    v.front = shade(v.sco, N, mat, scene.ambient, f.lights, scene.specular);
                    v.back = scene.twoSided
                                 ? shade(v.sco, -N, mat, scene.ambient, f.lights, scene.specular)
                                 : v.front;
                } else {
                    v.front = v.back = m.diffuse[i];
                }
            }
        });
    }
    return f;
}

float guardBand(int width, int height) {
    return float(1 << 21) / float(std::max(width, height));
}

namespace {

// Sutherland-Hodgman against the plane d(v) >= 0, d linear in clip space.
template <class D> void clipAgainst(ClipPolygon& poly, D&& dist) {
    ClipPolygon out;
    for (int i = 0; i < poly.count; ++i) {
        const ClipVertex& a = poly.v[i];
        const ClipVertex& b = poly.v[(i + 1) % poly.count];
        const float da = dist(a.clip), db = dist(b.clip);
        if (da >= 0.0f)
            out.v[out.count++] = a;
        if ((da >= 0.0f) != (db >= 0.0f)) {
            const float t = da / (da - db);
            out.v[out.count++] = {a.clip + t * (b.clip - a.clip), a.bary + t * (b.bary - a.bary)};
        }
    }
    poly = out;
}

} // namespace

ClipPolygon clipTriangle(const std::array<glm::vec4, 3>& clip, float guard) {
    ClipPolygon poly;
    poly.count = 3;
    const glm::vec3 corners[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    unsigned outside = 0; // bit per plane: some vertex is outside it
    for (int i = 0; i < 3; ++i) {
        poly.v[i] = {clip[i], corners[i]};
        const glm::vec4& c = clip[i];
        outside |= (c.z < -c.w ? 1u : 0u) | (c.z > c.w ? 2u : 0u) | (c.x < -guard * c.w ? 4u : 0u) |
                   (c.x > guard * c.w ? 8u : 0u) | (c.y < -guard * c.w ? 16u : 0u) |
                   (c.y > guard * c.w ? 32u : 0u);
    }
    if (outside == 0)
        return poly;
    if (outside & 1u)
        clipAgainst(poly, [](const glm::vec4& c) { return c.z + c.w; });
    if (outside & 2u)
        clipAgainst(poly, [](const glm::vec4& c) { return c.w - c.z; });
    // The guard band is only reached by a vertex far outside the view or behind the eye.
    if (outside & 60u) {
        clipAgainst(poly, [guard](const glm::vec4& c) { return c.x + guard * c.w; });
        clipAgainst(poly, [guard](const glm::vec4& c) { return guard * c.w - c.x; });
        clipAgainst(poly, [guard](const glm::vec4& c) { return c.y + guard * c.w; });
        clipAgainst(poly, [guard](const glm::vec4& c) { return guard * c.w - c.y; });
    }
    return poly.count >= 3 ? poly : ClipPolygon{};
}

namespace {

bool setupPlanes(SetupTriangle& t, double area2) {
    if (area2 == 0.0)
        return false;
    t.za = t.zb = t.zc = 0.0;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        const glm::dvec2 pj(t.window[j]), pk(t.window[k]);
        // E(x, y) = (pk.x - pj.x)(y - pj.y) - (pk.y - pj.y)(x - pj.x)
        t.la[i] = -(pk.y - pj.y) / area2;
        t.lb[i] = (pk.x - pj.x) / area2;
        t.lc[i] = ((pk.y - pj.y) * pj.x - (pk.x - pj.x) * pj.y) / area2;
        t.za += t.la[i] * t.z[i];
        t.zb += t.lb[i] * t.z[i];
        t.zc += t.lc[i] * t.z[i];
    }
    return true;
}

} // namespace

bool setupTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int width,
                   int height, SetupTriangle& t) {
    const ClipVertex* v[3] = {&a, &b, &c};
    for (int i = 0; i < 3; ++i) {
        const glm::vec4& p = v[i]->clip;
        if (!(p.w > 0.0f))
            return false;
        // Perspective division, then the viewport transform, in the operation order of Mesa's
        // draw module (x * (1/w) * scale + translate), so the float roundings are the same.
        const float iw = 1.0f / p.w;
        const float sx = 0.5f * float(width), sy = 0.5f * float(height);
        const float x = p.x * iw * sx + sx;
        const float y = p.y * iw * sy + sy;
        t.window[i] = {x, y};
        t.z[i] = p.z * iw * 0.5f + 0.5f;
        t.invW[i] = iw;
        t.bary[i] = v[i]->bary;
        // Pixel centres at +0.5: move the vertices by -0.5 so that centres are the integers,
        // then snap to 1/256 pixel (llvmpipe's subpixel_snap, round to nearest).
        t.fx[i] = std::llrint(double(x - 0.5f) * double(FIXED_ONE));
        t.fy[i] = std::llrint(double(y - 0.5f) * double(FIXED_ONE));
    }
    const std::int64_t area =
        (t.fx[1] - t.fx[0]) * (t.fy[2] - t.fy[0]) - (t.fx[2] - t.fx[0]) * (t.fy[1] - t.fy[0]);
    if (area == 0)
        return false;
    t.front = area > 0; // counter-clockwise in window space (y up): GL_CCW is the front
    const std::int64_t s = area > 0 ? 1 : -1;
    t.area = area * s;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        t.dx[i] = -(t.fy[k] - t.fy[j]) * s;
        t.dy[i] = (t.fx[k] - t.fx[j]) * s;
        t.ex[i] = t.fx[j];
        t.ey[i] = t.fy[j];
        // Top-left rule in the rasteriser's own rows (GL rows: the "top" is y's low side):
        // a pixel centre exactly on an edge belongs to the triangle on the edge's left or
        // top side only, so two triangles sharing an edge never both draw it.
        const bool topLeft = t.dx[i] > 0 || (t.dx[i] == 0 && t.dy[i] > 0);
        t.bias[i] = topLeft ? 0 : 1;
    }
    auto ceilDiv = [](std::int64_t p) { // smallest pixel whose centre is >= p / 256
        return int((p + FIXED_ONE - 1) >> SUBPIXEL_BITS);
    };
    auto floorDiv = [](std::int64_t p) { return int(p >> SUBPIXEL_BITS); };
    const auto [x0, x1] = std::minmax({t.fx[0], t.fx[1], t.fx[2]});
    const auto [y0, y1] = std::minmax({t.fy[0], t.fy[1], t.fy[2]});
    t.minX = std::max(0, ceilDiv(x0));
    t.maxX = std::min(width - 1, floorDiv(x1));
    t.minY = std::max(0, ceilDiv(y0));
    t.maxY = std::min(height - 1, floorDiv(y1));
    if (t.minX > t.maxX || t.minY > t.maxY)
        return false;
    // Barycentric planes from the float positions: lambda_i is the edge function of the edge
    // opposite vertex i over twice the area.
    const double fa =
        (double(t.window[1].x) - t.window[0].x) * (double(t.window[2].y) - t.window[0].y) -
        (double(t.window[2].x) - t.window[0].x) * (double(t.window[1].y) - t.window[0].y);
    if (fa == 0.0) {
        // Degenerate before snapping but not after: fall back on the snapped positions.
        for (int i = 0; i < 3; ++i) {
            t.window[i] = {float(double(t.fx[i]) / FIXED_ONE + 0.5),
                           float(double(t.fy[i]) / FIXED_ONE + 0.5)};
        }
        return setupPlanes(
            t,
            (double(t.window[1].x) - t.window[0].x) * (double(t.window[2].y) - t.window[0].y) -
                (double(t.window[2].x) - t.window[0].x) * (double(t.window[1].y) - t.window[0].y));
    }
    return setupPlanes(t, fa);
}

Weights weightsAt(const SetupTriangle& t, int x, int y, Interpolation interpolation) {
    Weights w;
    const double X = x + 0.5, Y = y + 0.5;
    for (int i = 0; i < 3; ++i)
        w.screen[i] = float(t.la[i] * X + t.lb[i] * Y + t.lc[i]);
    w.depth = float(t.za * X + t.zb * Y + t.zc);
    if (interpolation == Interpolation::PerspectiveCorrect) {
        // Interpolate a/w and 1/w linearly in window space, then divide (the lecture's
        // C_a, C_b, C_s are this with every w = 1).
        const glm::vec3 q(w.screen[0] * t.invW[0], w.screen[1] * t.invW[1],
                          w.screen[2] * t.invW[2]);
        w.perspective = q / (q[0] + q[1] + q[2]);
    } else {
        w.perspective = w.screen;
    }
    w.original =
        w.perspective[0] * t.bary[0] + w.perspective[1] * t.bary[1] + w.perspective[2] * t.bary[2];
    w.originalAffine = w.screen[0] * t.bary[0] + w.screen[1] * t.bary[1] + w.screen[2] * t.bary[2];
    return w;
}

void assemble(const Scene& scene, const Frame& frame, std::size_t object, std::size_t first,
              std::size_t last, std::vector<SetupTriangle>& out) {
    const Mesh& m = scene.objects[object].mesh;
    const std::vector<VertexOut>& vs = frame.vertices[object];
    const int W = scene.image.width, H = scene.image.height;
    const float guard = guardBand(W, H);
    SetupTriangle t;
    t.object = std::uint32_t(object);
    for (std::size_t tri = first; tri < last; ++tri) {
        const std::uint32_t* idx = &m.indices[3 * tri];
        const std::array<glm::vec4, 3> clip = {vs[idx[0]].clip, vs[idx[1]].clip, vs[idx[2]].clip};
        t.triangle = std::uint32_t(tri);
        const ClipPolygon poly = clipTriangle(clip, guard);
        // A clipped polygon is drawn as a fan from its first vertex, as the GPU's clipper does.
        for (int k = 1; k + 1 < poly.count; ++k)
            if (setupTriangle(poly.v[0], poly.v[k], poly.v[k + 1], W, H, t) &&
                (t.front || !scene.cullBackFaces)) // culled as the GPU: by window-space area
                out.push_back(t);
    }
}

PhongInputs phongInputs(const Scene& scene, const Frame& frame, const SetupTriangle& t,
                        const glm::vec3& w) {
    const Mesh& m = scene.objects[t.object].mesh;
    const std::vector<VertexOut>& vs = frame.vertices[t.object];
    const std::uint32_t* idx = &m.indices[3 * std::size_t(t.triangle)];
    PhongInputs in{glm::vec3(0.0f), glm::vec3(0.0f),
                   Material{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f), 0.0f}};
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = idx[k];
        in.normal += w[k] * vs[v].normal;
        in.position += w[k] * vs[v].sco;
        in.material.ambient += w[k] * m.ambient[v];
        in.material.diffuse += w[k] * m.diffuse[v];
        in.material.specular += w[k] * m.specular[v];
        in.material.shininess += w[k] * m.shininess[v];
    }
    return in;
}

int provokingCorner(const Scene& scene) {
    return scene.provokingVertex == ProvokingVertex::Last ? 2 : 0;
}

glm::vec3 fragmentColor(const Scene& scene, const Frame& frame, const SetupTriangle& t,
                        const glm::vec3& w) {
    if (scene.shading == Shading::Phong) {
        const PhongInputs in = phongInputs(scene, frame, t, w);
        glm::vec3 N = glm::normalize(in.normal); // interpolation shortens it
        if (scene.twoSided && !t.front)
            N = -N;
        return shade(in.position, N, in.material, scene.ambient, frame.lights, scene.specular);
    }
    const Mesh& m = scene.objects[t.object].mesh;
    const std::vector<VertexOut>& vs = frame.vertices[t.object];
    const std::uint32_t* idx = &m.indices[3 * std::size_t(t.triangle)];
    auto colour = [&](int k) { return t.front ? vs[idx[k]].front : vs[idx[k]].back; };
    if (scene.shading == Shading::Flat)
        return colour(provokingCorner(scene));
    return w[0] * colour(0) + w[1] * colour(1) + w[2] * colour(2);
}

std::uint8_t toUnorm8(float c) {
    return std::uint8_t(std::lround(255.0f * std::clamp(c, 0.0f, 1.0f)));
}

} // namespace llum::soft
