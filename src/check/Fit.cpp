// What a shader fixes instead of taking a uniform (a `const` ambient, light colour or light
// position) is read back by rendering calibration quads of known geometry and material and
// fitting, so that the probes can run against a reference lit the same way. The same renders
// tell a light that contributes nothing (a false pass otherwise).
#include "CheckInternal.h"

#include "llum/scene/SceneLoader.h"

#include "llum/gl/GlApi.h" // libepoxy natively, OpenGL ES 3.0 in the page

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace llum::check {

namespace {

// The camera of the shifted image is moved sideways by this much: a point light fixed in the
// world moves in SCO by minus it, one fixed in SCO does not.
const glm::vec3 SHIFT{0.8f, 0.3f, 0.0f};
constexpr int CALIBRATION_SIZE = 128;
// The calibration quad's kd: under 1, so that a term counted twice does not saturate.
constexpr float CALIBRATION_KD = 0.5f;
// The diffuse quad lies at z = -3 in the world, 6 in front of the default camera (SCO z = -6),
// so that the course's lights (around the origin, or at the camera) are in front of it.
constexpr float QUAD_Z = -3.0f, QUAD_DEPTH = 6.0f, QUAD_SCALE = 8.0f; // fills the view
// Directional lights: the quad tilted by this much about x and y gives N.D for other N.
constexpr float TILT_DEGREES = 40.0f, ORBIT_DEGREES = 35.0f;
// A light this far from the eye (in SCO) is "at the camera", the course's camera light.
constexpr float AT_EYE = 0.3f;
// A light fitted nearer the eye than this is at the eye (the fit's error is a few thousandths).
constexpr float SNAP_TO_EYE = 0.03f;
// A directional light is drawn in llum's scenes as a point this far along its direction.
constexpr float FAR_AWAY = 1.0e4f;

enum Image_ { AMBIENT, FRONT, SHIFTED, ORBITED, TILT0, MOVED = TILT0 + 4, COUNT };

// MOVED is FRONT with llum's light moved by this much: a leftover uniform that looks like a
// light position (given the scene's) changes the image only if the shader lights with it.
const glm::vec3 MOVE{2.5f, 1.5f, -1.0f};

const glm::vec3 TILT_AXES[4] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};

Scene calibration(const Material& m, glm::vec3 light, const glm::mat4& quad) {
    Scene s;
    s.image.width = s.image.height = CALIBRATION_SIZE;
    Light l;
    l.position = light;
    s.lights.push_back(l);
    Object o;
    o.spec.primitive = Primitive::Quad;
    // Fine cells: a per-vertex shader samples N.L nearly per pixel too.
    o.spec.subdivisions = 64;
    o.spec.material = m;
    o.transform = quad * glm::scale(glm::mat4(1.0f), glm::vec3(QUAD_SCALE));
    buildObject(o);
    s.objects.push_back(std::move(o));
    return s;
}

std::vector<Scene> calibrationScenes() {
    const Material ambientOnly{glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(0.0f), 0.0f};
    const Material diffuseOnly{glm::vec3(0.0f), glm::vec3(CALIBRATION_KD), glm::vec3(0.0f), 0.0f};
    const Camera camera;
    const glm::vec3 atEye = camera.eye; // where a uniform posFocus is put: N.L = 1 at the centre
    const glm::mat4 at = glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, QUAD_Z});
    std::vector<Scene> s(COUNT);
    s[AMBIENT] = calibration(ambientOnly, atEye, at);
    s[FRONT] = calibration(diffuseOnly, atEye, at);
    s[SHIFTED] = calibration(diffuseOnly, atEye + SHIFT, at);
    s[SHIFTED].camera.eye += SHIFT;
    s[SHIFTED].camera.target += SHIFT;
    // Camera and quad orbited together: the same picture in SCO, unless the light is fixed
    // in the world (a directional light does not move under SHIFT).
    const glm::mat4 orbit =
        glm::rotate(glm::mat4(1.0f), glm::radians(ORBIT_DEGREES), glm::vec3(0, 1, 0));
    s[ORBITED] = calibration(diffuseOnly, atEye, at * orbit);
    s[ORBITED].camera.target = glm::vec3(at[3]);
    s[ORBITED].camera.eye = glm::vec3(at * orbit * glm::vec4(0.0f, 0.0f, QUAD_DEPTH, 1.0f));
    for (int k = 0; k < 4; ++k)
        s[TILT0 + k] = calibration(
            diffuseOnly, atEye,
            at * glm::rotate(glm::mat4(1.0f), glm::radians(TILT_DEGREES), TILT_AXES[k]));
    s[MOVED] = calibration(diffuseOnly, atEye + MOVE, at);
    return s;
}

glm::vec3 rgb(glm::u8vec4 c) {
    return glm::vec3(c.r, c.g, c.b) / 255.0f;
}

glm::vec3 centre(const Image& img) {
    return rgb(img.at(img.width / 2, img.height / 2));
}

std::string vecText(glm::vec3 v) {
    char b[64];
    std::snprintf(b, sizeof b, "(%.3f, %.3f, %.3f)", v.x, v.y, v.z);
    return b;
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4f", v);
    return b;
}

struct Sample {
    glm::vec3 P;     // in SCO
    glm::vec3 value; // the pixel, 0..1
};

// The lit, unsaturated pixels of the front quad (SCO z = -QUAD_DEPTH, N = +z).
std::vector<Sample> samples(const Image& img, const Camera& camera) {
    const float t = std::tan(glm::radians(camera.fovy) / 2.0f) * QUAD_DEPTH;
    std::vector<Sample> out;
    for (int y = 1; y < img.height; y += 3)
        for (int x = 1; x < img.width; x += 3) {
            const glm::u8vec4 c = img.at(x, y);
            const int hi = std::max({c.r, c.g, c.b});
            if (hi < 3 || hi == 255) // clamped: says only that the value is <= 0 or >= 1
                continue;
            const float nx = (float(x) + 0.5f) / float(img.width) * 2.0f - 1.0f;
            const float ny = 1.0f - (float(y) + 0.5f) / float(img.height) * 2.0f;
            out.push_back({{nx * t, ny * t, -QUAD_DEPTH}, rgb(c) / CALIBRATION_KD});
        }
    return out;
}

// Pixels the light reaches at all (saturated ones too).
int litPixels(const Image& img) {
    int n = 0;
    for (int y = 1; y < img.height; y += 3)
        for (int x = 1; x < img.width; x += 3) {
            const glm::u8vec4 c = img.at(x, y);
            n += std::max({c.r, c.g, c.b}) >= 3;
        }
    return n;
}

// The light read back from one image: its position in SCO and its colour, fitted jointly.
struct PointFit {
    glm::vec3 position{0.0f};
    glm::vec3 color{0.0f};
    double rms = 0.0;
};

// For a light at L, each pixel is colour * cos, cos = N.L; the best colour per channel is
// the least-squares one, in closed form, so only L is searched.
double pointCost(const std::vector<Sample>& s, glm::vec3 L, glm::vec3* color) {
    double ff = 0.0;
    glm::dvec3 gf(0.0), gg(0.0);
    for (const Sample& p : s) {
        const glm::vec3 d = L - p.P;
        const double f = std::max(0.0, double(d.z) / double(glm::length(d)));
        ff += f * f;
        gf += glm::dvec3(p.value) * f;
        gg += glm::dvec3(p.value) * glm::dvec3(p.value);
    }
    if (ff <= 0.0)
        return std::numeric_limits<double>::infinity();
    const glm::dvec3 c = gf / ff;
    if (color)
        *color = glm::vec3(c);
    const glm::dvec3 r = gg - gf * c; // sum of squared residuals per channel
    return r.x + r.y + r.z;
}

// Coarse grid, then a shrinking pattern search.
PointFit fitPoint(const std::vector<Sample>& s) {
    PointFit best;
    double bestCost = std::numeric_limits<double>::infinity();
    for (float x = -10.0f; x <= 10.0f; x += 1.0f)
        for (float y = -10.0f; y <= 10.0f; y += 1.0f)
            for (float z = -QUAD_DEPTH + 0.5f; z <= 10.0f; z += 0.5f)
                if (const double c = pointCost(s, {x, y, z}, nullptr); c < bestCost) {
                    bestCost = c;
                    best.position = {x, y, z};
                }
    for (float step = 0.5f; step > 1e-4f; step *= 0.5f)
        for (bool moved = true; moved;) {
            moved = false;
            for (int axis = 0; axis < 3; ++axis)
                for (float sign : {-1.0f, 1.0f}) {
                    glm::vec3 q = best.position;
                    q[axis] += sign * step;
                    if (q.z <= -QUAD_DEPTH)
                        continue;
                    if (const double c = pointCost(s, q, nullptr); c < bestCost) {
                        bestCost = c;
                        best.position = q;
                        moved = true;
                    }
                }
        }
    pointCost(s, best.position, &best.color);
    best.rms = std::sqrt(bestCost / double(3 * std::max<std::size_t>(s.size(), 1)));
    return best;
}

// A directional light lights a plane evenly: every pixel within two levels.
bool uniform(const std::vector<Sample>& s) {
    glm::vec3 lo(1.0f), hi(0.0f);
    for (const Sample& p : s) {
        lo = glm::min(lo, p.value);
        hi = glm::max(hi, p.value);
    }
    return !s.empty() && glm::all(glm::lessThanEqual(hi - lo, glm::vec3(2.5f / 255.0f)));
}

glm::vec3 meanValue(const Image& img) {
    glm::dvec3 sum(0.0);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            sum += glm::dvec3(rgb(img.at(x, y)));
    return glm::vec3(sum / double(img.width * img.height));
}

// Under a directional light each plane k is evenly lit, value_k = colour * max(0, N_k.D):
// the planes facing the light give colour * D by least squares, its length the colour.
bool fitDirectional(const std::vector<ChildImage>& images, glm::vec3& direction, glm::vec3& color) {
    glm::mat3 ata(0.0f);
    glm::vec3 atb(0.0f);
    int used = 0;
    glm::vec3 sumValue(0.0f);
    for (int k = -1; k < 4; ++k) {
        const Image& img = images[std::size_t(k < 0 ? FRONT : TILT0 + k)].image;
        // The quad's normal in SCO (the camera looks down -z at it).
        const glm::vec3 n =
            k < 0
                ? glm::vec3(0, 0, 1)
                : glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(TILT_DEGREES), TILT_AXES[k]) *
                            glm::vec4(0, 0, 1, 0));
        const glm::vec3 v = meanValue(img) / CALIBRATION_KD;
        const float lum = v.x + v.y + v.z;
        if (lum < 3.0f / 255.0f)
            continue; // facing away: says only that N.D <= 0
        ata += glm::outerProduct(n, n);
        atb += n * lum;
        sumValue += v / glm::max(lum, 1e-6f);
        ++used;
    }
    if (used < 3 || std::abs(glm::determinant(ata)) < 1e-4f)
        return false;
    const glm::vec3 cd = glm::inverse(ata) * atb; // (r + g + b) * D
    const float total = glm::length(cd);
    if (total <= 0.0f)
        return false;
    direction = cd / total;
    color = total * sumValue / float(used); // the channels' shares, scaled
    return true;
}

void skipAll(std::vector<Probe>& probes, const std::string& why) {
    for (Probe& p : probes)
        p.skip = why;
}

// A probe that needs its own light (close-light, light-behind) is moved to the light the
// shader fixes: its objects (and, for a light fixed in the world, its camera) are translated
// so that the light stands where the probe wants it. Returns false where that is impossible.
bool moveToLight(Probe& p, glm::vec3 lightWorld, glm::vec3 lightEye, bool world) {
    const glm::vec3 wanted = p.scene.lights.front().position;
    const glm::mat4 view = p.scene.camera.view();
    glm::vec3 delta;
    if (world) {
        delta = lightWorld - wanted;
        p.scene.camera.eye += delta;
        p.scene.camera.target += delta;
    } else {
        // The light moves with the camera: only the objects can move.
        const glm::vec3 wantedEye = glm::vec3(view * glm::vec4(wanted, 1.0f));
        delta = glm::mat3(glm::inverse(view)) * (lightEye - wantedEye);
        for (const Object& o : p.scene.objects) {
            const glm::vec3 centre = glm::vec3(view * o.transform[3]) + (lightEye - wantedEye);
            if (centre.z > -0.3f)
                return false; // it would be behind the camera
        }
    }
    for (Object& o : p.scene.objects)
        o.transform = glm::translate(glm::mat4(1.0f), delta) * o.transform;
    return true;
}

// A vector as the program spells it: (1, 2, 2), (0.8, 0.8, 0.8).
std::string exactText(glm::vec3 v) {
    char b[96];
    std::snprintf(b, sizeof b, "(%g, %g, %g)", double(v.x), double(v.y), double(v.z));
    return b;
}

// The lights the program fixes, as it has them (ProgramLights): each probe draws them, in SCA
// or moved with its camera as the program uses them; the probes that need a light of their own
// are moved to a single one, or skipped beside several.
void useProgramLights(const ProgramLights& fixed, bool colourFixed, const CheckOptions& options,
                      std::vector<Probe>& probes, CheckReport& report) {
    std::string positions;
    for (const ProgramLights::Position& p : fixed.positions)
        positions += (positions.empty() ? "" : ", ") + exactText(p.value);
    std::string names;
    for (const std::string& t : fixed.positionText)
        names += (names.empty() ? "" : ", ") + t;
    report.notes.push_back(
        "the light " + std::string(colourFixed ? "positions and colours are" : "positions are") +
        " constants in the shader, read from the program: " + names + " = " + positions +
        (colourFixed ? "; colour " + fixed.colourText + " = " + exactText(fixed.colours.front())
                     : std::string()) +
        "; llum's probes draw " +
        (fixed.positions.size() == 1
             ? std::string("that light")
             : "those " + std::to_string(fixed.positions.size()) + " lights"));
    const ProgramLights::Position& first = fixed.positions.front();
    FixedLight& f = report.fixedLight;
    f.fitted = true;
    f.world = first.world;
    f.atEye = !first.world && glm::length(first.value) < 1e-6f;
    f.position = {first.value.x, first.value.y, first.value.z};
    f.colorFitted = colourFixed;
    if (colourFixed)
        f.color = {fixed.colours.front().x, fixed.colours.front().y, fixed.colours.front().z};
    if (colourFixed && std::all_of(fixed.colours.begin(), fixed.colours.end(),
                                   [](glm::vec3 c) { return c == glm::vec3(0.0f); })) {
        report.diagnoses.push_back({"no-light", 1.0, "the light colour is 0 in the shader"});
        skipAll(probes, "the light contributes nothing (see no-light): nothing to compare");
        return;
    }
    // SPEC §5, as for a fitted light: only a light at the camera itself may stay in SCO.
    for (const ProgramLights::Position& p : fixed.positions) {
        const bool atEye = !p.world && glm::length(p.value) < 1e-6f;
        if (!atEye && p.world != (options.lightSpace == LightSpace::World)) {
            report.diagnoses.push_back(
                {"light-not-in-eye-space", 1.0,
                 std::string(p.file == "vertex" ? "vert:" : "frag:") + std::to_string(p.line) +
                     ": " + p.statement + ": " +
                     (p.world ? "the light in the shader is multiplied by view, but the "
                                "exercise gives it in SCO (--light-space eye): it must not be"
                              : "the light in the shader is used as given, in SCO: a light "
                                "given in SCA must be multiplied by view (--light-space eye if "
                                "the exercise gives it in SCO)"),
                 p.file, p.line});
            break;
        }
    }
    const std::size_t n = fixed.positions.size();
    for (Probe& p : probes) {
        if (p.ownLight && (n > 1 || p.scene.lights.size() != 1)) {
            if (n > 1) {
                p.skip = "needs lights of its own; the shader fixes its " + std::to_string(n) +
                         " lights";
                continue;
            }
            continue; // more lights than the shader has: skipped for the interface
        }
        if (p.ownLight && !moveToLight(p, first.value, first.value, first.world)) {
            p.skip = "needs a light behind the surface; the shader fixes the light at the "
                     "camera, where no surface in view can be lit from behind";
            continue;
        }
        const glm::mat4 toWorld = glm::inverse(p.scene.camera.view());
        const glm::vec3 colour = p.scene.lights.front().color;
        p.scene.lights.clear();
        for (std::size_t i = 0; i < n; ++i) {
            Light l;
            const ProgramLights::Position& q = fixed.positions[i];
            l.position = q.world ? q.value : glm::vec3(toWorld * glm::vec4(q.value, 1.0f));
            l.color = !colourFixed                ? colour
                      : fixed.colours.size() == n ? fixed.colours[i]
                                                  : fixed.colours.front();
            p.scene.lights.push_back(l);
        }
        p.programLights = true;
    }
}

} // namespace

void fitFixed(const ProgramSource& student, const Interface& roles, const CheckOptions& options,
              std::vector<Probe>& probes, CheckReport& report) {
    bool fitIa = !roles.find("Ia"), fitIf = !roles.find("If");
    bool fitPos = !roles.find("posFocus");
    // A leftover that looks like a light position is given the scene's (SPEC §5), one that
    // looks like the observer's the camera's, and neither (nor one --set gives) blocks the fit;
    // whether the shader lights with the position or with a constant beside it is told by
    // MOVED below.
    const UniformValue* scenePos = nullptr;
    for (const UniformValue& u : roles.values)
        if (u.scenePosition && !scenePos)
            scenePos = &u;
    auto takesScenePosition = [&](const ActiveVariable& v) {
        return std::any_of(roles.values.begin(), roles.values.end(), [&](const UniformValue& u) {
            return (u.scenePosition || u.sceneEye || u.fromSet) && u.name == v.name;
        });
    };
    // What the program fixes in its text is taken from it exactly: no calibration for it.
    const ProgramLights constants = programLights(student, roles);
    if (fitIa && constants.ambient) {
        for (Probe& p : probes)
            p.scene.ambient = *constants.ambient;
        report.notes.push_back("the ambient light (Ia) is a constant in the shader, read from "
                               "the program: " +
                               constants.ambientText + " = " + exactText(*constants.ambient) +
                               ", used in llum's probes");
        if (*constants.ambient == glm::vec3(0.0f))
            report.diagnoses.push_back(
                {"wrong-formula", 0.5, "the ambient light is 0 in the shader: no ambient term?"});
        fitIa = false;
    }
    if (fitPos && !scenePos && !constants.positions.empty() &&
        (!fitIf || !constants.colours.empty())) {
        useProgramLights(constants, fitIf, options, probes, report);
        fitPos = fitIf = false;
    } else if (fitIf && !fitPos && constants.colours.size() == 1) {
        for (Probe& p : probes)
            for (Light& l : p.scene.lights)
                l.color = constants.colours.front();
        report.notes.push_back("the light colour (If) is a constant in the shader, read from the "
                               "program: " +
                               constants.colourText + " = " + exactText(constants.colours.front()) +
                               ", used in llum's probes");
        fitIf = false;
        if (constants.colours.front() == glm::vec3(0.0f)) {
            report.diagnoses.push_back({"no-light", 1.0, "the light colour is 0 in the shader"});
            skipAll(probes, "the light contributes nothing (see no-light): nothing to compare");
            return;
        }
    }
    if (!fitIa && !fitIf && !fitPos)
        return;
    // A role with no uniform recognised, and an active uniform of its type left over: the
    // light is not a constant but a uniform llum could not name; fitting would read back
    // the value it was left at.
    // Only names that look like a light's: a leftover that scales a term (factorDifus)
    // gets its neutral value and the light is fitted under it.
    std::string leftover;
    for (const ActiveVariable& v : roles.leftover)
        if (lightLikeName(v.name) && !takesScenePosition(v) &&
            ((fitPos && (v.type == GL_FLOAT_VEC3 || v.type == GL_FLOAT_VEC4)) ||
             ((fitIf || fitIa) && v.type == GL_FLOAT_VEC3)))
            leftover += (leftover.empty() ? "" : ", ") + v.name + " (" + glslTypeName(v.type) + ")";
    if (!leftover.empty()) {
        std::string missing;
        for (const char* role : {"posFocus", "If", "Ia"})
            if (!roles.find(role))
                missing += (missing.empty() ? "" : ", ") + std::string(role);
        skipAll(probes, "no uniform recognised for " + missing +
                            "; left over, of the right type: " + leftover +
                            ": map them with --names");
        return;
    }
    const std::vector<Scene> scenes = calibrationScenes();
    std::shared_ptr<StudentRenderer> r;
    ChildJob job{
        int(scenes.size()),
        [&] {
            r = std::make_shared<StudentRenderer>(student);
            return std::string();
        },
        [&](int i) { return r->render(scenes[std::size_t(i)], roles, options.lightSpace); },
        {}};
    job.maxTimeouts = 1; // one missing image is enough to give up below
    const ChildOutcome o = runInChildren(job, options.timeoutSeconds);
    for (const ChildImage& c : o.images)
        if (c.status == ProbeStatus::Timeout) {
            for (Probe& p : probes)
                p.timedOut = "not drawn: the program timed out drawing llum's calibration (" +
                             c.reason + ")";
            return;
        }
    for (const ChildImage& c : o.images)
        if (c.image.width == 0)
            return; // the probes will crash on their own and say so
    if (fitPos && scenePos) {
        int most = 0;
        const Image &a = o.images[FRONT].image, &b = o.images[MOVED].image;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x)
                for (int c = 0; c < 3; ++c)
                    most = std::max(most, std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])));
        if (most > 3) {
            fitPos = false;
            report.notes.push_back("no uniform recognised for the light position; " +
                                   scenePos->name +
                                   ", given the scene's light position, moves the light: used "
                                   "as the light position");
        } else {
            report.notes.push_back(scenePos->name +
                                   ", given the scene's light position, does not move the light: "
                                   "the light is read back from the shader");
        }
    }
    if (fitIa) {
        const glm::vec3 ia = centre(o.images[AMBIENT].image);
        // An ambient of 0 is no ambient term (a uniform Ia the program never uses reads back
        // as 0 too): the probes keep their own ambient light, so that its absence shows.
        if (ia != glm::vec3(0.0f))
            for (Probe& p : probes)
                p.scene.ambient = ia;
        report.notes.push_back(
            "no uniform for the ambient light (Ia): read back from the shader as " + vecText(ia) +
            (ia == glm::vec3(0.0f) ? ": no ambient term? llum's probes keep their own ambient light"
                                   : ", used in llum's probes"));
        if (ia == glm::vec3(0.0f))
            report.diagnoses.push_back(
                {"wrong-formula", 0.5, "the ambient light reads back as 0: no ambient term?"});
    }

    const Camera camera;
    const std::vector<Sample> s0 = samples(o.images[FRONT].image, camera);
    // Zero light: a diffuse-only surface facing the camera, the light (where llum sets it) at
    // the eye, comes out black. Whatever the reason, this program must not pass.
    if (litPixels(o.images[FRONT].image) < 16) {
        report.diagnoses.push_back(
            {"no-light", 1.0,
             std::string("the light adds nothing to a diffuse surface facing it (kd = 0.5, "
                         "ka = ks = 0 renders black): ") +
                 (fitIf && !fitPos ? "its colour is 0 in the shader"
                  : fitPos         ? "its colour is 0, it is behind the surface, or the diffuse "
                                     "term is missing"
                                   : "the light colour or the diffuse term is not used")});
        skipAll(probes, "the light contributes nothing (see no-light): nothing to compare");
        return;
    }
    if (!fitPos && !fitIf)
        return;
    if (!fitPos) {
        // The light at the eye: N.L = 1 at the centre.
        const glm::vec3 c = centre(o.images[FRONT].image) / CALIBRATION_KD;
        for (Probe& p : probes)
            for (Light& l : p.scene.lights)
                l.color = c;
        report.notes.push_back("no uniform for the light colour (If): read back from the shader "
                               "as " +
                               vecText(c) + ", used in llum's probes");
        return;
    }

    // The position is fixed (and maybe the colour): position and colour fitted jointly.
    const std::vector<Sample> s1 = samples(o.images[SHIFTED].image, camera);
    glm::vec3 eye0(0.0f), color(0.0f), dir(0.0f);
    bool world = false, directional = false;
    double rms = 0.0;
    if (uniform(s0) && fitDirectional(o.images, dir, color)) {
        directional = true;
        // Camera and quad orbited together: the same image if D turns with the camera.
        const glm::vec3 a = meanValue(o.images[FRONT].image),
                        b = meanValue(o.images[ORBITED].image);
        world = glm::length(a - b) > 3.0f / 255.0f;
        eye0 = dir * FAR_AWAY;
    } else {
        if (s0.size() < 16 || s1.size() < 16) {
            skipAll(probes, "the light position is fixed in the shader and does not light "
                            "llum's calibration quad when the camera moves: it cannot be read "
                            "back");
            return;
        }
        const PointFit f0 = fitPoint(s0), f1 = fitPoint(s1);
        eye0 = f0.position;
        color = f0.color;
        rms = std::max(f0.rms, f1.rms);
        // Which moved with the camera: a light fixed in SCA shifts by -SHIFT in SCO.
        world = glm::length(f1.position - (f0.position - SHIFT)) <
                glm::length(f1.position - f0.position);
    }
    const bool atEye = !directional && glm::length(eye0) < AT_EYE;
    if (atEye)
        world = false;
    // Within the fit's noise of the eye (a few thousandths): the camera light itself, at the
    // SCO origin exactly (read as (0.003, -0.003, 0.005) it would fail close-light).
    if (atEye && glm::length(eye0) < SNAP_TO_EYE)
        eye0 = glm::vec3(0.0f);
    // SCA = the world of the default camera; a directional light in SCA turns with view.
    const glm::mat4 fromEye = glm::inverse(camera.view());
    const glm::vec3 world0 = directional ? glm::mat3(fromEye) * dir * FAR_AWAY
                                         : glm::vec3(fromEye * glm::vec4(eye0, 1.0f));

    std::string where =
        directional
            ? "a directional light towards " + vecText(world ? glm::mat3(fromEye) * dir : dir) +
                  (world ? " in SCA (fixed in the world)" : " in SCO (turns with the camera)")
        : atEye
            ? "a point light at the camera " + vecText(eye0) + " in SCO (the course's camera light)"
        : world ? "a point light at " + vecText(world0) + " in SCA (fixed in the world)"
                : "a point light at " + vecText(eye0) + " in SCO (it moves with the camera)";
    if (fitIf)
        where += ", colour " + vecText(color);
    report.notes.push_back(
        std::string("no uniform for the light ") + (fitIf ? "position and colour" : "position") +
        ": read back from renders of a diffuse quad (fitted jointly" +
        (directional ? "" : ", fit error " + num(rms)) + "): " + where + "; used in llum's probes");
    FixedLight& fixed = report.fixedLight;
    fixed.fitted = true;
    fixed.directional = directional;
    fixed.world = world;
    fixed.atEye = atEye;
    const glm::vec3 shown =
        directional ? (world ? glm::mat3(fromEye) * dir : dir) : (world ? world0 : eye0);
    fixed.position = {shown.x, shown.y, shown.z};
    fixed.colorFitted = fitIf;
    fixed.color = {color.x, color.y, color.z};
    fixed.fitError = rms;
    if (fitIf && color == glm::vec3(0.0f))
        report.diagnoses.push_back({"no-light", 1.0, "the light colour reads back as 0"});
    // SPEC §5: a light that stays with the camera is a mistake in world mode unless it is at
    // the eye itself; in eye mode a light fixed in the world is (multiplied by view again).
    if (!atEye && world != (options.lightSpace == LightSpace::World))
        report.diagnoses.push_back(
            {"light-not-in-eye-space", 1.0,
             world ? "the light in the shader is fixed in the world, but the exercise gives it "
                     "in SCO (--light-space eye): it must not be multiplied by view"
                   : "the light in the shader moves with the camera: a light given in SCA must "
                     "be multiplied by view (only a light at the camera itself may stay in SCO; "
                     "--light-space eye if the exercise gives it in SCO)"});

    for (Probe& p : probes) {
        if (p.ownLight && p.scene.lights.size() == 1) {
            if (directional) {
                p.skip = "needs a light close to the surface; the shader fixes a directional one";
                continue;
            }
            if (!moveToLight(p, world0, eye0, world)) {
                p.skip = "needs a light behind the surface; the shader fixes the light at the "
                         "camera, where no surface in view can be lit from behind";
                continue;
            }
        } else if (p.ownLight) {
            continue; // more lights than the shader has: skipped for the interface
        }
        const glm::mat4 toWorld = glm::inverse(p.scene.camera.view());
        const glm::vec3 pos = world         ? world0
                              : directional ? glm::mat3(toWorld) * dir * FAR_AWAY
                                            : glm::vec3(toWorld * glm::vec4(eye0, 1.0f));
        for (Light& l : p.scene.lights) {
            l.position = pos;
            if (fitIf)
                l.color = color;
        }
    }
}

} // namespace llum::check
