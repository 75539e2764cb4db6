// What a shader fixes instead of taking a uniform (a `const` ambient, light colour or light
// position) is read back by rendering calibration quads once and fitting, so the remaining
// probes can run against a reference lit the same way.
#include "CheckInternal.h"

#include "llum/SceneLoader.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace llum::check {

namespace {

// The camera of calibration image 1 is moved sideways by this much: a light fixed in the
// world moves in SCO by minus it, one fixed in SCO does not.
const glm::vec3 SHIFT{0.8f, 0.3f, 0.0f};
constexpr int CALIBRATION_SIZE = 128;
constexpr float QUAD_SCALE = 4.0f; // the quad fills the view from z = 3

Scene calibration(const Material& m, glm::vec3 light, glm::vec3 cameraShift) {
    Scene s;
    s.image.width = s.image.height = CALIBRATION_SIZE;
    s.camera.eye += cameraShift;
    s.camera.target += cameraShift;
    Light l;
    l.position = light;
    s.lights.push_back(l);
    Object o;
    o.spec.primitive = Primitive::Quad;
    // Fine cells: a per-vertex shader samples N.L nearly per pixel too.
    o.spec.subdivisions = 64;
    o.spec.material = m;
    o.transform = glm::scale(glm::mat4(1.0f), glm::vec3(QUAD_SCALE));
    buildObject(o);
    s.objects.push_back(std::move(o));
    return s;
}

glm::vec3 centre(const Image& img) {
    const glm::u8vec4 c = img.at(img.width / 2, img.height / 2);
    return glm::vec3(c.r, c.g, c.b) / 255.0f;
}

std::string vecText(glm::vec3 v) {
    char b[64];
    std::snprintf(b, sizeof b, "(%.3f, %.3f, %.3f)", v.x, v.y, v.z);
    return b;
}

struct Sample {
    glm::vec3 P; // in SCO
    float cosine;
};

// The lit pixels of a diffuse-only quad face on at z = -3 in SCO: N.L per pixel.
std::vector<Sample> samples(const Image& img, const Camera& camera) {
    const float t = std::tan(glm::radians(camera.fovy) / 2.0f) * 3.0f;
    std::vector<Sample> out;
    for (int y = 0; y < img.height; y += 2)
        for (int x = 0; x < img.width; x += 2) {
            const int g = img.at(x, y).g;
            if (g < 3) // clamped at 0: says only that N.L <= 0
                continue;
            const float nx = (float(x) + 0.5f) / float(img.width) * 2.0f - 1.0f;
            const float ny = 1.0f - (float(y) + 0.5f) / float(img.height) * 2.0f;
            out.push_back({{nx * t, ny * t, -3.0f}, float(g) / 255.0f});
        }
    return out;
}

double cost(const std::vector<Sample>& s, glm::vec3 L) {
    double c = 0.0;
    for (const Sample& p : s) {
        const glm::vec3 d = L - p.P;
        const double e = double(d.z / glm::length(d)) - double(p.cosine);
        c += e * e;
    }
    return c;
}

// Coarse grid, then a shrinking pattern search: N.L alone pins the light down.
glm::vec3 fitLight(const std::vector<Sample>& s, double& rms) {
    glm::vec3 best(0.0f);
    double bestCost = std::numeric_limits<double>::infinity();
    for (float x = -6.0f; x <= 6.0f; x += 1.0f)
        for (float y = -6.0f; y <= 6.0f; y += 1.0f)
            for (float z = -2.5f; z <= 9.0f; z += 0.5f)
                if (const double c = cost(s, {x, y, z}); c < bestCost) {
                    bestCost = c;
                    best = {x, y, z};
                }
    for (float step = 0.5f; step > 1e-4f; step *= 0.5f)
        for (bool moved = true; moved;) {
            moved = false;
            for (int axis = 0; axis < 3; ++axis)
                for (float sign : {-1.0f, 1.0f}) {
                    glm::vec3 q = best;
                    q[axis] += sign * step;
                    if (const double c = cost(s, q); c < bestCost) {
                        bestCost = c;
                        best = q;
                        moved = true;
                    }
                }
        }
    rms = std::sqrt(bestCost / double(std::max<std::size_t>(s.size(), 1)));
    return best;
}

} // namespace

void fitFixed(const ProgramSource& student, const Interface& roles, const CheckOptions& options,
              std::vector<Probe>& probes, CheckReport& report) {
    const bool fitIa = !roles.find("Ia"), fitPos = !roles.find("posFocus"),
               fitIf = !roles.find("If");
    if (!fitIa && !fitPos && !fitIf)
        return;
    const Material ambientOnly{glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(0.0f), 0.0f};
    const Material diffuseOnly{glm::vec3(0.0f), glm::vec3(1.0f), glm::vec3(0.0f), 0.0f};
    const glm::vec3 atEye(0.0f, 0.0f, 3.0f);
    const std::vector<Scene> scenes = {calibration(ambientOnly, atEye, glm::vec3(0.0f)),
                                       calibration(diffuseOnly, atEye, glm::vec3(0.0f)),
                                       calibration(diffuseOnly, atEye + SHIFT, SHIFT)};
    std::shared_ptr<StudentRenderer> r;
    ChildJob job{
        int(scenes.size()),
        [&] {
            r = std::make_shared<StudentRenderer>(student);
            return std::string();
        },
        [&](int i) { return r->render(scenes[std::size_t(i)], roles, options.lightSpace); },
        {}};
    const ChildOutcome o = runInChildren(job, options.timeoutSeconds);
    for (const ChildImage& c : o.images)
        if (c.image.width == 0)
            return; // the probes will time out or crash on their own and say so
    if (fitIa) {
        const glm::vec3 ia = centre(o.images[0].image);
        for (Probe& p : probes)
            p.scene.ambient = ia;
        report.notes.push_back("no uniform for the ambient light (Ia): read back from the shader "
                               "as " +
                               vecText(ia) + ", used in llum's probes");
        if (ia == glm::vec3(0.0f))
            report.diagnoses.push_back(
                {"wrong-formula", 0.5, "the ambient light reads back as 0: no ambient term?"});
    }
    if (fitPos && fitIf) {
        for (Probe& p : probes)
            p.skip = "the light position and colour are both fixed in the shader: llum cannot "
                     "read them back apart";
        return;
    }
    if (fitIf) {
        const glm::vec3 c = centre(o.images[1].image); // the light at the eye: N.L = 1 there
        for (Probe& p : probes)
            for (Light& l : p.scene.lights)
                l.color = c;
        report.notes.push_back("no uniform for the light colour (If): read back from the shader "
                               "as " +
                               vecText(c) + ", used in llum's probes");
    }
    if (!fitPos)
        return;
    const Camera camera;
    double rms0 = 0.0, rms1 = 0.0;
    const std::vector<Sample> s0 = samples(o.images[1].image, camera),
                              s1 = samples(o.images[2].image, camera);
    if (s0.size() < 16 || s1.size() < 16) {
        for (Probe& p : probes)
            p.skip = "the light position is fixed in the shader (no uniform posFocus) and does "
                     "not light llum's calibration quad: it cannot be read back";
        return;
    }
    const glm::vec3 eye0 = fitLight(s0, rms0), eye1 = fitLight(s1, rms1);
    // Which moved with the camera: a light fixed in SCA shifts by -SHIFT in SCO.
    const bool world = glm::length(eye1 - (eye0 - SHIFT)) < glm::length(eye1 - eye0);
    const glm::vec3 world0 = eye0 + camera.eye;
    report.notes.push_back(
        "no uniform for the light position (posFocus): read back from the shader as " +
        (world ? vecText(world0) + " in SCA (fixed in the world)"
               : vecText(eye0) + " in SCO (it moves with the camera)") +
        ", fit error " + std::to_string(std::max(rms0, rms1)).substr(0, 6) +
        "; probes that need their own light are skipped");
    for (Probe& p : probes) {
        if (p.ownLight) {
            p.skip = "needs its own light position; the shader fixes it (no uniform posFocus)";
            continue;
        }
        const glm::mat4 toWorld = glm::inverse(p.scene.camera.view());
        const glm::vec3 pos = world ? world0 : glm::vec3(toWorld * glm::vec4(eye0, 1.0f));
        for (Light& l : p.scene.lights)
            l.position = pos;
    }
}

} // namespace llum::check
