// llum check reads the program: the stage from the data flow, and the mistakes from the
// traced values at a few pixels of a probe chosen so that the usual mistakes give values
// unlike the reference's (a rotated, squashed sphere under an orbited camera and a tinted
// light off to one side). A value that equals a known mistake's quantity and none of the
// reference's names that mistake at its line; the final colour equal to the reference's
// without one term names that term missing.
#include "CheckInternal.h"
#include "Uninitialised.h"

#include "llum/check/Trace.h"
#include "llum/core/Error.h"
#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"
#include "llum/soft/Explain.h"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

namespace llum::check {

namespace {

// The trace probe: where SCA is not SCO, TG is not a rotation, the light is not at the eye.
Scene traceProbe() {
    Scene s;
    s.image.width = s.image.height = 64;
    s.camera.eye = {1.2f, 0.8f, 2.6f};
    s.ambient = {0.2f, 0.2f, 0.25f};
    Light l;
    l.position = {2.0f, 2.5f, 1.5f};
    l.color = {1.0f, 0.85f, 0.6f};
    s.lights = {l};
    Object o;
    o.mesh = makeSphere(32, 16);
    computeVertexNormals(o.mesh, Weighting::Uniform);
    o.mesh.setMaterial(Material{{0.2f, 0.15f, 0.1f}, {0.8f, 0.35f, 0.2f}, glm::vec3(0.7f), 20.0f});
    o.transform = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0, 1, 0)) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(1.3f, 0.8f, 1.0f));
    s.objects.push_back(o);
    return s;
}

// The pixels traced: the three with the most specular light and six spread over the lit
// side, by llum's own pipeline.
std::vector<std::pair<int, int>> tracePixels(const Scene& s) {
    struct Candidate {
        int x, y;
        float specular, diffuse;
    };
    std::vector<Candidate> c;
    for (int y = 4; y < s.image.height; y += 5)
        for (int x = 4; x < s.image.width; x += 5) {
            const PixelExplanation e = explainPixel(s, x, y);
            if (!e.hit || e.fragment.lights.empty())
                continue;
            const LightTerms& t = e.fragment.lights[0].terms;
            c.push_back({x, y, t.specular.r, t.diffuse.r});
        }
    std::vector<std::pair<int, int>> out;
    std::sort(c.begin(), c.end(), [](auto& a, auto& b) { return a.specular > b.specular; });
    for (std::size_t i = 0; i < c.size() && out.size() < 3; ++i)
        out.push_back({c[i].x, c[i].y});
    std::vector<Candidate> lit;
    for (std::size_t i = 3; i < c.size(); ++i)
        if (c[i].diffuse > 0.05f)
            lit.push_back(c[i]);
    for (std::size_t k = 0; k < 6 && !lit.empty(); ++k)
        out.push_back({lit[k * lit.size() / 6].x, lit[k * lit.size() / 6].y});
    return out;
}

// The light behind the sphere, seen from the camera: where N.L <= 0 near the rim, R.v is
// close to 1, so a specular term without its N.L > 0 gate shows (a low shininess widens it).
Scene behindProbe() {
    Scene s = traceProbe();
    s.lights[0].position = {-1.0f, 1.4f, -2.4f};
    for (Object& o : s.objects)
        o.mesh.setMaterial(
            Material{{0.2f, 0.15f, 0.1f}, {0.8f, 0.35f, 0.2f}, glm::vec3(0.7f), 4.0f});
    return s;
}

// The pixels where the light is behind the surface and the ungated specular term is bright.
std::vector<std::pair<int, int>> gatePixels(const Scene& s) {
    std::vector<std::pair<float, std::pair<int, int>>> c;
    for (int y = 2; y < s.image.height; y += 4) // explainPixel runs the vertex stage: few
        for (int x = 2; x < s.image.width; x += 4) {
            const PixelExplanation e = explainPixel(s, x, y);
            if (!e.hit || e.fragment.lights.empty())
                continue;
            const LightTerms& t = e.fragment.lights[0].terms;
            if (t.NdotL > -0.02f)
                continue;
            const float shine = std::pow(std::max(0.0f, t.RdotV), e.fragment.material.shininess);
            if (shine > 0.2f)
                c.push_back({shine, {x, y}});
        }
    std::sort(c.begin(), c.end(), [](auto& a, auto& b) { return a.first > b.first; });
    std::vector<std::pair<int, int>> out;
    for (std::size_t k = 0; k < 3 && k < c.size(); ++k)
        out.push_back(c[k * c.size() / 3].second);
    return out;
}

// Two lights, for a program whose lights are an array: what is added once per light shows.
Scene twoLightProbe() {
    Scene s = traceProbe();
    Light second;
    second.position = {-2.0f, 0.5f, 2.5f};
    second.color = {0.35f, 0.45f, 0.7f};
    s.lights.push_back(second);
    return s;
}

// The exponent of R.v a traced value was raised to (per component), from the reference's R.v
// at its pixel.
bool exponentOf(const std::vector<float>& value, float rv, const glm::vec3& ifKs, glm::vec3& k) {
    if (!(rv > 0.05f && rv < 0.9995f) || (value.size() != 1 && value.size() < 3))
        return false;
    // A scalar is pow(R.v, k); a colour is If ks pow(R.v, k).
    for (bool divided : {value.size() > 1}) {
        bool ok = true;
        for (int c = 0; c < 3 && ok; ++c) {
            double x = value[value.size() == 1 ? 0 : std::size_t(c)];
            if (divided)
                x /= double(ifKs[c]);
            ok = x > 1e-6 && x < 1.0 - 1e-6;
            if (ok)
                k[c] = float(std::log(x) / std::log(double(rv)));
        }
        if (ok)
            return true;
    }
    return false;
}

const char* mistakeText(const std::string& id) {
    static const std::map<std::string, const char*> texts = {
        {"light-not-in-eye-space", "the light's position is in SCA here: the reference's L uses "
                                   "view * posFocus (SCO)"},
        {"light-already-in-eye-space", "the light is given in SCO (at the camera) and multiplied "
                                       "by view again: the reference's L uses it as given"},
        {"light-as-direction", "the light's position is used as L: L must go from the point to "
                               "the light (posFocus - P, normalised)"},
        {"light-w-zero", "the light is transformed with w = 0 (a direction): view * vec4(posFocus, "
                         "1.0) moves it"},
        {"light-times-model", "the light is multiplied by TG: TG moves the object, not the light"},
        {"reflect-wrong-sign", "R = reflect(L, N): reflect takes the incoming direction, -L"},
        {"normal-not-transformed", "the normal is used in model space: it needs the "
                                   "NormalMatrix, inverse(transpose(mat3(view * TG)))"},
        {"normal-matrix", "the normal is multiplied by mat3(view * TG): with a non-uniform "
                          "scale it needs inverse(transpose(mat3(view * TG)))"},
        {"view-from-model-vertex", "v comes from the vertex in model space: it needs the vertex "
                                   "in SCO, view * TG * vertex"},
        {"view-wrong-sign", "v points away from the eye: v = normalize(-P) in SCO"},
        {"no-specular", "the colour has no specular term: Σ If ks (R·v)^n is missing"},
        {"no-ambient", "the colour has no ambient term: Ia ka is missing"},
        {"no-diffuse", "the colour has no diffuse term: Σ If kd (N·L) is missing"},
        {"ambient-without-ka", "the ambient term is Ia alone: it is Ia ka"},
        {"ambient-per-light", "the ambient term is added once per light: Ia ka once"},
        {"normal-not-renormalized", "the interpolated normal is not normalised again in the "
                                    "fragment shader: between the vertices it is shorter than 1"},
        {"specular-without-gate", "the specular term is not gated by N.L > 0: a highlight "
                                  "shows where the light is behind the surface"},
        {"ambient-diffuse-twice", "ambient and diffuse are summed twice: Ia ka + Σ If kd (N·L) "
                                  "once each"},
    };
    const auto it = texts.find(id);
    return it == texts.end() ? "" : it->second;
}

std::uint8_t byte(float v) {
    return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}
bool sameBytes(const glm::vec3& a, const glm::vec3& b, int tolerance) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(byte(a[c])) - int(byte(b[c]))) > tolerance)
            return false;
    return true;
}

struct Evidence {
    int flagged = 0, correct = 0;
    std::string file, text, statement;
    int line = 0;
};

// A mistake of L, N, v or R: the colour's terms are computed from it.
bool isGeometryMistake(const std::string& id) {
    static const char* ids[] = {
        "light-not-in-eye-space",     "light-as-direction",     "light-w-zero",
        "light-times-model",          "normal-not-transformed", "normal-matrix",
        "light-already-in-eye-space", "view-wrong-sign",        "view-from-model-vertex",
        "reflect-wrong-sign"};
    return std::find(std::begin(ids), std::end(ids), id) != std::end(ids);
}

// The colour and its mistakes' colours under the mistakes of L, N, v, R `geometry` (one of
// `facts`; of two, as light-as-direction in SCO and in SCA, the one that explains `traced`).
bool underGeometry(const glm::vec3& traced, const std::string& geometry,
                   const std::vector<PixelTrace::ColourFacts>& facts, glm::vec3& reference,
                   std::vector<std::pair<std::string, glm::vec3>>& mistakes, float& rv,
                   glm::vec3& specular, glm::vec3& ifKs, bool withExponent) {
    const PixelTrace::ColourFacts* best = nullptr;
    for (const PixelTrace::ColourFacts& f : facts) {
        if (f.geometry != geometry)
            continue;
        bool explains = sameBytes(traced, f.colour, 2);
        for (const auto& m : f.mistakes)
            explains = explains || sameBytes(traced, m.second, 2);
        if (!best || explains)
            best = &f;
        if (explains)
            break;
    }
    if (!best)
        return false;
    reference = best->colour;
    mistakes = best->mistakes;
    rv = withExponent ? best->rv : -1.0f;
    specular = best->specular;
    ifKs = best->ifKs;
    return true;
}

// The ambient term as many times as the statement reading Ia ran (where the colours have no
// ambient-per-light of their own: one light drawn): the term is the reference's colour less
// its colour without ambient.
void addAmbientRepeats(std::vector<std::pair<std::string, glm::vec3>>& mistakes,
                       const glm::vec3& reference, int times) {
    if (times < 2)
        return;
    glm::vec3 ambient(0.0f);
    bool found = false;
    for (const auto& [id, colour] : mistakes) {
        if (id == "ambient-per-light")
            return;
        if (id == "no-ambient") {
            ambient = reference - colour;
            found = true;
        }
    }
    if (found)
        mistakes.push_back({"ambient-per-light", reference + float(times - 1) * ambient});
}

// The trace probe with what the program fixes itself: its light, its colour, its ambient.
Scene withFixed(Scene s, const TraceFixed& fixed) {
    if (fixed.light)
        s.lights[0].position =
            fixed.world
                ? fixed.position
                : glm::vec3(glm::inverse(s.camera.view()) * glm::vec4(fixed.position, 1.0f));
    if (fixed.colour)
        s.lights[0].color = fixed.color;
    if (fixed.ambient)
        s.ambient = fixed.ambientValue;
    return s;
}

ProgramReading judge(Tracer& tracer, const ShaderPair& pair, const Interface& roles,
                     const TraceFixed& fixed) {
    ProgramReading out;
    const Scene scene = withFixed(traceProbe(), fixed);
    std::map<std::pair<std::string, std::pair<std::string, int>>, Evidence> byLine;
    std::map<std::string, Evidence> byColour;
    int fragmentDots = 0;
    // The terms of the colour need the light's colour llum sets (an unused ambient light is
    // what no-ambient is about).
    const bool coloursKnown = roles.find("If") != nullptr || fixed.colour;
    // The pixels traced: the main probe's; where the light is behind the surface (the gate);
    // and, for a program with several lights, two lights at once.
    struct Site {
        const Scene* scene;
        int x, y;
    };
    std::vector<Site> sites;
    for (const auto& p : tracePixels(scene))
        sites.push_back({&scene, p.first, p.second});
    // A light the program fixes cannot be moved behind the sphere: for one fixed in the
    // scene the camera goes to the other side instead; a camera light is never behind.
    Scene behind = withFixed(behindProbe(), fixed);
    if (fixed.light && fixed.world) {
        const float d = glm::length(behind.camera.eye);
        const glm::vec3 away = -glm::normalize(fixed.position);
        behind.camera.eye = d * glm::normalize(away + glm::vec3(0.0f, 0.74f, 0.0f));
    }
    const std::vector<std::pair<int, int>> gate =
        fixed.light && !fixed.world ? std::vector<std::pair<int, int>>{} : gatePixels(behind);
    for (const auto& p : gate)
        sites.push_back({&behind, p.first, p.second});
    if (gate.size() < 2)
        out.unchecked.push_back("specular-without-gate");
    const Scene two = withFixed(twoLightProbe(), fixed);
    if (roles.lightSlots() > 1 && !fixed.light)
        for (const auto& p : tracePixels(two))
            if (sites.size() < 18)
                sites.push_back({&two, p.first, p.second});
    // The exponent each statement that calls pow raised R.v to, per pixel (main probe).
    // Each sample: the value traced, and the point's colour facts (R.v under each set of
    // mistakes of L, N, v, R), judged once those mistakes are known.
    using Facts = std::vector<PixelTrace::ColourFacts>;
    struct Exponent {
        std::string file, statement;
        int line = 0;
        std::vector<std::pair<std::vector<float>, Facts>> samples;
        std::vector<glm::vec3> k;
    };
    std::map<std::pair<std::string, int>, Exponent> exponents;
    // The statements that read the ambient light and ran more than once at a pixel.
    std::map<int, int> ambientRepeats;
    const RoleBinding* iaRole = roles.find("Ia");
    // Each pixel's colour whose bytes are not the reference's, with the mistakes' colours.
    struct Colour {
        glm::vec3 traced, reference;
        std::vector<std::pair<std::string, glm::vec3>> mistakes;
        float rv; ///< the reference's R.v on the main probe's lit side (else -1)
        glm::vec3 ifKs, specular{0.0f};
        std::vector<std::pair<int, glm::vec3>> steps; ///< per vertex: each value it took
        Facts facts;                                  ///< under the mistakes of L, N, v, R
        bool main = false;                            ///< on the main probe
        int ambientTimes = 0; ///< the most times a statement reading Ia ran at this pixel
    };
    std::map<std::string, int> firstLine; ///< per vertex: where the mistake's colour appears
    std::vector<Colour> colours, vertexColours;
    // The vertex stage's output the fragment's colour is passed on from (a per-vertex stage),
    // and the statement that last writes it.
    int vertexColour = -1, vertexColourLine = 0;
    {
        const glsl::StageReading& vs = tracer.vertexReading();
        const glsl::StageReading& fr = tracer.fragmentReading();
        int fout = -1;
        for (std::size_t v = 0; v < fr.variables.size(); ++v)
            if (fr.variables[v].storage == glsl::Storage::Out)
                fout = int(v);
        if (vs.read && fr.read && fout >= 0)
            for (int d : fr.dependencies(fout)) {
                const glsl::Variable& in = fr.variables[std::size_t(d)];
                if (in.storage != glsl::Storage::In || in.type.rows < 3)
                    continue;
                const int o = vs.variable(in.name, glsl::Storage::Out);
                if (o < 0)
                    continue;
                const auto b = vs.builtinsTowards(o);
                if (std::find(b.begin(), b.end(), "dot") == b.end())
                    continue;
                vertexColour = o;
                for (const glsl::Statement& st : vs.statements)
                    if (std::find(st.writes.begin(), st.writes.end(), o) != st.writes.end())
                        vertexColourLine = st.line;
            }
    }
    for (const Site& site : sites) {
        const int x = site.x, y = site.y;
        const PixelTrace t = tracer.trace(*site.scene, x, y);
        if (!t.covered)
            continue;
        ++out.pixels;
        if (!t.matches)
            out.notes.push_back("the trace at " + std::to_string(x) + "," + std::to_string(y) +
                                " does not match the drawn pixel:" + t.mismatch);
        const bool colourRight = sameBytes(glm::vec3(t.traced), t.reference, 2);
        // Each statement's values: a mistake's quantity and no reference's name, or a name.
        auto look = [&](const StageTrace& s, const char* file) {
            std::map<std::pair<std::string, int>, bool> seen;
            for (const TracedValue& v : s.values) {
                if (v.statement < 0 || fixed.otherLines.count({file, v.line}))
                    continue;
                const glsl::Statement& st = s.reading.statements[std::size_t(v.statement)];
                // An ungated specular value that never reaches the colour (gated later on).
                if (v.mistake == "specular-without-gate" && colourRight)
                    continue;
                if (!v.mistake.empty() && !seen[{v.mistake, v.line}]) {
                    seen[{v.mistake, v.line}] = true;
                    Evidence& e = byLine[{v.mistake, {file, v.line}}];
                    ++e.flagged;
                    e.file = file;
                    e.line = v.line;
                    e.statement = st.text;
                    e.text = v.mistakeText;
                }
            }
            for (auto& [key, e] : byLine)
                if (key.second.first == file && key.first != "ambient-without-ka" &&
                    key.first != "specular-without-gate")
                    for (const TracedValue& v : s.values)
                        if (v.line == e.line && !v.matches.empty() && v.alsoMistake != key.first) {
                            ++e.correct;
                            break;
                        }
        };
        look(t.fragment, "fragment");
        // A helper that returns Ia itself as the ambient term (Ia without ka).
        for (const StageTrace* s : {&t.fragment, &t.vertex[0]})
            for (const TracedValue& v : s->values)
                if (v.statement >= 0 && v.variable < 0 && v.matches == "Ia") {
                    const char* file = s == &t.fragment ? "fragment" : "vertex";
                    Evidence& e = byLine[{"ambient-without-ka", {file, v.line}}];
                    ++e.flagged;
                    e.file = file;
                    e.line = v.line;
                    e.statement = s->reading.statements[std::size_t(v.statement)].text;
                    e.text = "Ia alone, returned as the ambient term";
                    break;
                }
        // The normal not normalised again in the FS: a varying in N's direction but not of
        // length 1, and no value of the stage that is the unit N.
        {
            bool unitN = false;
            const TracedValue* shortN = nullptr;
            for (const TracedValue& v : t.fragment.values) {
                if (v.matches == "N (SCO)" && v.statement >= 0)
                    unitN = true;
                if (v.statement < 0 && v.components.size() == 3 && !t.normalReference.empty()) {
                    const glm::vec3 n(v.components[0], v.components[1], v.components[2]);
                    const float len = glm::length(n);
                    const glm::vec3 ref(t.normalReference[0], t.normalReference[1],
                                        t.normalReference[2]);
                    if (len > 0.0f && glm::length(n / len - ref) < 0.05f &&
                        std::abs(len - 1.0f) > 1e-4f)
                        shortN = &v;
                }
            }
            if (shortN && !unitN) {
                int line = shortN->line;
                std::string text = shortN->name;
                for (const glsl::Statement& st : t.fragment.reading.statements)
                    if (std::find(st.reads.begin(), st.reads.end(), shortN->variable) !=
                        st.reads.end()) {
                        line = st.line;
                        text = st.text;
                        break;
                    }
                Evidence& e = byLine[{"normal-not-renormalized", {"fragment", line}}];
                ++e.flagged;
                e.file = "fragment";
                e.line = line;
                e.statement = text;
                e.text = "the interpolated normal " + shortN->name + ", of length " +
                         std::to_string(glm::length(glm::vec3(
                             shortN->components[0], shortN->components[1], shortN->components[2])));
            }
        }
        look(t.vertex[0], "vertex");
        // The values of the statements that call pow (the main probe), in each stage: which
        // stage computes the lighting is known after the loop.
        if (site.scene == &scene)
            for (const StageTrace* st : {&t.fragment, &t.vertex[0]}) {
                const bool fragment = st == &t.fragment;
                const Facts& facts = fragment ? t.colourFacts : t.vertexColourFacts[0];
                if (facts.empty())
                    continue;
                for (const TracedValue& v : st->values) {
                    if (v.statement < 0 || !v.matches.empty() || !v.mistake.empty())
                        continue;
                    const glsl::Statement& s2 = st->reading.statements[std::size_t(v.statement)];
                    if (std::find(s2.builtins.begin(), s2.builtins.end(), "pow") ==
                        s2.builtins.end())
                        continue;
                    Exponent& e = exponents[{fragment ? "fragment" : "vertex", v.line}];
                    e.file = fragment ? "fragment" : "vertex";
                    e.line = v.line;
                    e.statement = s2.text;
                    e.samples.push_back({v.components, facts});
                    break;
                }
            }
        // A statement reading Ia run more than once at this pixel: once per light.
        int ambientTimes = 0;
        if (iaRole) {
            const std::string ia = iaRole->variable.name.substr(0, iaRole->variable.name.find('['));
            const int iv = t.fragment.reading.variable(ia, glsl::Storage::Uniform);
            for (const TracedValue& v : t.fragment.values)
                if (v.statement >= 0 && v.iteration >= 1) {
                    const auto& rd = t.fragment.reading.statements[std::size_t(v.statement)].reads;
                    if (iv >= 0 && std::find(rd.begin(), rd.end(), iv) != rd.end()) {
                        ambientRepeats[v.line] = std::max(ambientRepeats[v.line], v.iteration + 1);
                        ambientTimes = std::max(ambientTimes, v.iteration + 1);
                    }
                }
        }
        for (const TracedValue& v : t.fragment.values)
            if (v.statement >= 0) {
                const auto& b = t.fragment.reading.statements[std::size_t(v.statement)].builtins;
                fragmentDots += std::count(b.begin(), b.end(), "dot") > 0;
            }
        // The vertex stage's colour at the triangle's first corner (for a per-vertex stage):
        // the last value of the varying the fragment's colour comes from.
        if (coloursKnown && vertexColour >= 0 && !t.vertexColourMistakes[0].empty()) {
            const TracedValue* last = nullptr;
            std::vector<std::pair<int, glm::vec3>> steps;
            for (const TracedValue& v : t.vertex[0].values)
                if (v.variable == vertexColour && v.components.size() >= 3) {
                    last = &v;
                    steps.push_back(
                        {v.line, glm::vec3(v.components[0], v.components[1], v.components[2])});
                }
            if (last) {
                const glm::vec3 c(last->components[0], last->components[1], last->components[2]);
                if (!sameBytes(c, t.vertexReference[0], 2))
                    vertexColours.push_back({c, t.vertexReference[0], t.vertexColourMistakes[0],
                                             -1.0f, glm::vec3(0.0f), glm::vec3(0.0f), steps,
                                             t.vertexColourFacts[0]});
                if (!vertexColours.empty() && !t.vertexColourFacts[0].empty() &&
                    site.scene == &scene) {
                    Colour& vc = vertexColours.back();
                    vc.main = true;
                    vc.rv = vc.facts[0].rv;
                    vc.specular = vc.facts[0].specular;
                    vc.ifKs = vc.facts[0].ifKs;
                }
            }
        }
        // The colour, judged once the exponent is known (below).
        if (coloursKnown && !sameBytes(glm::vec3(t.traced), t.reference, 2)) {
            Colour c{glm::vec3(t.traced),
                     t.reference,
                     t.colourMistakes,
                     -1.0f,
                     glm::vec3(0.0f),
                     glm::vec3(0.0f),
                     {},
                     {}};
            c.facts = t.colourFacts;
            c.main = site.scene == &scene;
            c.ambientTimes = ambientTimes;
            if (c.main && !c.facts.empty() && c.facts[0].rv > -1.0f) {
                c.rv = c.facts[0].rv;
                c.specular = c.facts[0].specular;
                c.ifKs = c.facts[0].ifKs;
            }
            colours.push_back(std::move(c));
        }
    }
    // Once per light: with two lights drawn (a program that takes an array), or where the
    // statement reading Ia ran more than once at a pixel (a helper with Ambient() in it called
    // for each light, the others switched off or fixed in the shader).
    if (ambientRepeats.empty() && (roles.lightSlots() <= 1 || fixed.light))
        out.unchecked.push_back("ambient-per-light");
    if (out.pixels == 0) {
        out.notes.push_back("no pixel of the trace probe was drawn: nothing to read");
        return out;
    }
    out.read = true;
    // The stage: where the dot products that reach the colour are computed.
    const glsl::StageReading& fs = tracer.fragmentReading();
    const int output = [&] {
        for (std::size_t v = 0; v < fs.variables.size(); ++v)
            if (fs.variables[v].storage == glsl::Storage::Out)
                return int(v);
        return -1;
    }();
    if (output >= 0) {
        const auto b = fs.builtinsTowards(output);
        out.stage = std::find(b.begin(), b.end(), "dot") != b.end() ? "per-fragment" : "per-vertex";
    }
    (void)fragmentDots;
    // A mistake found in the vertex stage is where it starts: its fragment echoes go.
    std::map<std::string, bool> inVertex;
    for (const auto& [key, e] : byLine)
        if (e.file == "vertex" && e.flagged >= 2 && e.flagged > e.correct)
            inVertex[key.first] = true;
    for (const auto& [key, e] : byLine) {
        if (e.flagged < 2 || e.flagged <= e.correct)
            continue;
        if (e.file == "fragment" && inVertex[key.first])
            continue;
        // The same mistake passed on (`colRes = ...; return colRes;`): named where it starts.
        const glsl::StageReading& stage =
            e.file == "vertex" ? tracer.vertexReading() : tracer.fragmentReading();
        bool passedOn = false;
        for (const auto& [other, o] : byLine)
            if (other.first == key.first && o.file == e.file && o.line < e.line && o.flagged >= 2 &&
                o.flagged > o.correct)
                for (const glsl::Statement& a : stage.statements)
                    for (const glsl::Statement& b : stage.statements)
                        if (a.line == o.line && b.line == e.line)
                            for (int w : a.writes)
                                passedOn = passedOn || std::find(b.reads.begin(), b.reads.end(),
                                                                 w) != b.reads.end();
        if (passedOn)
            continue;
        const double confidence = double(e.flagged) / double(e.flagged + e.correct);
        Diagnosis d{key.first, confidence >= 0.9 ? 0.95 : 0.6,
                    std::string(e.file == "vertex" ? "vert:" : "frag:") + std::to_string(e.line) +
                        ": " + e.statement + ": " + mistakeText(key.first) + " (equals " + e.text +
                        " at " + std::to_string(e.flagged) + " of " + std::to_string(out.pixels) +
                        " pixels)",
                    e.file, e.line};
        out.diagnoses.push_back(d);
    }
    // The mistakes of L, N, v and R named: the colour's facts are taken under them, so that
    // a colour mistake beneath one of those is still told.
    std::vector<std::string> geometryIds;
    for (const Diagnosis& d : out.diagnoses)
        if (isGeometryMistake(d.id) &&
            std::find(geometryIds.begin(), geometryIds.end(), d.id) == geometryIds.end())
            geometryIds.push_back(d.id);
    std::sort(geometryIds.begin(), geometryIds.end());
    std::string geometry;
    for (const std::string& id : geometryIds)
        geometry += (geometry.empty() ? "" : "+") + id;
    // Each sample's exponent, from R.v under those mistakes, in the stage that lights.
    const char* lightingFile = out.stage == "per-vertex" ? "vertex" : "fragment";
    for (auto& [where, e] : exponents) {
        if (e.file != lightingFile)
            continue;
        for (const auto& [value, facts] : e.samples) {
            glm::vec3 k(0.0f);
            for (const PixelTrace::ColourFacts& f : facts)
                if (f.geometry == geometry && f.rv > 0.0f && exponentOf(value, f.rv, f.ifKs, k)) {
                    e.k.push_back(k);
                    break;
                }
        }
    }
    // The exponent: the same at every pixel and not the shininess.
    bool exponentFound = false;
    glm::vec3 exponentK(0.0f);
    for (const auto& [where, e] : exponents) {
        if (e.k.size() < 2)
            continue;
        bool same = true;
        for (const glm::vec3& k : e.k)
            for (int c = 0; c < 3; ++c)
                same = same && std::abs(k[c] - e.k[0][c]) <= 0.02f * std::max(1.0f, e.k[0][c]);
        const float n = 20.0f; // the trace probe's shininess
        const glm::vec3 k = e.k[0];
        if (!same ||
            (std::abs(k.x - n) < 0.1f && std::abs(k.y - n) < 0.1f && std::abs(k.z - n) < 0.1f))
            continue;
        if (!exponentFound) {
            exponentFound = true;
            exponentK = k;
        }
        char value[96];
        const glm::vec3 kd(0.8f, 0.35f, 0.2f), ka(0.2f, 0.15f, 0.1f), ks(0.7f);
        auto near = [&](const glm::vec3& q) { return glm::length(k - q) < 0.02f; };
        if (near(kd))
            std::snprintf(value, sizeof value, "kd, the diffuse colour");
        else if (near(ka))
            std::snprintf(value, sizeof value, "ka, the ambient colour");
        else if (near(ks))
            std::snprintf(value, sizeof value, "ks, the specular colour");
        else if (std::abs(k.x - k.y) < 0.02f * k.x && std::abs(k.x - k.z) < 0.02f * k.x)
            std::snprintf(value, sizeof value, "%.3g everywhere", double(k.x));
        else
            std::snprintf(value, sizeof value, "(%.3g, %.3g, %.3g)", double(k.x), double(k.y),
                          double(k.z));
        out.diagnoses.push_back(
            {"wrong-exponent", 0.95,
             std::string(e.file == "vertex" ? "vert:" : "frag:") + std::to_string(e.line) + ": " +
                 e.statement + ": the exponent of R·v is " + value +
                 ", not the shininess (matshin, 20 in llum's probe) (at " +
                 std::to_string(e.k.size()) + (e.file == "vertex" ? " vertices)" : " pixels)"),
             e.file, e.line});
    }
    uninitialisedReads(tracer.vertexReading(), "vertex", out.diagnoses, pair.vertexText);
    uninitialisedReads(fs, "fragment", out.diagnoses, pair.fragmentText);
    // The colour's terms: at the output's last assignment, per fragment only (a per-vertex
    // colour misses the highlight anyway: its colour is no evidence of a missing term).
    // Each pixel's colour: one mistake's colour, or two at once (their differences from the
    // reference add up); the mistakes told apart there and not in it are evidence against.
    for (Colour& c : colours) {
        if (!geometry.empty() && !underGeometry(c.traced, geometry, c.facts, c.reference,
                                                c.mistakes, c.rv, c.specular, c.ifKs, c.main))
            continue; // no colour under those mistakes to judge it by
        if (exponentFound && c.rv > 0.0f) {
            glm::vec3 withK = c.reference - c.specular;
            for (int k = 0; k < 3; ++k)
                withK[k] += c.ifKs[k] * std::pow(c.rv, exponentK[k]);
            c.mistakes.push_back({"wrong-exponent", withK});
        }
        addAmbientRepeats(c.mistakes, c.reference, c.ambientTimes);
        const auto& m = c.mistakes;
        std::vector<bool> apart(m.size()), hit(m.size());
        for (std::size_t i = 0; i < m.size(); ++i)
            apart[i] = !sameBytes(m[i].second, c.reference, 4);
        // The colour right under the mistakes of L, N, v, R: evidence against each of the
        // others (two that cancel out, no-ambient and ambient-per-light, explain nothing).
        const bool right = sameBytes(c.traced, c.reference, 2);
        bool found = right;
        for (std::size_t i = 0; i < m.size() && !right; ++i) // every one it equals
            if (apart[i] && sameBytes(c.traced, m[i].second, 2))
                found = hit[i] = true;
        for (std::size_t i = 0; i < m.size() && !found; ++i)
            for (std::size_t j = i + 1; j < m.size() && !found; ++j)
                if (apart[i] && apart[j] &&
                    sameBytes(c.traced, m[i].second + m[j].second - c.reference, 2))
                    found = hit[i] = hit[j] = true;
        for (std::size_t i = 0; i < m.size(); ++i)
            if (apart[i])
                ++(hit[i] ? byColour[m[i].first].flagged : byColour[m[i].first].correct);
    }
    byColour.erase("wrong-exponent"); // named from the values above
    // Per vertex: the vertex stage's colour against Gouraud's reference at the corner.
    const bool perVertex = out.stage == "per-vertex" && vertexColour >= 0;
    if (out.stage != "per-fragment")
        byColour.clear();
    if (perVertex)
        for (Colour& c : vertexColours) {
            if (!geometry.empty() && !underGeometry(c.traced, geometry, c.facts, c.reference,
                                                    c.mistakes, c.rv, c.specular, c.ifKs, c.main))
                continue;
            if (exponentFound && c.rv > 0.0f) {
                glm::vec3 withK = c.reference - c.specular;
                for (int k = 0; k < 3; ++k)
                    withK[k] += c.ifKs[k] * std::pow(c.rv, exponentK[k]);
                c.mistakes.push_back({"wrong-exponent", withK});
            }
            const auto& m = c.mistakes;
            for (std::size_t i = 0; i < m.size(); ++i) {
                if (sameBytes(m[i].second, c.reference, 4))
                    continue; // not told apart at this corner
                const bool hit = sameBytes(c.traced, m[i].second, 2);
                ++(hit ? byColour[m[i].first].flagged : byColour[m[i].first].correct);
                for (const auto& [stepLine, value] : c.steps)
                    if (hit && sameBytes(value, m[i].second, 2)) {
                        auto f = firstLine.find(m[i].first);
                        if (f == firstLine.end() || stepLine < f->second)
                            firstLine[m[i].first] = stepLine;
                        break;
                    }
            }
        }
    int outLine = 0;
    for (const glsl::Statement& st : fs.statements)
        for (int w : st.writes)
            if (w == output)
                outLine = st.line;
    for (const auto& [colourId, e] : byColour) {
        const std::string id = colourId; // a lambda cannot capture a structured binding (C++17)
        if (e.flagged < 2 || e.flagged < 2 * e.correct)
            continue;
        if (std::any_of(out.diagnoses.begin(), out.diagnoses.end(),
                        [&](const Diagnosis& d) { return d.id == id; }))
            continue;
        // Where it happens: the statement reading Ia that ran once per light; the output.
        int line = perVertex ? vertexColourLine : outLine;
        std::string statement;
        if (id == "ambient-per-light" && !ambientRepeats.empty())
            line = ambientRepeats.begin()->first;
        if (perVertex && firstLine.count(id))
            line = firstLine[id];
        for (const glsl::Statement& st : (perVertex ? tracer.vertexReading() : fs).statements)
            if (st.line == line && statement.empty())
                statement = st.text + ": ";
        out.diagnoses.push_back(
            {id, e.correct == 0 ? 0.95 : 0.6,
             (perVertex ? "vert:" : "frag:") + std::to_string(line) + ": " + statement +
                 mistakeText(id.c_str()) +
                 (id.rfind("no-", 0) == 0 ? " (the colour equals the reference's without it at "
                                          : " (the colour equals the reference's with this "
                                            "mistake at ") +
                 std::to_string(e.flagged) + (perVertex ? " vertices)" : " pixels)"),
             perVertex ? "vertex" : "fragment", line});
    }
    if (!coloursKnown)
        out.notes.push_back("the light's colour or the ambient light is not a uniform llum "
                            "knows: the terms of the colour are not checked from the program");
    // A light given in SCO multiplied by view again is the light in the wrong space, as the
    // images' variant names it (the colours above were judged under its own vectors' id).
    for (Diagnosis& d : out.diagnoses)
        if (d.id == "light-already-in-eye-space")
            d.id = "light-not-in-eye-space";
    (void)pair;
    return out;
}

nlohmann::json toJson(const ProgramReading& r) {
    nlohmann::json d = nlohmann::json::array();
    for (const Diagnosis& x : r.diagnoses)
        d.push_back({{"id", x.id},
                     {"confidence", x.confidence},
                     {"text", x.text},
                     {"file", x.file},
                     {"line", x.line}});
    return {{"read", r.read},     {"unchecked", r.unchecked}, {"stage", r.stage},
            {"pixels", r.pixels}, {"diagnoses", d},           {"notes", r.notes}};
}

ProgramReading fromJson(const std::string& text) {
    ProgramReading r;
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
        r.notes.push_back("the program's reading came back unreadable");
        return r;
    }
    r.read = j.value("read", false);
    r.stage = j.value("stage", "");
    r.pixels = j.value("pixels", 0);
    for (const auto& d : j.value("diagnoses", nlohmann::json::array()))
        r.diagnoses.push_back({d.value("id", ""), d.value("confidence", 0.0), d.value("text", ""),
                               d.value("file", ""), d.value("line", 0)});
    for (const auto& n : j.value("notes", nlohmann::json::array()))
        r.notes.push_back(n.get<std::string>());
    for (const auto& n : j.value("unchecked", nlohmann::json::array()))
        r.unchecked.push_back(n.get<std::string>());
    return r;
}

} // namespace

std::vector<std::string> chooseSwitches(Interface& interface, const std::string& vertexSource,
                                        const std::string& fragmentSource) {
    std::vector<std::string> notes;
    const RoleBinding* light = interface.find("posFocus");
    if (!light)
        return notes;
    std::string lightName = light->variable.name;
    lightName = lightName.substr(0, lightName.find('['));
    const glsl::StageReading stages[] = {
        glsl::readStage(glsl::Stage::Vertex, vertexSource, "vertex"),
        glsl::readStage(glsl::Stage::Fragment, fragmentSource, "fragment")};
    // Each switch's conditions on the way to a statement that reads the light's position.
    std::map<std::string, std::vector<glsl::Condition>> wanted;
    std::map<std::string, std::string> where;
    for (const glsl::StageReading& r : stages) {
        if (!r.read)
            continue;
        const int l = r.variable(lightName, glsl::Storage::Uniform);
        if (l < 0)
            continue;
        for (const glsl::Statement& st : r.statements) {
            if (std::find(st.reads.begin(), st.reads.end(), l) == st.reads.end())
                continue;
            for (const glsl::Condition& c : st.conditions) {
                const glsl::Variable& v = r.variables[std::size_t(c.variable)];
                if (v.storage != glsl::Storage::Uniform || v.name == lightName)
                    continue;
                wanted[v.name].push_back(c);
                where.emplace(v.name,
                              std::string(r.stage == glsl::Stage::Vertex ? "vert:" : "frag:") +
                                  std::to_string(st.line) + ": " + st.text);
            }
        }
    }
    for (auto& [switchName, conditions] : wanted) {
        const std::string name = switchName; // captured below
        const auto u = std::find_if(interface.values.begin(), interface.values.end(),
                                    [&](const UniformValue& x) { return x.name == name; });
        if (u == interface.values.end() || u->fromSet || u->value.empty())
            continue; // a role, or the user's own value
        std::vector<double> candidates = {double(u->value[0]), 0.0, 1.0};
        for (const glsl::Condition& c : conditions)
            for (double d : {c.value, c.value + 1.0, c.value - 1.0, c.value + 0.5, c.value - 0.5})
                candidates.push_back(d);
        const bool integral = u->type != 0x1406; // GL_FLOAT: the others are int, uint, bool
        for (double x : candidates) {
            if (integral && x != std::floor(x))
                continue;
            if (!std::all_of(conditions.begin(), conditions.end(),
                             [&](const glsl::Condition& c) { return c.holdsFor(x); }))
                continue;
            if (x != double(u->value[0])) {
                u->value.assign(u->value.size(), float(x));
                char text[64];
                std::snprintf(text, sizeof text, "%g", x);
                notes.push_back(name + " = " + text + ": the value under which the light " +
                                lightName + " is read (" + where[name] + "); --set " + name +
                                "=... checks another branch");
            }
            break;
        }
    }
    return notes;
}

bool lightReadUnderValues(const Interface& interface, const std::string& vertexSource,
                          const std::string& fragmentSource) {
    const RoleBinding* light = interface.find("posFocus");
    if (!light)
        return false;
    std::string lightName = light->variable.name;
    lightName = lightName.substr(0, lightName.find('['));
    const glsl::StageReading stages[] = {
        glsl::readStage(glsl::Stage::Vertex, vertexSource, "vertex"),
        glsl::readStage(glsl::Stage::Fragment, fragmentSource, "fragment")};
    bool readAny = false, anyStage = false;
    for (const glsl::StageReading& r : stages) {
        if (!r.read)
            return true; // not read: nothing to tell
        const int l = r.variable(lightName, glsl::Storage::Uniform);
        anyStage = anyStage || l >= 0;
        for (const glsl::Statement& st : r.statements) {
            if (l < 0 || std::find(st.reads.begin(), st.reads.end(), l) == st.reads.end())
                continue;
            // Every condition on a scalar uniform with a value llum sets holds for it.
            const bool runs =
                std::all_of(st.conditions.begin(), st.conditions.end(), [&](const auto& c) {
                    const glsl::Variable& v = r.variables[std::size_t(c.variable)];
                    if (v.storage != glsl::Storage::Uniform)
                        return true;
                    const auto u =
                        std::find_if(interface.values.begin(), interface.values.end(),
                                     [&](const UniformValue& x) { return x.name == v.name; });
                    return u == interface.values.end() || u->value.size() != 1 ||
                           c.holdsFor(double(u->value[0]));
                });
            readAny = readAny || runs;
        }
    }
    return readAny || !anyStage;
}

std::vector<Switch> findSwitches(const Interface& interface, const std::string& vertexSource,
                                 const std::string& fragmentSource) {
    std::vector<Switch> out;
    const RoleBinding* light = interface.find("posFocus");
    if (!light)
        return out;
    std::string lightName = light->variable.name;
    lightName = lightName.substr(0, lightName.find('['));
    const glsl::StageReading stages[] = {
        glsl::readStage(glsl::Stage::Vertex, vertexSource, "vertex"),
        glsl::readStage(glsl::Stage::Fragment, fragmentSource, "fragment")};
    for (const UniformValue& u : interface.values) {
        // A scalar llum gives a neutral value: GL_INT, GL_UNSIGNED_INT, GL_BOOL, GL_FLOAT.
        if (u.fromSet || u.value.size() != 1 ||
            (u.type != 0x1404 && u.type != 0x1405 && u.type != 0x8B56 && u.type != 0x1406))
            continue;
        // Its conditions, each (op, value) once; a switch between lights guards a statement
        // that reads the light's position (one that turns a term off, `usarEspecular`, is a
        // feature the exercise asks for, not a branch to judge).
        std::vector<glsl::Condition> conditions;
        bool guardsLight = false;
        for (const glsl::StageReading& r : stages) {
            if (!r.read)
                continue;
            const int v = r.variable(u.name, glsl::Storage::Uniform);
            const int l = r.variable(lightName, glsl::Storage::Uniform);
            for (const glsl::Statement& st : r.statements) {
                const bool readsLight =
                    l >= 0 && std::find(st.reads.begin(), st.reads.end(), l) != st.reads.end();
                for (const glsl::Condition& c : st.conditions)
                    if (v >= 0 && c.variable == v) {
                        guardsLight = guardsLight || readsLight;
                        glsl::Condition plain = c;
                        plain.branch = true;
                        if (std::none_of(conditions.begin(), conditions.end(),
                                         [&](const glsl::Condition& x) {
                                             return x.op == plain.op && x.value == plain.value;
                                         }))
                            conditions.push_back(plain);
                    }
            }
        }
        if (conditions.empty() || !guardsLight)
            continue;
        const bool integral = u.type != 0x1406;
        std::vector<double> candidates = {double(u.value[0]), 0.0, 1.0};
        for (const glsl::Condition& c : conditions)
            for (double d : {c.value, c.value + 1.0, c.value - 1.0, c.value + 0.5, c.value - 0.5})
                candidates.push_back(d);
        Switch sw{u.name, {}};
        std::vector<std::vector<bool>> seen;
        for (double x : candidates) {
            if (integral && x != std::floor(x))
                continue;
            if (u.type == 0x8B56 && x != 0.0 && x != 1.0)
                continue;
            std::vector<bool> truth;
            for (const glsl::Condition& c : conditions)
                truth.push_back(c.holdsFor(x));
            if (std::find(seen.begin(), seen.end(), truth) != seen.end())
                continue;
            seen.push_back(truth);
            SwitchBranch b;
            b.value = x;
            b.current = x == double(u.value[0]);
            char text[64];
            if (u.type == 0x8B56) {
                b.text = u.name + (x != 0.0 ? " = true" : " = false");
            } else if (conditions.size() == 1) {
                const glsl::Condition& c = conditions.front();
                const bool holds = truth.front();
                static const std::map<std::string, std::pair<const char*, const char*>> says = {
                    {"==", {"=", "≠"}}, {"!=", {"≠", "="}}, {"<", {"<", "≥"}},
                    {">", {">", "≤"}},  {"<=", {"≤", ">"}}, {">=", {"≥", "<"}}};
                const auto it = says.find(c.op);
                std::snprintf(text, sizeof text, " %s %g",
                              it == says.end() ? "?"
                              : holds          ? it->second.first
                                               : it->second.second,
                              c.value);
                b.text = u.name + text;
            } else {
                std::snprintf(text, sizeof text, " = %g", x);
                b.text = u.name + text;
            }
            sw.branches.push_back(b);
        }
        if (sw.branches.size() > 1)
            out.push_back(std::move(sw));
    }
    return out;
}

namespace {

// The variables of `r` that carry a material's colour (the attribute `attribute` in the
// vertex stage; in the fragment stage the varyings the vertex stage writes from it).
std::vector<int> materialVariables(const glsl::StageReading& vs, const glsl::StageReading& r,
                                   const std::string& attribute) {
    std::vector<int> out;
    const int a = vs.variable(attribute, glsl::Storage::In);
    if (a < 0)
        return out;
    if (&vs == &r)
        return {a};
    for (std::size_t o = 0; o < vs.variables.size(); ++o) {
        if (vs.variables[o].storage != glsl::Storage::Out)
            continue;
        const std::vector<int> deps = vs.dependencies(int(o));
        if (std::find(deps.begin(), deps.end(), a) == deps.end())
            continue;
        const int f = r.variable(vs.variables[o].name, glsl::Storage::In);
        if (f >= 0)
            out.push_back(f);
    }
    return out;
}

bool readsAny(const glsl::Statement& st, const std::vector<int>& vars) {
    return std::any_of(vars.begin(), vars.end(), [&](int v) {
        return std::find(st.reads.begin(), st.reads.end(), v) != st.reads.end();
    });
}

// Whether the uniform `u` of `r` is a tint of kd: read beside kd, and never on the way to a
// term with ks (directly, or as an argument of a function that reads ks). A light's colour
// multiplies both terms. `where`: the statement that multiplies it with kd.
bool tintOfKd(const glsl::StageReading& r, int u, const std::vector<int>& kd,
              const std::vector<int>& ks, std::string& where) {
    std::set<std::string> specularFunctions;
    for (const glsl::Function& f : r.functions)
        for (int id : f.statements)
            if (readsAny(r.statements[std::size_t(id)], ks))
                specularFunctions.insert(f.name);
    bool withKd = false, withKs = false;
    for (const glsl::Statement& st : r.statements) {
        if (std::find(st.reads.begin(), st.reads.end(), u) == st.reads.end())
            continue;
        if (readsAny(st, ks))
            withKs = true;
        for (const std::string& c : st.calls)
            withKs = withKs || specularFunctions.count(c) > 0;
        if (!withKd && readsAny(st, kd)) {
            withKd = true;
            where = std::string(r.stage == glsl::Stage::Vertex ? "vert:" : "frag:") +
                    std::to_string(st.line) + ": " + st.text;
        }
    }
    return withKd && !withKs;
}

} // namespace

std::vector<std::string> switchOffExtraLights(Interface& interface, const std::string& vertexSource,
                                              const std::string& fragmentSource) {
    std::vector<std::string> notes;
    if (!interface.find("If"))
        return notes; // no light colour llum sets: nothing to tell an extra one from
    const glsl::StageReading stages[] = {
        glsl::readStage(glsl::Stage::Vertex, vertexSource, "vertex"),
        glsl::readStage(glsl::Stage::Fragment, fragmentSource, "fragment")};
    for (UniformValue& u : interface.values) {
        if (u.fromSet || u.scenePosition || u.type != 0x8B51) // GL_FLOAT_VEC3
            continue;
        std::string n = u.name;
        for (char& c : n)
            c = char(std::tolower(static_cast<unsigned char>(c)));
        const bool colourName = n.find("col") != std::string::npos ||
                                n.find("intens") != std::string::npos || n.rfind("if", 0) == 0;
        if (!colourName || n.find("amb") != std::string::npos)
            continue;
        // Read on the way to the colour in the program.
        bool used = false;
        for (const glsl::StageReading& r : stages) {
            const int v = r.variable(u.name, glsl::Storage::Uniform);
            if (v < 0)
                continue;
            for (const glsl::Statement& st : r.statements)
                used = used || std::find(st.reads.begin(), st.reads.end(), v) != st.reads.end();
        }
        if (!used)
            continue;
        // A tint on kd (colObjecte * kd) is the material's, not a light's: white leaves the
        // reference's kd as it is.
        std::string tintAt;
        const RoleBinding* kdRole = interface.find("matdiff");
        const RoleBinding* ksRole = interface.find("matspec");
        bool tint = false;
        for (const glsl::StageReading& r : stages) {
            const int v = r.variable(u.name, glsl::Storage::Uniform);
            if (v < 0 || !kdRole || !ksRole || !r.read || !stages[0].read)
                continue;
            tint = tint || tintOfKd(r, v, materialVariables(stages[0], r, kdRole->variable.name),
                                    materialVariables(stages[0], r, ksRole->variable.name), tintAt);
        }
        if (tint) {
            u.value.assign(std::max<std::size_t>(u.value.size(), 3), 1.0f);
            notes.push_back(u.name + " = (1, 1, 1): it multiplies kd alone (" + tintAt +
                            "), a tint of the material, not a light's colour: white leaves kd "
                            "as llum's reference has it; --set " +
                            u.name + "=R,G,B to change");
            continue;
        }
        u.value.assign(std::max<std::size_t>(u.value.size(), 3), 0.0f);
        u.sceneEye = false; // a colour named for the camera light (colFocusCam): no position
        notes.push_back(u.name + " = (0, 0, 0): a second light's colour beside " +
                        interface.find("If")->variable.name +
                        ": that light is switched off and the first one is judged; --set " +
                        u.name + "=R,G,B turns it on");
    }
    return notes;
}

ProgramReading readProgram(const ProgramSource& student, const Interface& roles,
                           const CheckOptions& options, const TraceFixed& fixed) {
    ProgramReading result;
    if (!roles.find("posFocus") && !fixed.light) {
        result.notes.push_back("the light's position is not a uniform llum knows (fixed in the "
                               "shader?): the program's values are not checked against the "
                               "reference's (llum reads the images only)");
        return result;
    }
    const ShaderPair pair{student.vertex.front().first, student.vertex.front().second,
                          student.fragment.front().first, student.fragment.front().second};
    std::unique_ptr<Tracer> tracer;
    std::string description;
    ChildJob job;
    job.setup = [&]() -> std::string {
        try {
            tracer = std::make_unique<Tracer>(pair, options);
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    };
    job.describe = [&] {
        try {
            return toJson(judge(*tracer, pair, roles, fixed)).dump();
        } catch (const std::exception& e) {
            ProgramReading failed;
            failed.notes.push_back(std::string("llum could not trace the program: ") + e.what());
            return toJson(failed).dump();
        }
    };
    // Outside the submission's budget (a batch's 15 s): the reading has its own limit, one
    // --timeout for compiling the copies and tracing.
    job.own = true;
    const BudgetPause pause;
    const ChildOutcome o = runInChildren(job, options.timeoutSeconds);
    if (!o.setupError.empty()) {
        result.notes.push_back(o.setupTimedOut
                                   ? "tracing the program timed out"
                                   : "the program could not be traced: " +
                                         o.setupError.substr(0, o.setupError.find('\n')));
        return result;
    }
    return fromJson(o.description);
}

} // namespace llum::check
