#include "llum/GlRenderer.h"

#include "Context.h"
#include "GlApi.h"
#include "GlObjects.h"
#include "LightingCounter.h"
#include "Overlays.h"
#include "Program.h"
#include "RenderTarget.h"
#include "ShaderSources.h"

#include "llum/Assert.h"
#include "llum/Error.h"
#include "llum/ImageCompare.h"
#include "llum/Lighting.h"
#include "llum/SurfaceFacts.h"

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

namespace llum {

namespace {

// The lecture's attribute names, bound to fixed locations before linking.
const std::vector<std::pair<std::string, GLuint>> ATTRIBUTES = {
    {"vertex", 0}, {"normal", 1}, {"matamb", 2}, {"matdiff", 3}, {"matspec", 4}, {"matshin", 5}};

struct ProgramKey {
    DrawMode mode;
    Shading shading;
    bool blinn;
    bool twoSided;
    int lights;
    bool uniformMaterial; ///< the material from uniforms (UNIFORM_MATERIAL), not attributes
    bool countLighting;   ///< the counting variant (COUNT_LIGHTING), never timed
    auto operator<=>(const ProgramKey&) const = default;
};

// Uniform locations, looked up once per program after linking (-1: not in this program).
struct Locations {
    GLint proj, view, TG, normalMatrix, Ia, posFocus, If, attenuation;
    GLint matamb, matdiff, matspec, matshin; // UNIFORM_MATERIAL programs only
    explicit Locations(const gl::Program& p)
        : proj(p.uniform("proj")), view(p.uniform("view")), TG(p.uniform("TG")),
          normalMatrix(p.uniform("NormalMatrix")), Ia(p.uniform("Ia")),
          posFocus(p.uniform("posFocus[0]")), If(p.uniform("If[0]")),
          attenuation(p.uniform("attenuation[0]")), matamb(p.uniform("matamb")),
          matdiff(p.uniform("matdiff")), matspec(p.uniform("matspec")),
          matshin(p.uniform("matshin")) {}
};

struct LitProgram {
    gl::Program program;
    Locations loc;
};

LitProgram buildProgram(const ProgramKey& key) {
    std::string defines;
    const char* mode = key.mode == DrawMode::Trivial     ? "SHADING_TRIVIAL"
                       : key.shading == Shading::None    ? "SHADING_NONE"
                       : key.shading == Shading::Flat    ? "SHADING_FLAT"
                       : key.shading == Shading::Gouraud ? "SHADING_GOURAUD"
                                                         : "SHADING_PHONG";
    defines += std::string("#define ") + mode + "\n";
    if (key.blinn)
        defines += "#define BLINN\n";
    if (key.twoSided)
        defines += "#define TWO_SIDED\n";
    if (key.uniformMaterial)
        defines += "#define UNIFORM_MATERIAL\n";
    defines += "#define NUM_LIGHTS " + std::to_string(key.lights) + "\n";
    const bool fragmentLights = key.mode == DrawMode::Scene && key.shading == Shading::Phong;
    auto stage = [&](GLenum type, const char* file, bool lights) {
        std::string prelude = gl::SHADER_PRELUDE;
        if (key.countLighting)
            prelude += gl::LightingCounter::prelude(type == GL_FRAGMENT_SHADER && lights);
        gl::StageSource s{type, {{"prelude", prelude + defines}}};
        if (lights)
            s.pieces.push_back({"lighting.glsl", std::string(shaders::file("lighting.glsl"))});
        s.pieces.push_back({file, std::string(shaders::file(file))});
        return s;
    };
    gl::Program p({stage(GL_VERTEX_SHADER, "llum.vert", !fragmentLights),
                   stage(GL_FRAGMENT_SHADER, "llum.frag", fragmentLights)},
                  ATTRIBUTES);
    Locations loc(p);
    return LitProgram{std::move(p), loc};
}

struct GpuObject {
    gl::VertexArray vao;
    std::array<gl::Buffer, 6> vbos;
    gl::Buffer indices;
    GLsizei indexCount = 0;
    GLsizei vertexCount = 0;
    /// The mesh's material when it is the same at every vertex (found at upload): the object
    /// is then drawn with a UNIFORM_MATERIAL program. The attribute VBOs are uploaded either
    /// way (the per-vertex path, and the testing switch, draw from them).
    std::optional<Material> material;
    SurfaceFacts surface; ///< closed, oriented outward, bounding sphere: for exact culling
};

template <class T>
void uploadAttribute(gl::Buffer& vbo, GLuint location, const std::vector<T>& data,
                     GLint components) {
    vbo = gl::Buffer::create();
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(location);
}

void checkMesh(const Mesh& m) {
    if (m.normals.size() != m.vertexCount() || m.diffuse.size() != m.vertexCount())
        throw Error("GlRenderer::upload(): an object's mesh has no normals or materials");
}

GpuObject uploadMesh(const Mesh& m) {
    checkMesh(m);
    GpuObject g;
    g.vao = gl::VertexArray::create();
    glBindVertexArray(g.vao.id());
    // One VBO per attribute, as in the lecture: vertex, normal, matamb, matdiff, matspec,
    // matshin.
    uploadAttribute(g.vbos[0], 0, m.positions, 3);
    uploadAttribute(g.vbos[1], 1, m.normals, 3);
    uploadAttribute(g.vbos[2], 2, m.ambient, 3);
    uploadAttribute(g.vbos[3], 3, m.diffuse, 3);
    uploadAttribute(g.vbos[4], 4, m.specular, 3);
    uploadAttribute(g.vbos[5], 5, m.shininess, 1);
    g.indices = gl::Buffer::create();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(std::uint32_t)),
                 m.indices.data(), GL_STATIC_DRAW);
    g.indexCount = GLsizei(m.indices.size());
    g.vertexCount = GLsizei(m.vertexCount());
    g.material = m.uniformMaterial();
    g.surface = surfaceFacts(m);
    glBindVertexArray(0);
    return g;
}

template <class T>
void overwrite(const gl::Buffer& vbo, GLenum target, const std::vector<T>& data) {
    glBindBuffer(target, vbo.id());
    glBufferSubData(target, 0, GLsizeiptr(data.size() * sizeof(T)), data.data());
}

// Same sizes: the buffers are rewritten in place (a slider dragged reallocates nothing).
void overwriteMesh(GpuObject& g, const Mesh& m) {
    checkMesh(m);
    overwrite(g.vbos[0], GL_ARRAY_BUFFER, m.positions);
    overwrite(g.vbos[1], GL_ARRAY_BUFFER, m.normals);
    overwrite(g.vbos[2], GL_ARRAY_BUFFER, m.ambient);
    overwrite(g.vbos[3], GL_ARRAY_BUFFER, m.diffuse);
    overwrite(g.vbos[4], GL_ARRAY_BUFFER, m.specular);
    overwrite(g.vbos[5], GL_ARRAY_BUFFER, m.shininess);
    glBindVertexArray(g.vao.id());
    overwrite(g.indices, GL_ELEMENT_ARRAY_BUFFER, m.indices);
    glBindVertexArray(0);
    g.material = m.uniformMaterial(); // a material edit may make it uniform or not
    g.surface = surfaceFacts(m);
}

// Whether the back faces of `g` drawn under `tg` can be culled without changing a pixel, and
// which winding is then the front. The facts of the mesh say that from anywhere outside it
// no ray meets a back face before a front one (SurfaceFacts); this frame's test says the
// rays start outside: the whole bounding sphere lies beyond the near plane (so the eye, and
// every ray's start where the near plane would clip, is outside it). Every vertex then has
// w > 0, so the rasteriser's facing is the geometric one. Conservative in double precision,
// with margins above float rounding; anything unusual (a projective or singular TG) draws
// both sides, as SPEC §2 says.
bool backFacesHidden(const GpuObject& g, const glm::mat4& tg, const glm::mat4& view,
                     const Camera& camera, GLenum& frontFace) {
    if (!g.surface.backFacesHiddenFromOutside())
        return false;
    const glm::dmat4 m(tg);
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
        return false;
    const glm::dmat3 linear(m);
    const double det = glm::determinant(linear);
    // How far TG stretches any direction: the square root of the largest eigenvalue of
    // LᵀL, bounded by its largest absolute row sum (Gershgorin; exact for a rotation times a
    // scale along the axes, as TGs usually are).
    const glm::dmat3 gram = glm::transpose(linear) * linear;
    double stretch2 = 0.0;
    for (int r = 0; r < 3; ++r)
        stretch2 =
            std::max(stretch2, std::abs(gram[0][r]) + std::abs(gram[1][r]) + std::abs(gram[2][r]));
    const double stretch = std::sqrt(stretch2);
    if (!std::isfinite(det) || !std::isfinite(stretch) ||
        std::abs(det) <= 1e-12 * stretch * stretch * stretch)
        return false;
    const glm::dvec4 centre =
        glm::dmat4(view) * (m * glm::dvec4(glm::dvec3(g.surface.center), 1.0));
    // The view is a rotation and a translation (lookAt): it keeps lengths, to float rounding.
    const double radius = double(g.surface.radius) * stretch * (1.0 + 1e-4) + 1e-6;
    const double nearest = -centre.z - radius; // distance of the sphere's front from the eye
    if (!(nearest > double(camera.near) * (1.0 + 1e-4) + 1e-4 * radius))
        return false;
    // A mirroring TG turns the outward faces' winding clockwise on the screen.
    frontFace = det > 0.0 ? GL_CCW : GL_CW;
    return true;
}

// What every program of a frame gets: the matrices and the lights in SCO, computed once.
struct FrameUniforms {
    glm::mat4 view, proj;
    glm::vec3 ambient;
    std::array<glm::vec4, MAX_LIGHTS> pos{};
    std::array<glm::vec3, MAX_LIGHTS> color{}, att{};

    FrameUniforms(const Scene& scene, int lightCount)
        : view(scene.camera.view()),
          proj(scene.camera.proj(float(scene.image.width) / float(scene.image.height))),
          ambient(scene.ambient) {
        if (lightCount == 0)
            return;
        const std::vector<EyeLight> lights = eyeLights(scene, view);
        for (int i = 0; i < lightCount; ++i) {
            pos[i] = lights[i].position;
            color[i] = lights[i].color;
            // The shader attenuates every light; a directional one is not (SPEC §2).
            att[i] = lights[i].position.w == 0.0f ? glm::vec3(1, 0, 0) : lights[i].attenuation;
        }
    }

    void set(const Locations& loc, int lights) const {
        glUniformMatrix4fv(loc.proj, 1, GL_FALSE, glm::value_ptr(proj));
        glUniformMatrix4fv(loc.view, 1, GL_FALSE, glm::value_ptr(view));
        if (loc.Ia >= 0)
            glUniform3fv(loc.Ia, 1, glm::value_ptr(ambient));
        if (lights > 0) {
            glUniform4fv(loc.posFocus, lights, glm::value_ptr(pos[0]));
            glUniform3fv(loc.If, lights, glm::value_ptr(color[0]));
            glUniform3fv(loc.attenuation, lights, glm::value_ptr(att[0]));
        }
    }
};

// The uniform-material program's ka, kd, ks, n: the values the attributes would carry.
// Trivial and unlit programs leave some out (-1), which glUniform ignores.
void setMaterial(const Locations& loc, const Material& m) {
    glUniform3fv(loc.matamb, 1, glm::value_ptr(m.ambient));
    glUniform3fv(loc.matdiff, 1, glm::value_ptr(m.diffuse));
    glUniform3fv(loc.matspec, 1, glm::value_ptr(m.specular));
    glUniform1f(loc.matshin, m.shininess);
}

std::string describeContext() {
    auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "?");
    };
    return str(GL_RENDERER) + " (OpenGL " + str(GL_VERSION) + ")";
}

} // namespace

struct GlRenderer::Impl {
    std::optional<gl::HeadlessContext> context; ///< none on the caller's context
    std::map<ProgramKey, LitProgram> programs;
    std::vector<GpuObject> objects;
    std::optional<gl::RenderTarget> target;
    std::optional<bool> statistics; ///< GL_ARB_pipeline_statistics_query, asked once
    gl::Query vertexQuery, fragmentQuery;
    bool counting = false;
    std::optional<bool> lightingCounter; ///< LightingCounter::supported(), asked once
    gl::LightingCounter lightingEvaluations;
    bool countingLighting = false; ///< draw() builds the counting variants
    bool uniformMaterials = true;  ///< false: every object through its attributes (tests)
    bool exactCulling = false;     ///< true: back faces culled where SurfaceFacts allow (off:
                                   ///< silhouette depth ties, docs/architecture.md)
    std::vector<bool> culled;      ///< per object of the last draw: its back faces were culled

    LitProgram& program(const ProgramKey& key) {
        auto it = programs.find(key);
        if (it == programs.end())
            it = programs.emplace(key, buildProgram(key)).first;
        return it->second;
    }
};

GlRenderer::GlRenderer() : impl_(std::make_unique<Impl>()) {
    impl_->context.emplace();
}

GlRenderer::GlRenderer(UseCurrentContext) : impl_(std::make_unique<Impl>()) {
    if (gl::version() < gl::REQUIRED_VERSION)
        throw GlError(std::string("llum needs ") + gl::REQUIRED_NAME +
                      ", the window's context gives " + describeContext());
}

GlRenderer::~GlRenderer() = default;

std::string GlRenderer::deviceName() const {
    return impl_->context ? impl_->context->description() : describeContext();
}

void GlRenderer::upload(const Scene& scene) {
    impl_->objects.clear();
    impl_->objects.reserve(scene.objects.size());
    for (const Object& o : scene.objects)
        impl_->objects.push_back(uploadMesh(o.mesh));
    if (glGetError() == GL_OUT_OF_MEMORY)
        throw GlError("the driver ran out of memory uploading the scene's meshes");
}

void GlRenderer::uploadObject(const Scene& scene, std::size_t index) {
    LLUM_ASSERT(index < scene.objects.size(), "GlRenderer::uploadObject(): no such object");
    const Mesh& m = scene.objects[index].mesh;
    if (impl_->objects.size() < scene.objects.size())
        impl_->objects.resize(scene.objects.size());
    GpuObject& g = impl_->objects[index];
    if (g.vao && g.vertexCount == GLsizei(m.vertexCount()) &&
        g.indexCount == GLsizei(m.indices.size()))
        overwriteMesh(g, m);
    else
        g = uploadMesh(m);
    if (glGetError() == GL_OUT_OF_MEMORY)
        throw GlError("the driver ran out of memory uploading an object's mesh");
}

gl::RenderTarget* GlRenderer::lastTarget() const {
    return impl_->target ? &*impl_->target : nullptr;
}

std::vector<gl::OverlayMesh> GlRenderer::overlayMeshes(const Scene& scene) const {
    std::vector<gl::OverlayMesh> meshes;
    const std::size_t n = std::min(scene.objects.size(), impl_->objects.size());
    meshes.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        meshes.push_back({impl_->objects[i].vao.id(), impl_->objects[i].indexCount,
                          impl_->objects[i].vertexCount, scene.objects[i].transform});
    return meshes;
}

void GlRenderer::draw(const Scene& scene, DrawMode mode) {
    const ImageSettings& img = scene.image;
    if (!impl_->target || impl_->target->width() != img.width ||
        impl_->target->height() != img.height || impl_->target->samples() != img.samples)
        impl_->target.emplace(img.width, img.height, img.samples);
    impl_->target->bind();

    glClearColor(img.background.r, img.background.g, img.background.b, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glCullFace(GL_BACK);
    if (scene.cullBackFaces) { // the extension; SPEC §2 draws both sides
        glEnable(GL_CULL_FACE);
        glFrontFace(GL_CCW);
    } else {
        glDisable(GL_CULL_FACE);
    }
#ifdef __EMSCRIPTEN__
    // OpenGL ES multisamples whenever the target has samples, and always takes a flat
    // varying from the last vertex (SPEC §2's default): the first vertex cannot be had.
    if (mode == DrawMode::Scene && scene.shading == Shading::Flat &&
        scene.provokingVertex == ProvokingVertex::First)
        throw GlError("WebGL2 takes flat colours from the last vertex of each triangle only; "
                      "this scene asks for the first (draw it with the CPU renderer)");
#else
    if (img.samples > 1)
        glEnable(GL_MULTISAMPLE);
    glProvokingVertex(scene.provokingVertex == ProvokingVertex::Last ? GL_LAST_VERTEX_CONVENTION
                                                                     : GL_FIRST_VERTEX_CONVENTION);
#endif
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const int lightCount = mode == DrawMode::Trivial || scene.shading == Shading::None
                               ? 0
                               : int(std::min<std::size_t>(scene.lights.size(), MAX_LIGHTS));
    const FrameUniforms frame(scene, lightCount);
    // Each object picks its program (per-vertex or uniform material); a program gets the
    // frame's uniforms the first time it is used in the frame (they stay set in it).
    std::vector<const LitProgram*> ready;
    const bool blinn = scene.specular == SpecularModel::Blinn;
    const std::size_t n = std::min(scene.objects.size(), impl_->objects.size());
    impl_->culled.assign(n, scene.cullBackFaces);
    for (std::size_t i = 0; i < n; ++i) {
        const GpuObject& g = impl_->objects[i];
        const glm::mat4& tg = scene.objects[i].transform;
        GLenum frontFace = GL_CCW;
        if (!scene.cullBackFaces && impl_->exactCulling) {
            // Exact: culled only where no back face can be seen (the same image, SPEC §2).
            const bool cull = backFacesHidden(g, tg, frame.view, scene.camera, frontFace);
            impl_->culled[i] = cull;
            if (cull) {
                glEnable(GL_CULL_FACE);
                glFrontFace(frontFace);
            } else {
                glDisable(GL_CULL_FACE);
            }
        }
        const bool uniformMaterial =
            impl_->uniformMaterials && g.material && mode == DrawMode::Scene;
        const ProgramKey key{mode,
                             scene.shading,
                             blinn,
                             scene.twoSided,
                             lightCount,
                             uniformMaterial,
                             impl_->countingLighting};
        const LitProgram& lp = impl_->program(key);
        glUseProgram(lp.program.id());
        if (std::find(ready.begin(), ready.end(), &lp) == ready.end()) {
            frame.set(lp.loc, key.lights);
            ready.push_back(&lp);
        }
        if (uniformMaterial)
            setMaterial(lp.loc, *g.material);
        glUniformMatrix4fv(lp.loc.TG, 1, GL_FALSE, glm::value_ptr(tg));
        if (lp.loc.normalMatrix >= 0)
            glUniformMatrix3fv(lp.loc.normalMatrix, 1, GL_FALSE,
                               glm::value_ptr(shaderNormalMatrix(frame.view, tg)));
        glBindVertexArray(g.vao.id());
        glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
}

void GlRenderer::setUniformMaterials(bool enabled) {
    impl_->uniformMaterials = enabled;
}

void GlRenderer::setExactCulling(bool enabled) {
    impl_->exactCulling = enabled;
}

bool GlRenderer::culledBackFaces(std::size_t index) const {
    return index < impl_->culled.size() && impl_->culled[index];
}

bool GlRenderer::drawsWithUniformMaterial(std::size_t index) const {
    return impl_->uniformMaterials && index < impl_->objects.size() &&
           impl_->objects[index].material.has_value();
}

bool GlRenderer::hasInvocationQueries() const {
    if (!impl_->statistics)
        impl_->statistics = gl::hasExtension("GL_ARB_pipeline_statistics_query");
    return *impl_->statistics;
}

void GlRenderer::beginInvocationCount() {
    LLUM_ASSERT(!impl_->counting, "GlRenderer::beginInvocationCount(): already counting");
    if (!hasInvocationQueries())
        return;
    if (!impl_->vertexQuery) {
        impl_->vertexQuery = gl::Query::create();
        impl_->fragmentQuery = gl::Query::create();
    }
    glBeginQuery(GL_VERTEX_SHADER_INVOCATIONS_ARB, impl_->vertexQuery.id());
    glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, impl_->fragmentQuery.id());
    impl_->counting = true;
}

ShaderInvocations GlRenderer::endInvocationCount() {
    ShaderInvocations counts;
    if (!impl_->counting)
        return counts;
    glEndQuery(GL_VERTEX_SHADER_INVOCATIONS_ARB);
    glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    impl_->counting = false;
    GLuint64 v = 0, f = 0;
    glGetQueryObjectui64v(impl_->vertexQuery.id(), GL_QUERY_RESULT, &v);
    glGetQueryObjectui64v(impl_->fragmentQuery.id(), GL_QUERY_RESULT, &f);
    counts.available = true;
    counts.vertex = v;
    counts.fragment = f;
    return counts;
}

bool GlRenderer::hasLightingCounter() const {
    if (!impl_->lightingCounter)
        impl_->lightingCounter = gl::LightingCounter::supported();
    return *impl_->lightingCounter;
}

std::optional<std::uint64_t> GlRenderer::countLightingEvaluations(const Scene& scene) {
    if (!hasLightingCounter())
        return std::nullopt;
    impl_->lightingEvaluations.reset();
    impl_->countingLighting = true;
    try {
        draw(scene);
    } catch (...) {
        impl_->countingLighting = false;
        throw;
    }
    impl_->countingLighting = false;
    return impl_->lightingEvaluations.read();
}

void GlRenderer::finish() {
    glFinish();
}

Image GlRenderer::readback() {
    LLUM_ASSERT(impl_->target.has_value(), "GlRenderer::readback(): nothing has been drawn");
    return impl_->target->readback();
}

std::uint64_t GlRenderer::coveredPixels(const Scene& scene) {
    Scene s = scene;
    s.image.background = glm::vec3(0.0f);
    draw(s);
    const Image onBlack = readback();
    s.image.background = glm::vec3(1.0f);
    draw(s);
    return llum::coveredPixels(onBlack, readback());
}

Image GlRenderer::render(const Scene& scene) {
    upload(scene);
    draw(scene);
    return readback();
}

} // namespace llum
