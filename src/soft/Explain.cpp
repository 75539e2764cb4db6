#include "llum/soft/Explain.h"

#include "Pipeline.h"

#include "llum/core/Error.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace llum {

LightingExplanation explainLighting(const glm::vec3& P, const glm::vec3& N, const Material& m,
                                    const Scene& scene, const std::vector<EyeLight>& lights) {
    LightingExplanation e;
    e.position = P;
    e.normal = N;
    e.view = glm::normalize(-P);
    e.material = m;
    e.ambient = scene.ambient * m.ambient;
    e.total = e.ambient;
    for (const EyeLight& l : lights) {
        LightExplanation x;
        x.terms = lightTerms(P, N, m, l, scene.specular);
        const char* dot = scene.specular == SpecularModel::Blinn ? "N.H" : "R.v";
        if (x.terms.NdotL <= 0.0f)
            x.diffuseZero = "N.L <= 0: the light is behind the surface";
        if (x.terms.NdotL <= 0.0f)
            x.specularZero = "N.L <= 0: back-facing light";
        else if (m.shininess <= 0.0f)
            x.specularZero = "n = 0: no specular term";
        else if (x.terms.RdotV <= 0.0f)
            x.specularZero = std::string(dot) + " <= 0: the reflection points away from the eye";
        e.total += x.terms.diffuse + x.terms.specular;
        e.lights.push_back(x);
    }
    return e;
}

namespace {

PixelExplanation explainDrawn(const Scene& scene, int x, int y, const RenderOptions& options);

} // namespace

PixelExplanation explainPixel(const Scene& scene, int x, int y, const RenderOptions& options) {
    if (!litWithFaceNormals(scene))
        return explainDrawn(scene, x, y, options);
    // Flat with face normals: explained on the faceted meshes the renderers draw, each vertex
    // lit with its triangle's face normal; the vertex indices given are the mesh's own.
    PixelExplanation e = explainDrawn(facetedForDrawing(scene), x, y, options);
    e.faceNormal = true;
    if (e.hit) {
        const Mesh& m = scene.objects[e.object].mesh;
        for (int k = 0; k < 3; ++k)
            e.vertices[k] = m.indices[3 * std::size_t(e.triangle) + std::size_t(k)];
    }
    return e;
}

namespace {

PixelExplanation explainDrawn(const Scene& scene, int x, int y, const RenderOptions& options) {
    const int W = scene.image.width, H = scene.image.height;
    if (x < 0 || y < 0 || x >= W || y >= H)
        throw UsageError("pixel " + std::to_string(x) + "," + std::to_string(y) +
                         " is outside the " + std::to_string(W) + "x" + std::to_string(H) +
                         " image");
    PixelExplanation e;
    e.x = x;
    e.y = y;
    e.shading = scene.shading;
    const soft::Frame frame = soft::vertexStage(scene, options.threads > 0 ? options.threads : 1);
    const int glY = H - 1 - y;
    soft::SetupTriangle best;
    std::uint32_t bestDepth = soft::DEPTH_MAX;
    std::vector<soft::SetupTriangle> tris;
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        tris.clear();
        soft::assemble(scene, frame, o, 0, scene.objects[o].mesh.triangleCount(), tris);
        for (const soft::SetupTriangle& t : tris) {
            if (x < t.minX || x > t.maxX || glY < t.minY || glY > t.maxY)
                continue;
            const auto edges = soft::edgesAt(t, x, glY);
            if (!soft::covers(t, edges))
                continue;
            // The same depth test as the renderer: GL_LESS on 24 bits, in submission order.
            const std::uint32_t z = soft::depthAt(t, x, glY);
            e.fragments.push_back(
                {t.object, t.triangle, float(z) / float(soft::DEPTH_MAX), t.front});
            if (z < bestDepth) {
                bestDepth = z;
                best = t;
                e.hit = true;
            }
        }
    }
    if (!e.hit) {
        const glm::vec3 bg = scene.image.background;
        e.color = bg;
        e.rgba8 = {soft::toUnorm8(bg.r), soft::toUnorm8(bg.g), soft::toUnorm8(bg.b), 255};
        return e;
    }
    const soft::Weights w = soft::weightsAt(best, x, glY, options.interpolation);
    const Object& obj = scene.objects[best.object];
    const Mesh& m = obj.mesh;
    e.object = best.object;
    e.triangle = best.triangle;
    e.depth = w.depth;
    e.frontFacing = best.front;
    e.screenWeights = w.originalAffine;
    e.perspectiveWeights = w.original;
    e.clipped = best.bary[0] != glm::vec3(1, 0, 0) || best.bary[1] != glm::vec3(0, 1, 0) ||
                best.bary[2] != glm::vec3(0, 0, 1);
    e.provoking = soft::provokingCorner(scene);
    const std::vector<soft::VertexOut>& vs = frame.vertices[best.object];
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = m.indices[3 * std::size_t(best.triangle) + std::size_t(k)];
        e.vertices[k] = v;
        e.sca[k] = glm::vec3(obj.transform * glm::vec4(m.positions[v], 1.0f));
        e.sco[k] = vs[v].sco;
        const glm::vec4 c = vs[v].clip;
        e.vertexClipped[k] =
            !(c.w > 0.0f) || std::abs(c.x) > c.w || std::abs(c.y) > c.w || std::abs(c.z) > c.w;
        if (c.w > 0.0f)
            e.window[k] = {(c.x / c.w * 0.5f + 0.5f) * float(W),
                           float(H) - (c.y / c.w * 0.5f + 0.5f) * float(H),
                           c.z / c.w * 0.5f + 0.5f};
        e.vertexColors[k] = best.front ? vs[v].front : vs[v].back;
        if (scene.shading == Shading::Flat || scene.shading == Shading::Gouraud) {
            glm::vec3 N = glm::normalize(vs[v].normal);
            if (scene.twoSided && !best.front)
                N = -N;
            e.vertexLighting[k] =
                explainLighting(vs[v].sco, N, soft::vertexMaterial(m, v), scene, frame.lights);
        }
    }
    if (scene.shading == Shading::Phong) {
        const soft::PhongInputs in = soft::phongInputs(scene, frame, best, w.original);
        e.interpolatedNormal = in.normal;
        glm::vec3 N = glm::normalize(in.normal);
        if (scene.twoSided && !best.front)
            N = -N;
        e.fragment = explainLighting(in.position, N, in.material, scene, frame.lights);
    }
    e.color = soft::fragmentColor(scene, frame, best, w.original);
    e.rgba8 = {soft::toUnorm8(e.color.r), soft::toUnorm8(e.color.g), soft::toUnorm8(e.color.b),
               255};
    return e;
}

std::string fmt(const glm::vec3& v) {
    char b[96];
    std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
    return b;
}

std::string fmt(float f) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", f);
    return b;
}

// A vertex behind the eye has no window position; one outside the view volume has one, but
// the clipper cut it away: the text says so instead of showing a number to trust.
std::string windowText(const PixelExplanation& e, int k) {
    if (!e.vertexClipped[std::size_t(k)])
        return fmt(e.window[std::size_t(k)]);
    if (e.window[std::size_t(k)] == glm::vec3(0.0f))
        return "clipped (behind the eye, w <= 0: no window position)";
    return fmt(e.window[std::size_t(k)]) + " clipped (outside the view volume)";
}

std::string rgba(const glm::u8vec4& c) {
    char b[48];
    std::snprintf(b, sizeof b, "(%d, %d, %d, %d)", c.r, c.g, c.b, c.a);
    return b;
}

void lightingText(std::string& s, const LightingExplanation& l, const std::string& indent) {
    s += indent + "P (SCO) " + fmt(l.position) + "\n";
    s += indent + "N (SCO, unit) " + fmt(l.normal) + "\n";
    s += indent + "v = normalize(-P) " + fmt(l.view) + "\n";
    s += indent + "material: ka " + fmt(l.material.ambient) + " kd " + fmt(l.material.diffuse) +
         " ks " + fmt(l.material.specular) + " n " + fmt(l.material.shininess) + "\n";
    s += indent + "ambient Ia*ka (once) " + fmt(l.ambient) + "\n";
    for (std::size_t i = 0; i < l.lights.size(); ++i) {
        const LightExplanation& x = l.lights[i];
        const std::string n = std::to_string(i);
        s += indent + "light " + n + ": L " + fmt(x.terms.L) + " R " + fmt(x.terms.R) + " N.L " +
             fmt(x.terms.NdotL) + " R.v " + fmt(x.terms.RdotV);
        if (x.terms.attenuation != 1.0f)
            s += " attenuation " + fmt(x.terms.attenuation);
        s += "\n";
        s += indent + "  diffuse_" + n + " " + fmt(x.terms.diffuse) +
             (x.diffuseZero.empty() ? "" : "  (0: " + x.diffuseZero + ")") + "\n";
        s += indent + "  specular_" + n + " " + fmt(x.terms.specular) +
             (x.specularZero.empty() ? "" : "  (0: " + x.specularZero + ")") + "\n";
    }
    s += indent + "I = ambient + sum diffuse_i + sum specular_i = " + fmt(l.total) + "\n";
}

nlohmann::json vec(const glm::vec3& v) {
    return nlohmann::json::array({v.x, v.y, v.z});
}

nlohmann::json lightingJson(const LightingExplanation& l) {
    nlohmann::json j;
    j["P"] = vec(l.position);
    j["N"] = vec(l.normal);
    j["v"] = vec(l.view);
    j["material"] = {{"ka", vec(l.material.ambient)},
                     {"kd", vec(l.material.diffuse)},
                     {"ks", vec(l.material.specular)},
                     {"n", l.material.shininess}};
    j["ambient"] = vec(l.ambient);
    j["lights"] = nlohmann::json::array();
    for (const LightExplanation& x : l.lights) {
        nlohmann::json lj = {{"L", vec(x.terms.L)},
                             {"R", vec(x.terms.R)},
                             {"NdotL", x.terms.NdotL},
                             {"RdotV", x.terms.RdotV},
                             {"attenuation", x.terms.attenuation},
                             {"diffuse", vec(x.terms.diffuse)},
                             {"specular", vec(x.terms.specular)}};
        if (!x.diffuseZero.empty())
            lj["diffuse_zero"] = x.diffuseZero;
        if (!x.specularZero.empty())
            lj["specular_zero"] = x.specularZero;
        j["lights"].push_back(lj);
    }
    j["total"] = vec(l.total);
    return j;
}

} // namespace

std::string explanationText(const PixelExplanation& e, const Scene& scene) {
    std::string s = "pixel " + std::to_string(e.x) + "," + std::to_string(e.y) +
                    " (row 0 at the top), shading " + toString(e.shading) + "\n";
    if (!e.hit) {
        s += "no triangle covers the pixel centre: background " + fmt(e.color) + "\n";
    } else {
        s += "object " + std::to_string(e.object) + ", triangle " + std::to_string(e.triangle) +
             (e.frontFacing ? ", front face" : ", back face") + ", depth " + fmt(e.depth) + " (" +
             std::to_string(e.fragments.size()) +
             " fragment(s) reached the pixel; the first of the nearest won)\n";
        for (const PixelExplanation::Fragment& f : e.fragments)
            s += "  fragment: object " + std::to_string(f.object) + ", triangle " +
                 std::to_string(f.triangle) + ", depth " + fmt(f.depth) +
                 (f.front ? ", front" : ", back") + "\n";
        if (e.clipped)
            s += "the triangle was clipped; the weights refer to its original vertices\n";
        for (int k = 0; k < 3; ++k)
            s += "vertex " + std::to_string(k) + " (index " + std::to_string(e.vertices[k]) +
                 "): SCA " + fmt(e.sca[k]) + " SCO " + fmt(e.sco[k]) + " window " +
                 windowText(e, k) + "\n";
        s += "barycentric weights in window space " + fmt(e.screenWeights) + "\n";
        s += "perspective-corrected weights " + fmt(e.perspectiveWeights) + "\n";
        if (e.shading == Shading::Phong) {
            s += "interpolated N " + fmt(e.interpolatedNormal) + ", length " +
                 fmt(std::sqrt(glm::dot(e.interpolatedNormal, e.interpolatedNormal))) +
                 ", renormalised" + (scene.twoSided && !e.frontFacing ? " and flipped" : "") + "\n";
            lightingText(s, e.fragment, "  ");
        } else {
            for (int k = 0; k < 3; ++k) {
                s += "vertex " + std::to_string(k) + " colour " + fmt(e.vertexColors[k]);
                if (e.shading == Shading::Flat && k == e.provoking)
                    s += "  <- provoking vertex";
                s += "\n";
                if (e.shading != Shading::None)
                    lightingText(s, e.vertexLighting[k], "  ");
            }
            if (e.shading == Shading::Flat)
                s += "flat: the triangle takes vertex " + std::to_string(e.provoking) +
                     "'s colour" +
                     (e.faceNormal ? ", lit with the triangle's face normal (flat_normal face)"
                                   : ", lit with that vertex's own normal (flat_normal "
                                     "provoking)") +
                     "\n";
            else
                s += "interpolated: w0*c0 + w1*c1 + w2*c2 with the perspective-corrected "
                     "weights\n";
        }
        s += "colour before clamping " + fmt(e.color) + "\n";
    }
    s += "CPU pixel " + rgba(e.rgba8) + "\n";
    if (e.gpu)
        s += "GPU pixel " + rgba(*e.gpu) + "\n";
    return s;
}

std::string explanationJson(const PixelExplanation& e, const Scene& scene) {
    nlohmann::json j;
    j["pixel"] = {e.x, e.y};
    j["shading"] = toString(e.shading);
    j["hit"] = e.hit;
    if (e.hit) {
        j["object"] = e.object;
        j["triangle"] = e.triangle;
        j["front_facing"] = e.frontFacing;
        j["depth"] = e.depth;
        j["fragments"] = nlohmann::json::array();
        for (const PixelExplanation::Fragment& f : e.fragments)
            j["fragments"].push_back({{"object", f.object},
                                      {"triangle", f.triangle},
                                      {"depth", f.depth},
                                      {"front", f.front}});
        j["clipped"] = e.clipped;
        j["vertices"] = nlohmann::json::array();
        for (int k = 0; k < 3; ++k)
            j["vertices"].push_back({{"index", e.vertices[k]},
                                     {"sca", vec(e.sca[k])},
                                     {"sco", vec(e.sco[k])},
                                     {"window", vec(e.window[k])},
                                     {"clipped", e.vertexClipped[k]},
                                     {"color", vec(e.vertexColors[k])}});
        j["screen_weights"] = vec(e.screenWeights);
        j["perspective_weights"] = vec(e.perspectiveWeights);
        if (e.shading == Shading::Phong) {
            j["interpolated_normal"] = vec(e.interpolatedNormal);
            j["two_sided_flip"] = scene.twoSided && !e.frontFacing;
            j["fragment"] = lightingJson(e.fragment);
        } else if (e.shading != Shading::None) {
            for (int k = 0; k < 3; ++k)
                j["vertices"][k]["lighting"] = lightingJson(e.vertexLighting[k]);
            if (e.shading == Shading::Flat) {
                j["provoking"] = e.provoking;
                j["flat_normal"] = e.faceNormal ? "face" : "provoking";
            }
        }
    }
    j["color"] = vec(e.color);
    j["cpu"] = {e.rgba8.r, e.rgba8.g, e.rgba8.b, e.rgba8.a};
    if (e.gpu)
        j["gpu"] = {e.gpu->r, e.gpu->g, e.gpu->b, e.gpu->a};
    return j.dump(2);
}

} // namespace llum
