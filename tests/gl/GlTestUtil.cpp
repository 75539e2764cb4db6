#include "gl/GlTestUtil.h"

#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"
#include "llum/io/Png.h"

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <algorithm>
#include <cmath>

namespace llum::test {

GlRenderer& renderer() {
    static GlRenderer r;
    return r;
}

namespace {

std::vector<Image>& renderedInThisTest() {
    static std::vector<Image> images;
    return images;
}

class KeepImagesOfFailures : public testing::EmptyTestEventListener {
    void OnTestStart(const testing::TestInfo&) override { renderedInThisTest().clear(); }
    void OnTestEnd(const testing::TestInfo& info) override {
        if (!info.result()->Failed())
            return;
        const char* out = std::getenv("LLUM_TEST_OUT");
        const std::filesystem::path dir =
            std::filesystem::path(out ? out : LLUM_TEST_OUT_DIR) / "gl-failures";
        std::filesystem::create_directories(dir);
        int n = 0;
        for (const Image& img : renderedInThisTest()) {
            // Parameterised tests have '/' in their names.
            std::string name = std::string(info.test_suite_name()) + "." + info.name();
            std::replace(name.begin(), name.end(), '/', '_');
            const auto path = dir / (name + "-" + std::to_string(n++) + ".png");
            writePng(img, path);
            std::printf("rendered image kept: %s\n", path.string().c_str());
        }
    }
};

const bool registered = [] {
    testing::UnitTest::GetInstance()->listeners().Append(new KeepImagesOfFailures);
    return true;
}();

} // namespace

void expectNoGlError(const char* step) {
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
        ADD_FAILURE() << "OpenGL error 0x" << std::hex << e << " after " << step;
}

Image render(const Scene& scene) {
    (void)registered;
    GlRenderer& r = renderer();
    expectNoGlError("an earlier step"); // a test's own GL calls
    r.upload(scene);
    expectNoGlError("upload");
    r.draw(scene);
    expectNoGlError("draw");
    Image img = r.readback();
    expectNoGlError("readback");
    renderedInThisTest().push_back(img);
    return img;
}

glm::vec3 specFormula(const glm::vec3& P, const glm::vec3& N, const Material& m,
                      const glm::vec3& Ia, const std::vector<TestLight>& lights, bool blinn) {
    glm::vec3 I = Ia * m.ambient;
    const glm::vec3 v = glm::normalize(-P);
    for (const TestLight& l : lights) {
        glm::vec3 toL = l.position.w == 0 ? glm::vec3(l.position) : glm::vec3(l.position) - P;
        const float d = std::sqrt(toL.x * toL.x + toL.y * toL.y + toL.z * toL.z);
        const glm::vec3 L = toL / d;
        const float att =
            l.position.w == 0
                ? 1.0f
                : 1.0f / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
        const float NL = N.x * L.x + N.y * L.y + N.z * L.z;
        I += att * l.color * m.diffuse * std::max(0.0f, NL);
        if (NL > 0 && m.shininess > 0) {
            float s;
            if (blinn) {
                s = glm::dot(N, glm::normalize(L + v));
            } else {
                const glm::vec3 R = 2.0f * NL * N - L;
                s = R.x * v.x + R.y * v.y + R.z * v.z;
            }
            I += att * l.color * m.specular * std::pow(std::max(0.0f, s), m.shininess);
        }
    }
    return I;
}

std::vector<TestLight> lightsInEye(const Scene& scene) {
    const glm::mat4 view = glm::lookAt(scene.camera.eye, scene.camera.target, scene.camera.up);
    std::vector<TestLight> out;
    for (const Light& l : scene.lights) {
        TestLight t;
        t.color = l.color;
        t.attenuation = l.attenuation;
        if (l.directional) {
            glm::vec3 d = l.space == Space::World ? glm::mat3(view) * l.direction : l.direction;
            t.position = glm::vec4(glm::normalize(d), 0);
        } else {
            t.position = l.space == Space::World ? view * glm::vec4(l.position, 1)
                                                 : glm::vec4(l.position, 1);
        }
        out.push_back(t);
    }
    return out;
}

glm::ivec3 to8bit(const glm::vec3& c) {
    auto q = [](float v) { return int(std::lround(255.0 * std::clamp(double(v), 0.0, 1.0))); };
    return {q(c.r), q(c.g), q(c.b)};
}

Ray pixelRay(const Scene& scene, int x, int y) {
    const float aspect = float(scene.image.width) / float(scene.image.height);
    const Camera& c = scene.camera;
    const glm::mat4 view = glm::lookAt(c.eye, c.target, c.up);
    const glm::mat4 proj = c.projection == Projection::Perspective
                               ? glm::perspective(glm::radians(c.fovy), aspect, c.near, c.far)
                               : glm::ortho(-c.height * aspect / 2, c.height * aspect / 2,
                                            -c.height / 2, c.height / 2, c.near, c.far);
    const glm::mat4 inv = glm::inverse(proj * view);
    const float nx = 2.0f * (float(x) + 0.5f) / float(scene.image.width) - 1.0f;
    const float ny = 1.0f - 2.0f * (float(y) + 0.5f) / float(scene.image.height);
    glm::vec4 a = inv * glm::vec4(nx, ny, -1, 1);
    glm::vec4 b = inv * glm::vec4(nx, ny, 1, 1);
    const glm::vec3 pa = glm::vec3(a) / a.w, pb = glm::vec3(b) / b.w;
    return {pa, glm::normalize(pb - pa)};
}

glm::vec3 quadWorldNormal(const Object& quad) {
    const glm::mat3 m(quad.transform);
    return glm::normalize(glm::cross(m * glm::vec3(1, 0, 0), m * glm::vec3(0, 1, 0)));
}

bool hitQuad(const Scene& scene, const Object& quad, int x, int y, QuadHit& hit) {
    const Ray r = pixelRay(scene, x, y);
    const glm::mat4 inv = glm::inverse(quad.transform);
    const glm::vec3 o = glm::vec3(inv * glm::vec4(r.origin, 1));
    const glm::vec3 d = glm::mat3(inv) * r.dir;
    if (std::abs(d.z) < 1e-9f)
        return false;
    const float t = -o.z / d.z;
    const glm::vec3 p = o + t * d;
    if (t <= 0 || std::abs(p.x) > 1 || std::abs(p.y) > 1)
        return false;
    hit.local = glm::vec2(p);
    hit.world = glm::vec3(quad.transform * glm::vec4(p.x, p.y, 0, 1));
    return true;
}

Scene quadScene(int size, int subdivisions, const glm::vec3& lightWorld) {
    Scene s;
    s.camera = Camera{};
    s.camera.eye = {0, 0, 2}; // the quad fills most of the view
    s.image.width = s.image.height = size;
    s.ambient = glm::vec3(0.2f);
    Light l;
    l.position = lightWorld;
    s.lights.push_back(l);
    s.shading = Shading::Phong;
    Object o;
    o.spec.primitive = Primitive::Quad;
    o.spec.subdivisions = subdivisions;
    o.mesh = makeQuad(subdivisions);
    Material m;
    m.ambient = glm::vec3(0.3f, 0.2f, 0.1f);
    m.diffuse = glm::vec3(0.6f, 0.4f, 0.2f);
    m.specular = glm::vec3(0.3f);
    m.shininess = 20.0f;
    o.spec.material = m;
    o.mesh.setMaterial(m);
    computeVertexNormals(o.mesh, Weighting::Uniform);
    s.objects.push_back(std::move(o));
    return s;
}

glm::ivec3 pixel(const Image& img, int x, int y) {
    const std::size_t i = (std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 4;
    return {img.pixels[i], img.pixels[i + 1], img.pixels[i + 2]};
}

} // namespace llum::test
