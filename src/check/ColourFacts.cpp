#include "ColourFacts.h"

#include "llum/core/Lighting.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>

namespace llum::check {

glm::vec3 ungatedSpecular(const LightTerms& t, const Material& m, const glm::vec3& colour) {
    if (m.shininess <= 0.0f)
        return glm::vec3(0.0f);
    return t.attenuation * colour * m.specular * std::pow(std::max(0.0f, t.RdotV), m.shininess);
}

std::vector<std::pair<std::string, glm::vec3>> colourMistakes(const LightingExplanation& e,
                                                              const Scene& scene) {
    glm::vec3 diffuse(0.0f), specular(0.0f), ungated(0.0f);
    for (std::size_t i = 0; i < e.lights.size(); ++i) {
        const LightTerms& t = e.lights[i].terms;
        diffuse += t.diffuse;
        specular += t.specular;
        ungated += t.NdotL > 0.0f || i >= scene.lights.size()
                       ? t.specular
                       : ungatedSpecular(t, e.material, scene.lights[i].color);
    }
    std::vector<std::pair<std::string, glm::vec3>> out = {
        {"no-specular", e.ambient + diffuse},
        {"no-ambient", diffuse + specular},
        {"no-diffuse", e.ambient + specular},
        {"ambient-without-ka", scene.ambient + diffuse + specular},
        {"ambient-diffuse-twice", 2.0f * (e.ambient + diffuse) + specular},
        {"specular-without-gate", e.ambient + diffuse + ungated},
    };
    if (e.lights.size() > 1)
        out.push_back(
            {"ambient-per-light", float(e.lights.size()) * e.ambient + diffuse + specular});
    return out;
}

namespace {

PixelTrace::ColourFacts factsOf(const LightingExplanation& e, const Scene& scene,
                                std::string geometry) {
    PixelTrace::ColourFacts f;
    f.geometry = std::move(geometry);
    f.colour = e.total;
    f.mistakes = colourMistakes(e, scene);
    if (!e.lights.empty() && !scene.lights.empty()) {
        const LightTerms& t = e.lights[0].terms;
        f.ifKs = t.attenuation * scene.lights[0].color * e.material.specular;
        if (t.NdotL > 0.0f) {
            f.rv = t.RdotV;
            f.specular = t.specular;
        }
    }
    return f;
}

} // namespace

std::vector<PixelTrace::ColourFacts> colourFacts(const LightingExplanation& e, const Scene& scene,
                                                 const glm::mat4& view, const Model& model) {
    std::vector<PixelTrace::ColourFacts> out{factsOf(e, scene, "")};
    const std::vector<EyeLight> eye = eyeLights(scene, view);
    const std::size_t lights = std::min({e.lights.size(), scene.lights.size(), eye.size()});
    const glm::vec3& P = e.position;
    // Each kind's choices: (id, the vector per light or the point's), "" for the reference's.
    using LChoice = std::pair<std::string, std::vector<glm::vec3>>;
    std::vector<LChoice> Ls(1);
    for (std::size_t i = 0; i < lights; ++i)
        Ls[0].second.push_back(e.lights[i].terms.L);
    auto addL = [&](const char* id, auto&& of) {
        LChoice c{id, {}};
        for (std::size_t i = 0; i < lights; ++i)
            c.second.push_back(of(scene.lights[i].position, glm::vec3(eye[i].position)));
        Ls.push_back(std::move(c));
    };
    addL("light-not-in-eye-space",
         [&](glm::vec3 sca, glm::vec3) { return glm::normalize(sca - P); });
    addL("light-as-direction", [](glm::vec3, glm::vec3 sco) { return glm::normalize(sco); });
    addL("light-as-direction", [](glm::vec3 sca, glm::vec3) { return glm::normalize(sca); });
    addL("light-w-zero",
         [&](glm::vec3 sca, glm::vec3) { return glm::normalize(glm::mat3(view) * sca - P); });
    addL("light-times-model", [&](glm::vec3 sca, glm::vec3) {
        return glm::normalize(glm::vec3(view * model.transform * glm::vec4(sca, 1.0f)) - P);
    });
    const std::vector<std::pair<std::string, glm::vec3>> Ns = {
        {"", e.normal},
        {"normal-not-transformed", glm::normalize(model.normal)},
        {"normal-matrix", glm::normalize(glm::mat3(view * model.transform) * model.normal)}};
    const std::vector<std::pair<std::string, glm::vec3>> Vs = {
        {"", e.view},
        {"view-wrong-sign", glm::normalize(P)},
        {"view-from-model-vertex", glm::normalize(-model.position)}};
    for (const LChoice& l : Ls)
        for (const auto& n : Ns)
            for (const auto& v : Vs)
                for (int wrongR = 0; wrongR < 2; ++wrongR) {
                    std::vector<std::string> ids;
                    for (const std::string* id : {&l.first, &n.first, &v.first})
                        if (!id->empty())
                            ids.push_back(*id);
                    if (wrongR)
                        ids.push_back("reflect-wrong-sign");
                    if (ids.empty())
                        continue;
                    std::sort(ids.begin(), ids.end());
                    std::string key;
                    for (const std::string& id : ids)
                        key += (key.empty() ? "" : "+") + id;
                    LightingExplanation g = e;
                    g.total = e.ambient;
                    bool finite = true;
                    for (std::size_t i = 0; i < lights; ++i) {
                        LightTerms& t = g.lights[i].terms;
                        const glm::vec3 L = l.second[i], N = n.second;
                        t.L = L;
                        t.NdotL = glm::dot(N, L);
                        t.R = wrongR ? glm::reflect(L, N) : glm::reflect(-L, N);
                        t.RdotV = glm::dot(t.R, v.second);
                        const glm::vec3 c = t.attenuation * scene.lights[i].color;
                        t.diffuse = c * e.material.diffuse * std::max(0.0f, t.NdotL);
                        t.specular =
                            t.NdotL > 0.0f && e.material.shininess > 0.0f
                                ? c * e.material.specular *
                                      std::pow(std::max(0.0f, t.RdotV), e.material.shininess)
                                : glm::vec3(0.0f);
                        finite = finite && std::isfinite(t.NdotL) && std::isfinite(t.RdotV);
                        g.total += t.diffuse + t.specular;
                    }
                    for (std::size_t i = lights; i < g.lights.size(); ++i)
                        g.total += g.lights[i].terms.diffuse + g.lights[i].terms.specular;
                    if (finite)
                        out.push_back(factsOf(g, scene, key));
                }
    return out;
}

} // namespace llum::check
