// The trace: the student's pair and its two instrumented copies on the current context. A
// pass draws the pixel alone (a scissor) with the instrumented fragment stage and reads its
// float outputs; the first pass of a window of events takes their ids, the second their
// values. The vertex stage's values come by transform feedback of the triangle's corners.
#include "CheckInternal.h"
#include "ColourFacts.h"
#include "llum/gl/Context.h"
#include "llum/gl/GlApi.h"

#include "llum/check/Trace.h"
#include "llum/core/BitmapFont.h"
#include "llum/core/Error.h"
#include "llum/soft/Explain.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>

namespace llum::check {

using glsl::Instrumented;
using glsl::Stage;
using glsl::StageReading;
using glsl::Storage;

struct Tracer::Impl {
    ShaderPair pair;
    CheckOptions options;
    std::unique_ptr<StudentRenderer> original, fragment, vertex;
    Interface roles;
    LightSpace space = LightSpace::World;
    StageReading fsReading, vsReading;
    Instrumented fsCopy, vsCopy;
    std::vector<std::string> notes;
    int subpixelBits = 8; ///< the driver's GL_SUBPIXEL_BITS
};

namespace {

std::vector<std::string> activeNames(const std::vector<ActiveVariable>& uniforms) {
    std::vector<std::string> out;
    for (const ActiveVariable& u : uniforms) {
        std::string n = u.name;
        if (const auto b = n.find('['); b != std::string::npos)
            n = n.substr(0, b);
        out.push_back(n);
    }
    return out;
}

bool sameBits(float a, float b) {
    std::uint32_t x, y;
    std::memcpy(&x, &a, 4);
    std::memcpy(&y, &b, 4);
    return x == y;
}

std::uint8_t toByte(float v) {
    // The unsigned normalised conversion: clamp, then round to nearest.
    const float c = std::clamp(v, 0.0f, 1.0f);
    return std::uint8_t(std::lround(c * 255.0f));
}

// Events (id, value) of one execution, turned into values per site execution.
struct Event {
    int site = -1, part = 0, iteration = 0;
    glm::vec4 value{0.0f};
};

void assemble(const std::vector<Event>& events, const Instrumented& copy, const StageReading& r,
              StageTrace& out) {
    // Each (site, iteration) in the order its first part came.
    std::map<std::pair<int, int>, std::size_t> first;
    struct Group {
        int site, iteration;
        std::map<int, glm::vec4> parts;
    };
    std::vector<Group> groups;
    for (const Event& e : events) {
        if (e.site < 0 || e.site >= int(copy.sites.size()))
            continue;
        const auto key = std::make_pair(e.site, e.iteration);
        auto it = first.find(key);
        if (it == first.end()) {
            it = first.emplace(key, groups.size()).first;
            groups.push_back({e.site, e.iteration, {}});
        }
        groups[it->second].parts[e.part] = e.value;
    }
    std::vector<bool> ran(r.statements.size(), false);
    for (const Group& g : groups) {
        const glsl::TraceSite& site = copy.sites[std::size_t(g.site)];
        if (site.statement >= 0)
            ran[std::size_t(site.statement)] = true;
        for (std::size_t k = 0; k < site.variables.size(); ++k) {
            TracedValue v;
            v.site = g.site;
            v.iteration = g.iteration;
            v.variable = site.variables[k];
            glsl::Type type;
            if (site.kind == glsl::TraceSite::Kind::Statement) {
                const glsl::Statement& st = r.statements[std::size_t(site.statement)];
                v.statement = st.id;
                v.line = st.line;
                if (v.variable < 0) {
                    v.name = "return " + st.function + "()";
                    type = st.returned;
                }
            }
            if (v.variable >= 0) {
                const glsl::Variable& var = r.variables[std::size_t(v.variable)];
                v.name = var.name;
                type = var.type;
                if (site.kind == glsl::TraceSite::Kind::Input)
                    v.line = var.line;
            }
            v.type = type.name;
            const int from = site.firstChunk(k);
            for (int c = 0; c < site.chunks[k]; ++c) {
                const auto p = g.parts.find(from + c);
                const glm::vec4 chunk = p == g.parts.end() ? glm::vec4(NAN) : p->second;
                for (int i = 0; i < type.rows; ++i)
                    v.components.push_back(chunk[i]);
            }
            out.values.push_back(std::move(v));
        }
    }
    for (const glsl::Statement& st : r.statements)
        if (st.traceable && !ran[std::size_t(st.id)])
            out.notReached.push_back(st.id);
    for (const glsl::Statement& st : r.statements)
        if (!st.traceable && !st.writes.empty())
            out.notes.push_back(std::to_string(st.line) + ": not traced: " + st.why);
}

// The reference's quantities at one point, by name: (name, components).
using Quantities = std::vector<std::pair<std::string, std::vector<float>>>;

std::vector<float> v3(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

void addPoint(Quantities& q, const LightingExplanation& e, const Scene& scene,
              const glm::mat4& view, const glm::mat4& proj, const glm::vec3* unnormalisedN) {
    const glm::mat4 toWorld = glm::inverse(view);
    const glm::mat3 rot(toWorld);
    const glm::vec3 Pw = glm::vec3(toWorld * glm::vec4(e.position, 1.0f));
    q.push_back({"P (SCO)", v3(e.position)});
    q.push_back({"P (SCA)", v3(Pw)});
    const glm::vec4 clip = proj * glm::vec4(e.position, 1.0f);
    q.push_back({"proj * P (clip)", {clip.x, clip.y, clip.z, clip.w}});
    q.push_back({"N (SCO)", v3(e.normal)});
    q.push_back({"N (SCA)", v3(glm::normalize(rot * e.normal))});
    if (unnormalisedN)
        q.push_back({"N (SCO, interpolated, not normalised)", v3(*unnormalisedN)});
    q.push_back({"v (SCO)", v3(e.view)});
    q.push_back({"-P (SCO, v not normalised)", v3(-e.position)});
    q.push_back({"v (SCA)", v3(glm::normalize(scene.camera.eye - Pw))});
    q.push_back({"ka", v3(e.material.ambient)});
    q.push_back({"kd", v3(e.material.diffuse)});
    q.push_back({"ks", v3(e.material.specular)});
    q.push_back({"shininess", {e.material.shininess}});
    q.push_back({"Ia", v3(scene.ambient)});
    q.push_back({"Ia ka (ambient)", v3(e.ambient)});
    glm::vec3 diffuse(0.0f), specular(0.0f);
    const std::vector<EyeLight> eye = eyeLights(scene, view);
    for (std::size_t i = 0; i < e.lights.size(); ++i) {
        const LightTerms& t = e.lights[i].terms;
        const std::string n = e.lights.size() > 1 ? std::to_string(i) : "";
        const glm::vec3 lightEye(eye[i].position);
        q.push_back({"light" + n + " position (SCO)", v3(lightEye)});
        q.push_back({"light" + n + " position (SCA)", v3(glm::vec3(toWorld * eye[i].position))});
        q.push_back({"If" + n, v3(eye[i].color)});
        q.push_back({"L" + n + " (SCO)", v3(t.L)});
        q.push_back({"L" + n + " (SCO, not normalised)", v3(lightEye - e.position)});
        q.push_back({"L" + n + " (SCA)", v3(glm::normalize(rot * t.L))});
        q.push_back({"R" + n + " (SCO)", v3(t.R)});
        q.push_back({"N.L" + n, {t.NdotL}});
        q.push_back({"max(0, N.L" + n + ")", {std::max(0.0f, t.NdotL)}});
        q.push_back({"R.v" + n, {t.RdotV}});
        q.push_back(
            {"max(0, R.v" + n + ")^n", {std::pow(std::max(0.0f, t.RdotV), e.material.shininess)}});
        q.push_back({"If kd" + n, v3(eye[i].color * e.material.diffuse)});
        q.push_back({"If ks" + n, v3(eye[i].color * e.material.specular)});
        q.push_back({"diffuse" + n, v3(t.diffuse)});
        q.push_back({"specular" + n, v3(t.specular)});
        q.push_back({"diffuse" + n + " + specular" + n, v3(t.diffuse + t.specular)});
        diffuse += t.diffuse;
        specular += t.specular;
    }
    if (e.lights.size() > 1) {
        q.push_back({"sum of diffuse", v3(diffuse)});
        q.push_back({"sum of specular", v3(specular)});
    }
    q.push_back({"ambient + diffuse", v3(e.ambient + diffuse)});
    q.push_back({"I (colour)", v3(e.total)});
}

// The quantities of the known mistakes at one point: (id, what, components). `model` is
// the point and its normal as the mesh gives them (before TG).
using Mistakes = std::vector<std::pair<std::string, std::pair<std::string, std::vector<float>>>>;

void addMistakes(Mistakes& q, const LightingExplanation& e, const Scene& scene,
                 const glm::mat4& view, const Model& model, LightSpace space) {
    auto add = [&](const char* id, const std::string& what, const glm::vec3& v) {
        if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))
            q.push_back({id, {what, v3(v)}});
    };
    const std::vector<EyeLight> eye = eyeLights(scene, view);
    for (std::size_t i = 0; i < e.lights.size() && i < scene.lights.size(); ++i) {
        const glm::vec3 sca = scene.lights[i].position;
        const glm::vec3 sco(eye[i].position);
        const glm::vec3& P = e.position;
        const std::string n = e.lights.size() > 1 ? std::to_string(i) : "";
        add("light-not-in-eye-space", "L" + n + " from the light's SCA position taken as SCO",
            glm::normalize(sca - P));
        add("light-not-in-eye-space", "L" + n + " (not normalised) from the light in SCA", sca - P);
        add("light-as-direction", "the light's position in SCO used as L" + n, glm::normalize(sco));
        add("light-as-direction", "the light's position in SCA used as L" + n, glm::normalize(sca));
        add("light-w-zero", "L" + n + " with the light transformed with w = 0",
            glm::normalize(glm::mat3(view) * sca - P));
        add("light-times-model", "L" + n + " with the light multiplied by view * TG",
            glm::normalize(glm::vec3(view * model.transform * glm::vec4(sca, 1.0f)) - P));
        // A light given in SCO (a camera light) needs no view: with it, it lands elsewhere.
        if (space == LightSpace::Eye) {
            const glm::vec3 twice(view * glm::vec4(sco, 1.0f));
            add("light-already-in-eye-space",
                "L" + n + " from the light's SCO position multiplied by view again",
                glm::normalize(twice - P));
            add("light-already-in-eye-space",
                "L" + n + " (not normalised) from the light's SCO position multiplied by view",
                twice - P);
        }
        const LightTerms& t = e.lights[i].terms;
        add("reflect-wrong-sign", "R" + n + " = reflect(L, N) (the sign of L)",
            glm::reflect(t.L, e.normal));
        // Where the light is behind the surface the reference has no specular term; one
        // computed there all the same is the term without its N.L > 0 gate.
        const glm::vec3 ungated = ungatedSpecular(t, e.material, scene.lights[i].color);
        if (t.NdotL <= 0.0f && std::max({ungated.r, ungated.g, ungated.b}) > 0.02f)
            add("specular-without-gate",
                "specular" + n + " If ks max(0, R.v)^n where N.L = " + std::to_string(t.NdotL) +
                    " (no N.L > 0 gate)",
                ungated);
    }
    add("normal-not-transformed", "N in model space (no NormalMatrix)",
        glm::normalize(model.normal));
    add("normal-not-transformed", "N in model space, not normalised", model.normal);
    add("normal-matrix", "N by mat3(view * TG), not the NormalMatrix",
        glm::normalize(glm::mat3(view * model.transform) * model.normal));
    add("view-from-model-vertex", "v from the vertex in model space",
        glm::normalize(-model.position));
    add("view-wrong-sign", "v pointing away from the eye (normalize(P))",
        glm::normalize(e.position));
}

// A value with no correct name that equals a known mistake's quantity.
// With a slack (slackOf), a direction (a quantity of length 1: N, L, v, R) is named only in a
// value of length 1 to the trace's own 2e-4: the rasteriser's grid
// moves where a value is interpolated, not the length a normalize() gives it, and an
// interpolated normal not normalised again is shorter by about as much as that slack.
bool unitAsIts(const std::vector<float>& value, const std::vector<float>& ref) {
    if (ref.size() != 3 || value.size() < 3)
        return true;
    const double r =
        std::sqrt(double(ref[0]) * ref[0] + double(ref[1]) * ref[1] + double(ref[2]) * ref[2]);
    if (std::abs(r - 1.0) > 1e-5)
        return true;
    const double l = std::sqrt(double(value[0]) * value[0] + double(value[1]) * value[1] +
                               double(value[2]) * value[2]);
    return std::abs(l - 1.0) <= 2e-4;
}

// `slack[i]`: what q[i] may differ by besides (slackOf; none where `slack` is empty).
void nameMistake(TracedValue& v, const Mistakes& q, const std::vector<double>& slack = {}) {
    if (v.components.size() < 3 || v.components.size() > 4)
        return;
    if (!v.matches.empty()) {
        // Right, and equal to a mistake's quantity too (where the two coincide): no evidence
        // either way for that mistake.
        TracedValue other = v;
        other.matches.clear();
        nameMistake(other, q, slack);
        v.alsoMistake = other.mistake;
        return;
    }
    for (std::size_t k = 0; k < q.size(); ++k) {
        const auto& [id, what] = q[k];
        double err = 0.0, size = 1.0;
        for (std::size_t i = 0; i < 3; ++i) {
            err = std::max(err, std::abs(double(v.components[i]) - double(what.second[i])));
            size = std::max(size, std::abs(double(what.second[i])));
        }
        if (err <= 2e-4 * size + (k < slack.size() ? slack[k] : 0.0) &&
            (k >= slack.size() || slack[k] == 0.0 || unitAsIts(v.components, what.second))) {
            v.mistake = id;
            v.mistakeText = what.first;
            return;
        }
    }
}

// Names a value by the reference quantity it equals (to 2e-4 of its size, and `slack[i]` more
// for q[i]: slackOf), if any.
void name(TracedValue& v, const Quantities& q, const std::vector<double>& slack = {}) {
    if (v.components.empty() || v.components.size() > 4)
        return;
    const std::size_t n = v.components.size() == 4 ? 3 : v.components.size();
    double best = 1e30;
    for (std::size_t k = 0; k < q.size(); ++k) {
        const auto& [label, ref] = q[k];
        if (ref.size() != n && !(ref.size() == 4 && v.components.size() == 4))
            continue;
        const std::size_t m = std::min(ref.size(), v.components.size());
        double err = 0.0, size = 1.0;
        for (std::size_t i = 0; i < m; ++i) {
            err = std::max(err, std::abs(double(v.components[i]) - double(ref[i])));
            size = std::max(size, std::abs(double(ref[i])));
        }
        if (!(err <= 2e-4 * size + (k < slack.size() ? slack[k] : 0.0)) ||
            (k < slack.size() && slack[k] > 0.0 && !unitAsIts(v.components, ref)))
            continue;
        // A zero vector equals too much by chance to name it.
        bool zero = true;
        for (float c : ref)
            zero = zero && std::abs(c) < 1e-3f;
        for (float c : v.components)
            zero = zero && std::abs(c) < 1e-3f;
        if (zero)
            continue;
        if (err < 0.5 * best) { // ties go to the first named (SCO before SCA)
            best = err;
            v.matches = label + (v.components.size() == 4 && ref.size() == 3 ? " (xyz)" : "");
            v.matchError = err;
        }
    }
}

// A rasteriser that snaps the vertices to a grid coarser than llum's pipeline and llvmpipe do
// (GL_SUBPIXEL_BITS under 8: SwiftShader's 4, the page's WebGL2 in headless Chromium)
// interpolates a fragment's inputs from the snapped corners: the values of the point the
// corners' moves carry the pixel's centre to, a blend of them, each at most half a step of
// that grid across and down (measured on SwiftShader: 0.027 px; docs/web.md, "llum check in
// the page"). Each quantity of `q` may then differ from the reference's by its change over
// half a step (2^-(bits+1) px) across and down, from `across` and `down`, the same quantities
// at the next pixel across and down (none: no slack). The vertex stage's values are not
// interpolated: no slack.
template <class List, class Values>
std::vector<double> slackOf(const List& q, const List* across, const List* down, int bits,
                            Values values) {
    std::vector<double> slack(q.size(), 0.0);
    if (bits >= 8)
        return slack;
    const double step = std::ldexp(1.0, -(bits + 1));
    for (const List* next : {across, down})
        for (std::size_t k = 0; next && k < q.size() && k < next->size(); ++k) {
            const std::vector<float>& a = values(q[k]);
            const std::vector<float>& b = values((*next)[k]);
            if ((*next)[k].first != q[k].first || a.size() != b.size())
                continue;
            double change = 0.0;
            for (std::size_t i = 0; i < a.size(); ++i)
                change = std::max(change, std::abs(double(a[i]) - double(b[i])));
            if (std::isfinite(change))
                slack[k] += step * change;
        }
    return slack;
}

} // namespace

Tracer::Tracer(const ShaderPair& pair, const CheckOptions& options) : impl_(new Impl) {
    Impl& m = *impl_;
    m.pair = pair;
    m.options = options;
    const ProgramSource source{{{pair.vertexName, pair.vertexText}},
                               {{pair.fragmentName, pair.fragmentText}}};
    m.original = std::make_unique<StudentRenderer>(source);
    GLint bits = 8;
    glGetIntegerv(GL_SUBPIXEL_BITS, &bits);
    m.subpixelBits = int(bits);
    m.roles = mapInterface(m.original->attributes(), m.original->uniforms(), options.names);
    mapByUse(m.roles, pair.vertexText, pair.fragmentText);
    assignValues(m.roles, m.original->uniforms(), options.set);
    m.notes = chooseSwitches(m.roles, pair.vertexText, pair.fragmentText);
    for (std::string& n : switchOffExtraLights(m.roles, pair.vertexText, pair.fragmentText))
        m.notes.push_back(std::move(n));
    m.space = lightSpaceFor(m.roles, options);
    const std::vector<std::string> active = activeNames(m.original->uniforms());

    m.fsReading = glsl::readStage(Stage::Fragment, pair.fragmentText, pair.fragmentName);
    m.vsReading = glsl::readStage(Stage::Vertex, pair.vertexText, pair.vertexName);
    GLint drawBuffers = 0;
    glGetIntegerv(GL_MAX_DRAW_BUFFERS, &drawBuffers);
    // Location 0 the student's colour, the last one the fragment's facts.
    for (int slots : {std::min(8, int(drawBuffers)) - 2, 2}) {
        m.fsCopy = glsl::instrumentFragment(m.fsReading, pair.fragmentText, slots, active,
                                            pair.vertexText);
        if (!m.fsCopy.ok)
            break;
        // The vertex stage as written, with the triangle's index for the fragment's facts.
        const Instrumented indexed =
            glsl::withTriangleIndex(m.vsReading, pair.vertexText, m.fsCopy.triangle);
        if (!indexed.ok) {
            m.fsCopy.ok = false;
            m.fsCopy.why = "the vertex stage could not be read (" + indexed.why + ")";
            break;
        }
        try {
            m.fragment = std::make_unique<StudentRenderer>(
                ProgramSource{{{pair.vertexName, indexed.text}},
                              {{pair.fragmentName + " (traced)", m.fsCopy.text}}});
            m.fragment->drawTrianglesApart();
            break;
        } catch (const GlError& e) {
            m.notes.push_back(std::string("the fragment stage's traced copy does not link (") +
                              std::to_string(slots) + " outputs): " + e.what());
        }
    }
    if (!m.fsCopy.ok)
        m.notes.push_back("the fragment stage is not traced: " + m.fsCopy.why);
    for (int slots : {15, 7, 3}) {
        m.vsCopy = glsl::instrumentVertex(m.vsReading, pair.vertexText, slots, active);
        if (!m.vsCopy.ok)
            break;
        try {
            m.vertex = std::make_unique<StudentRenderer>(
                ProgramSource{{{pair.vertexName + " (traced)", m.vsCopy.text}},
                              {{pair.fragmentName, pair.fragmentText}}},
                StudentRenderer::Culling::Off, m.vsCopy.outputs);
            break;
        } catch (const GlError& e) {
            m.notes.push_back(std::string("the vertex stage's traced copy does not link (") +
                              std::to_string(slots) + " outputs): " + e.what());
        }
    }
    if (!m.vsCopy.ok)
        m.notes.push_back("the vertex stage is not traced: " + m.vsCopy.why);
}

Tracer::~Tracer() = default;

const Interface& Tracer::interface() const {
    return impl_->roles;
}

const glsl::StageReading& Tracer::fragmentReading() const {
    return impl_->fsReading;
}

const glsl::StageReading& Tracer::vertexReading() const {
    return impl_->vsReading;
}

Image Tracer::render(const Scene& scene) {
    return impl_->original->render(scene, impl_->roles, impl_->space);
}

PixelTrace Tracer::trace(const Scene& scene, int x, int y) {
    Impl& m = *impl_;
    const int w = scene.image.width, h = scene.image.height;
    if (x < 0 || y < 0 || x >= w || y >= h)
        throw UsageError("pixel " + std::to_string(x) + "," + std::to_string(y) +
                         " is outside the " + std::to_string(w) + "x" + std::to_string(h) +
                         " image");
    const auto start = std::chrono::steady_clock::now();
    PixelTrace t;
    t.x = x;
    t.y = y;
    t.fragment.reading = m.fsReading;
    t.fragment.notes = m.notes;
    for (StageTrace& v : t.vertex)
        v.reading = m.vsReading;

    const Image image = m.original->render(scene, m.roles, m.space);
    const glm::u8vec4 bytes = image.at(x, y);
    t.drawnBytes = {bytes.r, bytes.g, bytes.b, bytes.a};
    t.drawn = m.original->drawPixel(scene, m.roles, m.space, x, y, 1, {}, "")[0];
    if (!m.fragment) {
        t.mismatch = "not traced";
        return t;
    }

    // The fragment stage: windows of `slots` events, ids then values.
    const Instrumented& fc = m.fsCopy;
    const int outputs = fc.slots + 2;
    std::vector<Event> events;
    int total = 1;
    glm::vec4 where(0.0f), colour(0.0f);
    for (int first = 0; first < total; first += fc.slots) {
        const std::vector<glm::vec4> ids =
            m.fragment->drawPixel(scene, m.roles, m.space, x, y, outputs,
                                  {{fc.first, {first}}, {fc.mode, {1}}}, fc.object);
        const std::vector<glm::vec4> values =
            m.fragment->drawPixel(scene, m.roles, m.space, x, y, outputs,
                                  {{fc.first, {first}}, {fc.mode, {0}}}, fc.object);
        where = ids[std::size_t(fc.slots + 1)];
        colour = values[0];
        if (where.w != 1.0f)
            break; // no fragment of the program here
        total = int(where.z);
        for (int s = 0; s < fc.slots && first + s < total; ++s) {
            const glm::vec4 id = ids[std::size_t(s + 1)];
            events.push_back({int(id.x), int(id.y), int(id.z), values[std::size_t(s + 1)]});
        }
    }
    t.covered = where.w == 1.0f;
    t.fragment.events = int(events.size());
    if (!t.covered) {
        t.matches = true; // nothing drawn, nothing traced: the background
        for (int c = 0; c < 4; ++c)
            t.matches = t.matches && t.drawnBytes[std::size_t(c)] ==
                                         toByte(c < 3 ? scene.image.background[c] : 1.0f);
        t.mismatch = t.matches ? "" : "the background differs";
        t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return t;
    }
    t.triangle = std::uint32_t(where.x);
    t.object = std::size_t(where.y);
    assemble(events, fc, m.fsReading, t.fragment);

    // The traced colour: the output's last value.
    const TracedValue* last = nullptr;
    for (const TracedValue& v : t.fragment.values)
        if (v.variable >= 0 &&
            m.fsReading.variables[std::size_t(v.variable)].storage == Storage::Out)
            last = &v;
    if (last) {
        t.outputComponents = int(last->components.size());
        for (std::size_t c = 0; c < last->components.size() && c < 4; ++c)
            t.traced[int(c)] = last->components[c];
    }
    std::string differs;
    for (int c = 0; c < t.outputComponents; ++c) {
        if (!sameBits(colour[c], t.drawn[c]))
            differs += " the traced copy's own colour[" + std::to_string(c) + "] is " +
                       std::to_string(colour[c]) + ", the program's " + std::to_string(t.drawn[c]) +
                       ";";
        if (!last || !sameBits(t.traced[c], t.drawn[c]))
            differs += std::string(" the traced ") + (last ? last->name : "colour") + "[" +
                       std::to_string(c) + "] is " + std::to_string(t.traced[c]) + ", drawn " +
                       std::to_string(t.drawn[c]) + ";";
        if (toByte(t.drawn[c]) != t.drawnBytes[std::size_t(c)])
            differs += " byte " + std::to_string(c) + " of the image is " +
                       std::to_string(t.drawnBytes[std::size_t(c)]) + ", of the float colour " +
                       std::to_string(toByte(t.drawn[c])) + ";";
    }
    t.matches = last != nullptr && differs.empty();
    t.mismatch = last ? differs : "the colour output is not traced";

    // The vertex stage at the triangle's three corners.
    const Mesh& mesh = scene.objects.at(t.object).mesh;
    if (std::size_t(t.triangle) * 3 + 2 < mesh.indices.size())
        for (int k = 0; k < 3; ++k)
            t.vertices[std::size_t(k)] = mesh.indices[std::size_t(t.triangle) * 3 + std::size_t(k)];
    if (m.vertex) {
        const Instrumented& vc = m.vsCopy;
        const int per = vc.slots + 1;
        std::array<std::vector<Event>, 3> vevents;
        std::array<int, 3> vtotal{1, 1, 1};
        for (int first = 0; first < *std::max_element(vtotal.begin(), vtotal.end());
             first += vc.slots) {
            const auto ids =
                m.vertex->feedbackVertices(scene, m.roles, m.space, t.object, t.vertices, per,
                                           {{vc.first, {first}}, {vc.mode, {1}}});
            const auto values =
                m.vertex->feedbackVertices(scene, m.roles, m.space, t.object, t.vertices, per,
                                           {{vc.first, {first}}, {vc.mode, {0}}});
            for (int k = 0; k < 3; ++k) {
                const std::size_t base = std::size_t(k * per);
                vtotal[std::size_t(k)] = int(ids[base + std::size_t(vc.slots)].x);

                for (int s = 0; s < vc.slots && first + s < vtotal[std::size_t(k)]; ++s) {
                    const glm::vec4 id = ids[base + std::size_t(s)];
                    vevents[std::size_t(k)].push_back(
                        {int(id.x), int(id.y), int(id.z), values[base + std::size_t(s)]});
                }
            }
        }
        for (int k = 0; k < 3; ++k) {
            t.vertex[std::size_t(k)].events = int(vevents[std::size_t(k)].size());
            assemble(vevents[std::size_t(k)], vc, m.vsReading, t.vertex[std::size_t(k)]);
        }
    }

    // The reference's quantities: per fragment (llum's phong) and per vertex (gouraud).
    Scene ref = scene;
    ref.shading = Shading::Phong;
    const PixelExplanation pe = explainPixel(ref, x, y);
    ref.shading = Shading::Gouraud;
    const PixelExplanation ve = explainPixel(ref, x, y);
    const glm::mat4 view = scene.camera.view();
    const glm::mat4 proj = scene.camera.proj(float(w) / float(h));
    auto modelAt = [&](std::size_t object, const std::array<std::uint32_t, 3>& corners,
                       const glm::vec3& weights) {
        Model m;
        const Mesh& mm = scene.objects.at(object).mesh;
        m.transform = scene.objects.at(object).transform;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = corners[std::size_t(k)];
            if (i < mm.positions.size())
                m.position += weights[k] * mm.positions[i];
            if (i < mm.normals.size())
                m.normal += weights[k] * mm.normals[i];
        }
        return m;
    };
    // What llum gives the stage is named by its role, not by a value that may equal another
    // (If white and ks white): `If` is the light's colour however its value reads.
    auto roleNames = [&](StageTrace& st) {
        for (TracedValue& v : st.values) {
            if (v.statement >= 0)
                continue;
            for (const RoleBinding& b : m.roles.bound) {
                const std::string name = b.variable.name.substr(0, b.variable.name.find('['));
                if (name == v.name && b.role != "vertex" && b.role != "normal") {
                    static const std::map<std::string, std::string> label = {
                        {"matamb", "ka"},
                        {"matdiff", "kd"},
                        {"matspec", "ks"},
                        {"matshin", "shininess"},
                        {"If", "If (the light's colour)"},
                        {"Ia", "Ia (the ambient light)"}};
                    const auto l = label.find(b.role);
                    v.matches = b.role == "posFocus"
                                    ? std::string("the light's position, as llum gives it (") +
                                          (m.space == LightSpace::Eye ? "SCO)" : "SCA)")
                                : l != label.end() ? l->second
                                                   : b.role;
                    v.matchError = 0.0;
                }
            }
        }
    };
    if (pe.hit) {
        Quantities fq;
        addPoint(fq, pe.fragment, scene, view, proj, &pe.interpolatedNormal);
        Mistakes mq;
        addMistakes(mq, pe.fragment, scene, view,
                    modelAt(pe.object, pe.vertices, pe.perspectiveWeights), m.space);
        // The same quantities at the next pixel across and down (on the same object), for a
        // rasteriser of a coarser grid (slackOf).
        std::vector<Quantities> nq;
        std::vector<Mistakes> nm;
        for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}})
            for (int sign : {1, -1}) {
                if (m.subpixelBits >= 8)
                    break;
                const int nx = x + sign * dx, ny = y + sign * dy;
                if (nx < 0 || ny < 0 || nx >= w || ny >= h)
                    continue;
                ref.shading = Shading::Phong;
                const PixelExplanation n = explainPixel(ref, nx, ny);
                if (!n.hit || n.object != pe.object)
                    continue;
                nq.emplace_back();
                addPoint(nq.back(), n.fragment, scene, view, proj, &n.interpolatedNormal);
                nm.emplace_back();
                addMistakes(nm.back(), n.fragment, scene, view,
                            modelAt(n.object, n.vertices, n.perspectiveWeights), m.space);
                break;
            }
        const std::vector<double> fs = slackOf(
            fq, nq.empty() ? nullptr : &nq[0], nq.size() < 2 ? nullptr : &nq[1], m.subpixelBits,
            [](const auto& e) -> const auto& { return e.second; });
        const std::vector<double> ms = slackOf(
            mq, nm.empty() ? nullptr : &nm[0], nm.size() < 2 ? nullptr : &nm[1], m.subpixelBits,
            [](const auto& e) -> const auto& { return e.second.second; });
        for (TracedValue& v : t.fragment.values) {
            name(v, fq, fs);
            nameMistake(v, mq, ms);
        }
        roleNames(t.fragment);
        t.reference = pe.color;
        t.colourMistakes = colourMistakes(pe.fragment, scene);
        t.colourFacts = colourFacts(pe.fragment, scene, view,
                                    modelAt(pe.object, pe.vertices, pe.perspectiveWeights));
        t.normalReference = v3(pe.fragment.normal);
    }
    if (ve.hit)
        for (int k = 0; k < 3; ++k) {
            // The corner of the explanation that is this mesh index.
            for (int e = 0; e < 3; ++e)
                if (ve.vertices[std::size_t(e)] == t.vertices[std::size_t(k)]) {
                    Quantities vq;
                    addPoint(vq, ve.vertexLighting[std::size_t(e)], scene, view, proj, nullptr);
                    Mistakes mq;
                    glm::vec3 corner(0.0f);
                    corner[e] = 1.0f;
                    addMistakes(mq, ve.vertexLighting[std::size_t(e)], scene, view,
                                modelAt(ve.object, ve.vertices, corner), m.space);
                    for (TracedValue& v : t.vertex[std::size_t(k)].values) {
                        name(v, vq);
                        nameMistake(v, mq);
                    }
                    roleNames(t.vertex[std::size_t(k)]);
                    t.vertexReference[std::size_t(k)] = ve.vertexLighting[std::size_t(e)].total;
                    t.vertexColourMistakes[std::size_t(k)] =
                        colourMistakes(ve.vertexLighting[std::size_t(e)], scene);
                    t.vertexColourFacts[std::size_t(k)] =
                        colourFacts(ve.vertexLighting[std::size_t(e)], scene, view,
                                    modelAt(ve.object, ve.vertices, corner));
                }
        }

    // The first departure: where the colour is not the reference's, the first value on the
    // way (not an input, not a constant, not a matrix) that equals none of its quantities.
    bool sameColour = pe.hit;
    for (int c = 0; c < 3 && sameColour; ++c)
        sameColour = std::abs(int(toByte(t.traced[c])) - int(toByte(pe.color[c]))) <= 2;
    if (!sameColour) {
        auto departs = [](const StageTrace& s) -> int {
            for (std::size_t i = 0; i < s.values.size(); ++i) {
                const TracedValue& v = s.values[i];
                if (v.statement < 0 || !v.matches.empty() || v.components.size() > 4)
                    continue;
                const glsl::Statement& st = s.reading.statements[std::size_t(v.statement)];
                if (st.reads.empty())
                    continue; // a constant
                if (v.variable >= 0 && s.reading.variables[std::size_t(v.variable)].type.basic !=
                                           glsl::Type::Basic::Float)
                    continue;
                return int(i);
            }
            return -1;
        };
        if (const int d = departs(t.vertex[0]); d >= 0) {
            t.departure = d;
            t.departureStage = "vertex";
        } else if (const int f = departs(t.fragment); f >= 0) {
            t.departure = f;
            t.departureStage = "fragment";
        }
    }
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return t;
}

PixelTrace tracePixel(const ShaderPair& pair, const CheckOptions& options, const Scene& scene,
                      int x, int y) {
    gl::HeadlessContext context;
    Tracer tracer(pair, options);
    return tracer.trace(scene, x, y);
}

WatchImage Tracer::watch(const Scene& scene, const std::string& name, int line, bool reference) {
    Impl& m = *impl_;
    if (!m.fragment)
        throw Error("the fragment stage cannot be watched: " +
                    (m.notes.empty() ? std::string("not traced") : m.notes.back()));
    const Instrumented& fc = m.fsCopy;
    const StageReading& r = m.fsReading;
    // Each site that takes the variable (at that line): the part where it starts.
    std::vector<int> parts(fc.sites.size(), -1);
    glsl::Type type;
    bool found = false;
    std::vector<std::string> names;
    for (std::size_t s = 0; s < fc.sites.size(); ++s) {
        const glsl::TraceSite& site = fc.sites[s];
        for (std::size_t k = 0; k < site.variables.size(); ++k) {
            const int v = site.variables[k];
            if (v < 0)
                continue;
            const glsl::Variable& var = r.variables[std::size_t(v)];
            names.push_back(var.name);
            const int at =
                site.statement >= 0 ? r.statements[std::size_t(site.statement)].line : var.line;
            if (var.name != name || (line > 0 && at != line) || var.type.chunks() != 1)
                continue;
            parts[s] = site.firstChunk(k);
            type = var.type;
            found = true;
        }
    }
    if (!found) {
        std::sort(names.begin(), names.end());
        names.erase(std::unique(names.begin(), names.end()), names.end());
        std::string list;
        for (const std::string& n : names)
            list += (list.empty() ? "" : ", ") + n;
        throw UsageError("--watch " + name + (line > 0 ? "@" + std::to_string(line) : "") +
                         ": no scalar or vector of that name is assigned there in " +
                         m.pair.fragmentName + " (its variables: " + list + ")");
    }
    const int w = scene.image.width, h = scene.image.height;
    const auto out =
        m.fragment->drawFloat(scene, m.roles, m.space, fc.slots + 2,
                              {{fc.mode, {2}}, {fc.watch, parts}}, fc.object, {1, fc.slots + 1});
    WatchImage wi;
    wi.what = name + " (" + type.name + "), " +
              (line > 0 ? "frag:" + std::to_string(line) : std::string("its last value"));
    wi.vector = type.rows > 1;
    wi.values = out[0];
    wi.image = Image(w, h);
    float low = INFINITY, high = -INFINITY;
    for (std::size_t i = 0; i < wi.values.size(); ++i) {
        if (out[1][i].w != 1.0f) {
            wi.values[i] = glm::vec4(NAN);
            continue;
        }
        ++wi.covered;
        low = std::min(low, wi.values[i].x);
        high = std::max(high, wi.values[i].x);
    }
    wi.low = wi.covered ? low : 0.0f;
    wi.high = wi.covered ? high : 0.0f;
    // A scalar's ramp: dark blue, blue, green, yellow, white.
    auto ramp = [](float t) {
        static const glm::vec3 stops[] = {{0.05f, 0.05f, 0.3f},
                                          {0.1f, 0.35f, 0.9f},
                                          {0.1f, 0.75f, 0.3f},
                                          {0.95f, 0.85f, 0.1f},
                                          {1.0f, 1.0f, 1.0f}};
        t = std::clamp(t, 0.0f, 1.0f) * 4.0f;
        const int i = std::min(3, int(t));
        return glm::mix(stops[i], stops[i + 1], t - float(i));
    };
    // Values to false colour, with the legend written into the image.
    auto paint = [&](const std::vector<glm::vec4>& values, int rows, const std::string& label) {
        Image image(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const glm::vec4 v = values[std::size_t(y) * std::size_t(w) + std::size_t(x)];
                glm::vec3 c(0.15f);
                if (!std::isnan(v.x)) {
                    if (wi.vector)
                        c = glm::clamp((glm::vec3(v.x, v.y, rows > 2 ? v.z : 0.0f) + 1.0f) / 2.0f,
                                       0.0f, 1.0f);
                    else
                        c = ramp(wi.high > wi.low ? (v.x - wi.low) / (wi.high - wi.low) : 0.5f);
                }
                image.set(x, y, glm::u8vec4(glm::round(c * 255.0f), 255));
            }
        const BitmapFont font(1);
        char text[200];
        if (wi.vector) {
            std::snprintf(text, sizeof text, "%s: (x,y,z) as ((x+1)/2, (y+1)/2, (z+1)/2)",
                          label.c_str());
        } else {
            std::snprintf(text, sizeof text, "%s: %.4g .. %.4g", label.c_str(), double(wi.low),
                          double(wi.high));
            const int barW = std::min(w - 8, 128), barY = h - 14;
            for (int x = 0; x < barW; ++x)
                for (int y = barY; y < barY + 6 && y >= 0; ++y)
                    image.set(
                        4 + x, y,
                        glm::u8vec4(glm::round(ramp(float(x) / float(barW - 1)) * 255.0f), 255));
        }
        font.draw(image, 4, 4, text, glm::vec3(1.0f));
        return image;
    };
    wi.image = paint(wi.values, type.rows, name);

    // The reference's quantity the variable equals at the covered pixel nearest the centre,
    // by llum's own pipeline over the image (a grid of at most 64 x 64 samples, each filling
    // its cell).
    int cx = -1, cy = -1;
    double best = 1e30;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (!std::isnan(wi.values[std::size_t(y) * std::size_t(w) + std::size_t(x)].x)) {
                const double d = std::hypot(x - w / 2.0, y - h / 2.0);
                if (d < best) {
                    best = d;
                    cx = x;
                    cy = y;
                }
            }
    if (cx >= 0 && reference) {
        const PixelTrace t = trace(scene, cx, cy);
        const TracedValue* at = nullptr;
        for (const TracedValue& v : t.fragment.values)
            if (v.name == name && (line == 0 || v.line == line))
                at = &v;
        std::string label = at ? at->matches : "";
        if (const auto xyz = label.find(" (xyz)"); xyz != std::string::npos)
            label = label.substr(0, xyz);
        Scene ref = scene;
        ref.shading = Shading::Phong;
        const glm::mat4 view = scene.camera.view();
        const glm::mat4 proj = scene.camera.proj(float(w) / float(h));
        const int step = std::max(1, int(std::ceil(std::sqrt(double(w) * h / 4096.0))));
        std::vector<glm::vec4> refValues(wi.values.size(), glm::vec4(NAN));
        bool found = false;
        for (int y0 = 0; y0 < h && !label.empty(); y0 += step)
            for (int x0 = 0; x0 < w; x0 += step) {
                const int sx = std::min(w - 1, x0 + step / 2), sy = std::min(h - 1, y0 + step / 2);
                const PixelExplanation e = explainPixel(ref, sx, sy);
                if (!e.hit)
                    continue;
                Quantities q;
                addPoint(q, e.fragment, scene, view, proj, &e.interpolatedNormal);
                for (const auto& [l, c] : q)
                    if (l == label) {
                        glm::vec4 v(0.0f);
                        for (std::size_t i = 0; i < c.size() && i < 4; ++i)
                            v[int(i)] = c[i];
                        for (int y = y0; y < std::min(h, y0 + step); ++y)
                            for (int x = x0; x < std::min(w, x0 + step); ++x)
                                refValues[std::size_t(y) * std::size_t(w) + std::size_t(x)] = v;
                        found = true;
                        break;
                    }
            }
        if (found) {
            wi.referenceName = label;
            wi.reference = paint(refValues, 3, "reference " + label);
        }
    }
    return wi;
}

Image WatchImage::sideBySide() const {
    if (reference.width == 0)
        return image;
    Image out(image.width * 2 + 4, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            out.set(x, y, image.at(x, y));
            out.set(image.width + 4 + x, y, reference.at(x, y));
        }
        for (int x = image.width; x < image.width + 4; ++x)
            out.set(x, y, glm::u8vec4(255));
    }
    return out;
}

WatchImage watchVariable(const ShaderPair& pair, const CheckOptions& options, const Scene& scene,
                         const std::string& spec, bool reference) {
    std::string name = spec;
    int line = 0;
    if (const auto at = spec.find('@'); at != std::string::npos) {
        name = spec.substr(0, at);
        char end = 0;
        if (std::sscanf(spec.c_str() + at + 1, "%d%c", &line, &end) != 1 || line < 1)
            throw UsageError("--watch takes NAME or NAME@LINE, got \"" + spec + "\"");
    }
    gl::HeadlessContext context;
    Tracer tracer(pair, options);
    return tracer.watch(scene, name, line, reference);
}

Image renderStudent(const ShaderPair& pair, const CheckOptions& options, const Scene& scene) {
    gl::HeadlessContext context;
    Tracer tracer(pair, options);
    return tracer.render(scene);
}

} // namespace llum::check
