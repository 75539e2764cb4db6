#include "llum/gl/GlRenderer.h"

#include "DeferredLighting.h"
#include "LightingCounter.h"
#include "Overlays.h"
#include "llum/gl/Context.h"
#include "llum/gl/ExactCulling.h"
#include "llum/gl/GlApi.h"
#include "llum/gl/GlObjects.h"
#include "llum/gl/Program.h"
#include "llum/gl/RenderTarget.h"
#include "llum/gl/ShaderSources.h"

#include "llum/core/Assert.h"
#include "llum/core/Error.h"
#include "llum/core/ImageCompare.h"
#include "llum/core/Lighting.h"
#include "llum/core/Normals.h"
#include "llum/core/SurfaceFacts.h"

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

// Which pass of a frame a program draws: the forward draw of every mode, or the two passes
// of deferred per-fragment lighting (DeferredLighting.h).
enum class Pass { Forward, GBuffer, Light };

struct ProgramKey {
    Pass pass;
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
    GLint matamb, matdiff, matspec, matshin;                     // UNIFORM_MATERIAL programs only
    GLint materialSlot;                                          // Pass::GBuffer
    GLint slotAmbient, slotDiffuse, slotSpecular, slotShininess; // Pass::Light
    explicit Locations(const gl::Program& p)
        : proj(p.uniform("proj")), view(p.uniform("view")), TG(p.uniform("TG")),
          normalMatrix(p.uniform("NormalMatrix")), Ia(p.uniform("Ia")),
          posFocus(p.uniform("posFocus[0]")), If(p.uniform("If[0]")),
          attenuation(p.uniform("attenuation[0]")), matamb(p.uniform("matamb")),
          matdiff(p.uniform("matdiff")), matspec(p.uniform("matspec")),
          matshin(p.uniform("matshin")), materialSlot(p.uniform("materialSlot")),
          slotAmbient(p.uniform("slotAmbient[0]")), slotDiffuse(p.uniform("slotDiffuse[0]")),
          slotSpecular(p.uniform("slotSpecular[0]")), slotShininess(p.uniform("slotShininess[0]")) {
    }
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
    if (key.pass == Pass::GBuffer)
        defines += "#define GBUFFER\n";
    defines += "#define NUM_LIGHTS " + std::to_string(key.lights) + "\n";
    const bool fragmentLights =
        key.mode == DrawMode::Scene && key.shading == Shading::Phong && key.pass == Pass::Forward;
    auto stage = [&](GLenum type, const char* file, bool lights) {
        std::string prelude = gl::SHADER_PRELUDE;
        if (key.pass == Pass::Light && type == GL_FRAGMENT_SHADER)
            prelude += "#extension GL_EXT_shader_framebuffer_fetch : require\n#define "
                       "MATERIAL_SLOTS " +
                       std::to_string(gl::MATERIAL_SLOTS) + "\n";
        if (key.countLighting)
            prelude += gl::LightingCounter::prelude(type == GL_FRAGMENT_SHADER && lights);
        gl::StageSource s{type, {{"prelude", prelude + defines}}};
        if (lights)
            s.pieces.push_back({"lighting.glsl", std::string(shaders::file("lighting.glsl"))});
        s.pieces.push_back({file, std::string(shaders::file(file))});
        return s;
    };
    gl::Program p = key.pass == Pass::Light
                        ? gl::Program({stage(GL_VERTEX_SHADER, "deferred.vert", false),
                                       stage(GL_FRAGMENT_SHADER, "deferred.frag", true)},
                                      {})
                        : gl::Program({stage(GL_VERTEX_SHADER, "llum.vert",
                                             !fragmentLights && key.pass == Pass::Forward),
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
    MeshExtent extent;    ///< for the normals overlay's length
    /// Per triangle, the triangles across its three edges (welded positions; none: ~0u).
    gl::Neighbours neighbours;
    gl::Buffer band; ///< the triangles of the last culled draw (visibleTriangles)
    GLsizei bandCount = 0;
    glm::mat4 bandClip{0.0f}; ///< the view they were chosen for
    int bandWidth = 0, bandHeight = 0;
    // visibleTriangles' buffers, kept between views (no allocation while the camera moves).
    std::vector<glm::vec2> windowScratch;
    gl::TriangleChoice choice;
};

// The visible triangles of `g` for this view (ExactCulling.h), into its band buffer; built
// again only when the view or the size changes.
void visibleTriangles(GpuObject& g, const Mesh& m, const glm::mat4& toClip, int w, int h,
                      bool mirrored) {
    if (g.band && g.bandClip == toClip && g.bandWidth == w && g.bandHeight == h)
        return;
    // Every vertex has w > 0 here (the bounding sphere lies beyond the near plane).
    gl::windowPositions(m.positions, toClip, w, h, g.windowScratch);
    const std::vector<std::uint32_t>& kept =
        g.choice.choose(g.windowScratch, m.indices, g.neighbours, mirrored);
    if (!g.band)
        g.band = gl::Buffer::create();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.band.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(kept.size() * sizeof(std::uint32_t)),
                 kept.data(), GL_STREAM_DRAW);
    g.bandCount = GLsizei(kept.size());
    g.bandClip = toClip;
    g.bandWidth = w;
    g.bandHeight = h;
}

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
    g.extent = meshExtent(m);
    if (g.surface.backFacesHiddenFromOutside())
        g.neighbours = gl::triangleNeighbours(m);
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
    g.extent = meshExtent(m);
    g.bandWidth = 0; // the visible triangles are chosen again: the positions may have moved
    g.neighbours.clear();
    if (g.surface.backFacesHiddenFromOutside())
        g.neighbours = gl::triangleNeighbours(m);
}

// The pixels the objects can cover, for the deferred lighting pass: the box around each
// bounding sphere's exact outline on the screen (for a perspective camera, its tangent lines
// through the eye in the x-z and y-z planes: slope s = x / depth solves
// (a - s b)^2 = r^2 (1 + s^2), a the centre's x, b its depth), widened by a pixel each side
// (more than snapping and rounding move an edge). The whole image when a sphere reaches the
// eye's plane, or for a TG or projection of another kind.
gl::PixelBox coverBox(const Scene& scene, const std::vector<GpuObject>& objects, std::size_t n,
                      const glm::mat4& view, const glm::mat4& proj) {
    const int w = scene.image.width, h = scene.image.height;
    const gl::PixelBox whole{0, 0, w, h};
    const glm::dmat4 p(proj);
    const bool perspective = p[0][3] == 0.0 && p[1][3] == 0.0 && p[2][3] == -1.0 && p[3][3] == 0.0;
    const bool orthographic = p[0][3] == 0.0 && p[1][3] == 0.0 && p[2][3] == 0.0 &&
                              p[3][3] == 1.0 && p[2][0] == 0.0 && p[2][1] == 0.0;
    if (!perspective && !orthographic)
        return whole;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dmat4 m(scene.objects[i].transform);
        const std::optional<gl::AffineBounds> a = gl::affineBounds(m);
        if (!a)
            return whole;
        const auto [centre, r] = gl::eyeSphere(objects[i].surface, m, a->stretch, view);
        const double depth = -centre.z;
        if (perspective && !(depth - r > 1e-6 * (depth + r)))
            return whole;
        for (int k = 0; k < 2; ++k) {
            const double scale = p[k][k], shift = perspective ? -p[2][k] : p[3][k];
            double s0 = centre[k] - r, s1 = centre[k] + r; // orthographic: x itself
            if (perspective) {
                const double c = centre[k], d2 = depth * depth - r * r;
                const double root = r * std::sqrt(c * c + d2);
                s0 = (c * depth - root) / d2;
                s1 = (c * depth + root) / d2;
            }
            const double e0 = scale * s0 + shift, e1 = scale * s1 + shift;
            if (!std::isfinite(e0) || !std::isfinite(e1))
                return whole;
            lo[k] = std::min({lo[k], e0, e1});
            hi[k] = std::max({hi[k], e0, e1});
        }
    }
    auto pixels = [](double ndc, int size, bool upper) {
        const double px = (ndc * 0.5 + 0.5) * size;
        const double edge = upper ? std::ceil(px) + 1.0 : std::floor(px) - 1.0;
        return int(std::clamp(edge, 0.0, double(size)));
    };
    return {pixels(lo[0], w, false), pixels(lo[1], h, false), pixels(hi[0], w, true),
            pixels(hi[1], h, true)};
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

// One object's draw, decided before any GL call of the frame is issued (filament's RenderPass
// builds its commands, then executes them).
struct DrawCommand {
    const LitProgram* program = nullptr;
    bool frameUniforms = false; ///< the program's first use in the frame: the frame's uniforms
    int lights = 0;
    const Material* material = nullptr; ///< a uniform-material forward draw's ka, kd, ks, n
    float slot = 0.0f;                  ///< the G-buffer pass: the object's material slot (1..)
    glm::mat4 tg{1.0f};
    glm::mat3 normalMatrix{1.0f}; ///< set where the program has NormalMatrix
    GLuint vao = 0;
    GLuint band = 0;    ///< the visible triangles alone (exact culling); 0: every triangle
    GLuint indices = 0; ///< the object's own index buffer, bound again after a band
    GLsizei count = 0;
};

void issue(const std::vector<DrawCommand>& draws, const FrameUniforms& frame) {
    for (const DrawCommand& d : draws) {
        const Locations& loc = d.program->loc;
        glUseProgram(d.program->program.id());
        if (d.frameUniforms)
            frame.set(loc, d.lights); // they stay set in the program for the frame
        if (d.material)
            setMaterial(loc, *d.material);
        if (d.slot > 0.0f)
            glUniform1f(loc.materialSlot, d.slot);
        glUniformMatrix4fv(loc.TG, 1, GL_FALSE, glm::value_ptr(d.tg));
        if (loc.normalMatrix >= 0)
            glUniformMatrix3fv(loc.normalMatrix, 1, GL_FALSE, glm::value_ptr(d.normalMatrix));
        glBindVertexArray(d.vao);
        if (d.band != 0) {
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.band);
            glDrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.indices);
        } else {
            glDrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
        }
    }
    glBindVertexArray(0);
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
    /// Flat shading with face normals draws these instead: each object's facetedMesh(),
    /// uploaded at its first such draw (no VAO: not yet), dropped with its object's upload.
    std::vector<GpuObject> faceted;
    std::vector<Mesh> facetedMeshes; ///< what `faceted` holds, for exact culling
    bool drawingFaceted = false;     ///< this frame draws `faceted` (in `objects`' place)
    std::optional<gl::RenderTarget> target;
    std::optional<bool> statistics; ///< GL_ARB_pipeline_statistics_query, asked once
    gl::Query vertexQuery, fragmentQuery;
    bool counting = false;
    std::optional<bool> lightingCounter; ///< LightingCounter::supported(), asked once
    gl::LightingCounter lightingEvaluations;
    bool countingLighting = false; ///< draw() builds the counting variants
    bool uniformMaterials = true;  ///< false: every object through its attributes (tests)
    bool exactCulling = true;      ///< hidden back faces left out where SurfaceFacts allow
    std::vector<bool> culled;      ///< per object of the last draw: its back faces were culled
    bool deferredLighting = true;  ///< phong lit once per covered pixel where that wins
    bool alwaysDeferred = false;   ///< wherever it can (tests)
    std::optional<bool> deferredSupported; ///< DeferredLighting::supported(), asked once
    gl::DeferredLighting deferred;
    bool drewDeferred = false; ///< the last draw lit deferred

    /// Its own context current on this thread (another headless renderer's may be).
    void current() {
        if (context)
            context->makeCurrent();
    }
    ~Impl() { current(); } // the GL objects below are deleted in it, before the context

    LitProgram& program(const ProgramKey& key) {
        auto it = programs.find(key);
        if (it == programs.end())
            it = programs.emplace(key, buildProgram(key)).first;
        return it->second;
    }

    /// The frame's target at the scene's size, its fixed state, cleared.
    void beginFrame(const Scene& scene, DrawMode mode);
    /// Which objects leave their hidden back faces out (the same image, SPEC §2; `culled`,
    /// their bands of visible triangles made); the triangles the frame draws.
    std::size_t cullHidden(const Scene& scene, const FrameUniforms& frame, std::size_t n);
    /// Whether Phong would be lit once per covered pixel (DeferredLighting.h) this frame, where
    /// the driver can.
    bool chooseDeferred(const Scene& scene, DrawMode mode, std::size_t n, int lightCount,
                        std::size_t drawn);
    /// Each object's program, uniforms and triangles, in drawing order.
    std::vector<DrawCommand> planDraws(const Scene& scene, DrawMode mode,
                                       const FrameUniforms& frame, std::size_t n, int lightCount,
                                       bool deferred);
    /// The deferred frame's second pass: each covered pixel lit once.
    void lightDeferred(const Scene& scene, const FrameUniforms& frame, std::size_t n,
                       int lightCount);
    /// The first `n` objects' faceted copies, uploaded where missing.
    void uploadFaceted(const Scene& scene, std::size_t n);
};

void GlRenderer::Impl::uploadFaceted(const Scene& scene, std::size_t n) {
    faceted.resize(objects.size());
    facetedMeshes.resize(objects.size());
    for (std::size_t i = 0; i < n; ++i)
        if (!faceted[i].vao) {
            facetedMeshes[i] = facetedMesh(scene.objects[i].mesh);
            faceted[i] = uploadMesh(facetedMeshes[i]);
        }
    if (glGetError() == GL_OUT_OF_MEMORY)
        throw GlError("the driver ran out of memory uploading the faceted meshes of flat shading");
}

namespace {

// For one frame the faceted copies stand in the uploaded objects' place (swapped back after,
// exceptions included), so that the frame's every step reads them.
class SwapObjects {
  public:
    SwapObjects(std::vector<GpuObject>& a, std::vector<GpuObject>& b, bool& flag, bool swap)
        : a_(a), b_(b), flag_(flag), swap_(swap) {
        if (swap_)
            a_.swap(b_);
        flag_ = swap_;
    }
    ~SwapObjects() {
        if (swap_)
            a_.swap(b_);
        flag_ = false;
    }
    SwapObjects(const SwapObjects&) = delete;
    SwapObjects& operator=(const SwapObjects&) = delete;

  private:
    std::vector<GpuObject>& a_;
    std::vector<GpuObject>& b_;
    bool& flag_;
    bool swap_;
};

} // namespace

void GlRenderer::Impl::beginFrame(const Scene& scene, DrawMode mode) {
    const ImageSettings& img = scene.image;
    if (!target || target->width() != img.width || target->height() != img.height ||
        target->samples() != img.samples)
        target.emplace(img.width, img.height, img.samples);
    target->bind();

    glClearColor(img.background.r, img.background.g, img.background.b, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glCullFace(GL_BACK);
    // Counter-clockwise is the front always (gl_FrontFacing, two-sided lighting); a mirrored
    // object culled exactly culls its counter-clockwise faces instead.
    glFrontFace(GL_CCW);
    if (scene.cullBackFaces) { // the extension; SPEC §2 draws both sides
        glEnable(GL_CULL_FACE);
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
    (void)mode;
    if (img.samples > 1)
        glEnable(GL_MULTISAMPLE);
    glProvokingVertex(scene.provokingVertex == ProvokingVertex::Last ? GL_LAST_VERTEX_CONVENTION
                                                                     : GL_FIRST_VERTEX_CONVENTION);
#endif
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::size_t GlRenderer::Impl::cullHidden(const Scene& scene, const FrameUniforms& frame,
                                         std::size_t n) {
    const ImageSettings& img = scene.image;
    culled.assign(n, scene.cullBackFaces);
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < n; ++i) {
        GpuObject& g = objects[i];
        const glm::mat4& tg = scene.objects[i].transform;
        bool mirrored = false;
        const Mesh& m = drawingFaceted ? facetedMeshes[i] : scene.objects[i].mesh;
        const bool asUploaded =
            GLsizei(m.indices.size()) == g.indexCount && GLsizei(m.vertexCount()) == g.vertexCount;
        if (!scene.cullBackFaces && exactCulling && asUploaded &&
            gl::backFacesHidden(g.surface, tg, frame.view, scene.camera, mirrored)) {
            culled[i] = true;
            visibleTriangles(g, m, frame.proj * frame.view * tg, img.width, img.height, mirrored);
            drawn += std::size_t(g.bandCount) / 3;
        } else {
            drawn += std::size_t(g.indexCount) / (scene.cullBackFaces ? 6 : 3);
        }
    }
    return drawn;
}

bool GlRenderer::Impl::chooseDeferred(const Scene& scene, DrawMode mode, std::size_t n,
                                      int lightCount, std::size_t drawn) {
    // Where that wins: every object with its material in a slot, one sample per pixel, and,
    // as measured on llvmpipe (docs/benchmarks.md), at least 4 lights and a triangle drawn for
    // every 10 pixels or more (small triangles, both sides: many fragments lit per pixel that
    // shows). Otherwise the forward draw.
    const ImageSettings& img = scene.image;
    return mode == DrawMode::Scene && scene.shading == Shading::Phong && deferredLighting &&
           img.samples <= 1 && n > 0 && n <= std::size_t(gl::MATERIAL_SLOTS) && uniformMaterials &&
           std::all_of(objects.begin(), objects.begin() + std::ptrdiff_t(n),
                       [](const GpuObject& g) { return g.material.has_value(); }) &&
           (alwaysDeferred ||
            (lightCount >= 4 && 10 * drawn >= std::size_t(img.width) * std::size_t(img.height)));
}

std::vector<DrawCommand> GlRenderer::Impl::planDraws(const Scene& scene, DrawMode mode,
                                                     const FrameUniforms& frame, std::size_t n,
                                                     int lightCount, bool deferred) {
    // Each object picks its program (per-vertex or uniform material); a program gets the
    // frame's uniforms the first time it is used in the frame (they stay set in it).
    std::vector<DrawCommand> draws(n);
    std::vector<const LitProgram*> ready;
    const bool blinn = scene.specular == SpecularModel::Blinn;
    for (std::size_t i = 0; i < n; ++i) {
        const GpuObject& g = objects[i];
        DrawCommand& d = draws[i];
        const bool uniformMaterial = uniformMaterials && g.material && mode == DrawMode::Scene;
        // The first deferred pass lights nothing: one program for every light setting.
        const ProgramKey key{deferred ? Pass::GBuffer : Pass::Forward,
                             mode,
                             scene.shading,
                             blinn && !deferred,
                             scene.twoSided,
                             deferred ? 0 : lightCount,
                             uniformMaterial,
                             countingLighting && !deferred};
        d.program = &program(key);
        d.lights = key.lights;
        d.frameUniforms = std::find(ready.begin(), ready.end(), d.program) == ready.end();
        if (d.frameUniforms)
            ready.push_back(d.program);
        if (uniformMaterial && !deferred)
            d.material = &*g.material;
        if (deferred)
            d.slot = float(i + 1);
        d.tg = scene.objects[i].transform;
        if (d.program->loc.normalMatrix >= 0)
            d.normalMatrix = shaderNormalMatrix(frame.view, d.tg);
        d.vao = g.vao.id();
        d.indices = g.indices.id();
        const bool band = culled[i] && !scene.cullBackFaces; // the visible triangles alone
        d.band = band ? g.band.id() : 0;
        d.count = band ? g.bandCount : g.indexCount;
    }
    return draws;
}

void GlRenderer::Impl::lightDeferred(const Scene& scene, const FrameUniforms& frame, std::size_t n,
                                     int lightCount) {
    const bool blinn = scene.specular == SpecularModel::Blinn;
    const ProgramKey key{Pass::Light, DrawMode::Scene, Shading::Phong, blinn,
                         false,       lightCount,      true,           countingLighting};
    const LitProgram& lp = program(key);
    glUseProgram(lp.program.id());
    frame.set(lp.loc, lightCount);
    std::array<glm::vec3, gl::MATERIAL_SLOTS> ka{}, kd{}, ks{};
    std::array<float, gl::MATERIAL_SLOTS> shininess{};
    for (std::size_t i = 0; i < n; ++i) {
        const Material& m = *objects[i].material;
        ka[i] = m.ambient;
        kd[i] = m.diffuse;
        ks[i] = m.specular;
        shininess[i] = m.shininess;
    }
    const auto count = GLsizei(n);
    glUniform3fv(lp.loc.slotAmbient, count, glm::value_ptr(ka[0]));
    glUniform3fv(lp.loc.slotDiffuse, count, glm::value_ptr(kd[0]));
    glUniform3fv(lp.loc.slotSpecular, count, glm::value_ptr(ks[0]));
    glUniform1fv(lp.loc.slotShininess, count, shininess.data());
    deferred.light(coverBox(scene, objects, n, frame.view, frame.proj));
}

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
    impl_->current();
    impl_->objects.clear();
    impl_->faceted.clear();
    impl_->facetedMeshes.clear();
    impl_->objects.reserve(scene.objects.size());
    for (const Object& o : scene.objects)
        impl_->objects.push_back(uploadMesh(o.mesh));
    if (glGetError() == GL_OUT_OF_MEMORY)
        throw GlError("the driver ran out of memory uploading the scene's meshes");
}

void GlRenderer::uploadObject(const Scene& scene, std::size_t index) {
    LLUM_ASSERT(index < scene.objects.size(), "GlRenderer::uploadObject(): no such object");
    impl_->current();
    const Mesh& m = scene.objects[index].mesh;
    if (impl_->objects.size() < scene.objects.size())
        impl_->objects.resize(scene.objects.size());
    if (index < impl_->faceted.size())
        impl_->faceted[index] = GpuObject{};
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
        meshes.push_back(
            {impl_->objects[i].vao.id(), impl_->objects[i].indexCount,
             impl_->objects[i].vertexCount, scene.objects[i].transform,
             normalOverlayLength(impl_->objects[i].extent, scene.objects[i].transform)});
    return meshes;
}

void GlRenderer::draw(const Scene& scene, DrawMode mode) {
    impl_->current();
    impl_->beginFrame(scene, mode);
    const int lightCount = mode == DrawMode::Trivial || scene.shading == Shading::None
                               ? 0
                               : int(std::min<std::size_t>(scene.lights.size(), MAX_LIGHTS));
    const FrameUniforms frame(scene, lightCount);
    const std::size_t n = std::min(scene.objects.size(), impl_->objects.size());
    // Flat shading with face normals (the default): each object's faceted copy.
    const bool faceted = mode == DrawMode::Scene && litWithFaceNormals(scene);
    if (faceted)
        impl_->uploadFaceted(scene, n);
    const SwapObjects swap(impl_->objects, impl_->faceted, impl_->drawingFaceted, faceted);
    // First what to draw: which objects leave hidden back faces out, forward or deferred,
    // each object's program, uniforms and triangles; then the GL calls that draw it.
    const std::size_t drawn = impl_->cullHidden(scene, frame, n);
    const bool deferred =
        impl_->chooseDeferred(scene, mode, n, lightCount, drawn) && hasDeferredLighting();
    impl_->drewDeferred = deferred;
    const std::vector<DrawCommand> draws =
        impl_->planDraws(scene, mode, frame, n, lightCount, deferred);
    if (deferred)
        impl_->deferred.beginGeometry(*impl_->target);
    issue(draws, frame);
    if (deferred)
        impl_->lightDeferred(scene, frame, n, lightCount);
}

void GlRenderer::setUniformMaterials(bool enabled) {
    impl_->uniformMaterials = enabled;
}

void GlRenderer::setDeferredLighting(bool enabled, bool always) {
    impl_->deferredLighting = enabled;
    impl_->alwaysDeferred = always;
}

bool GlRenderer::hasDeferredLighting() const {
    if (!impl_->deferredSupported)
        impl_->deferredSupported = gl::DeferredLighting::supported();
    return *impl_->deferredSupported;
}

bool GlRenderer::drewDeferred() const {
    return impl_->drewDeferred;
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
    impl_->current();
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
