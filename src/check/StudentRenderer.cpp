// Binds a probe scene to a student's program: attributes by the student's names, uniforms
// by role, as the lecture's application code does.
#include "CheckInternal.h"

#include "llum/gl/ExactCulling.h"
#include "llum/gl/GlObjects.h"
#include "llum/gl/Program.h"
#include "llum/gl/RenderTarget.h"

#include "llum/core/Camera.h"
#include "llum/core/Error.h"

#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <cstring>
#include <optional>
#include <regex>

namespace llum::check {

namespace {

std::vector<ActiveVariable> actives(GLuint program, bool attributes) {
    GLint count = 0, maxLen = 0;
    glGetProgramiv(program, attributes ? GL_ACTIVE_ATTRIBUTES : GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(program,
                   attributes ? GL_ACTIVE_ATTRIBUTE_MAX_LENGTH : GL_ACTIVE_UNIFORM_MAX_LENGTH,
                   &maxLen);
    std::string name(std::size_t(std::max(maxLen, 1)), '\0');
    std::vector<ActiveVariable> out;
    for (GLint i = 0; i < count; ++i) {
        GLsizei len = 0;
        GLint size = 0;
        GLenum type = 0;
        if (attributes)
            glGetActiveAttrib(program, GLuint(i), maxLen, &len, &size, &type, name.data());
        else
            glGetActiveUniform(program, GLuint(i), maxLen, &len, &size, &type, name.data());
        out.push_back({std::string(name.data(), std::size_t(len)), unsigned(type), int(size)});
    }
    return out;
}

gl::StageSource stage(GLenum type, const std::vector<std::pair<std::string, std::string>>& p) {
    gl::StageSource s{type, {}};
    for (const auto& [name, text] : p)
        s.pieces.push_back({name, text});
    return s;
}

// The student's program; for exact culling linked to capture gl_Position by transform
// feedback when it can be (otherwise linked again without, so that an error is the student's
// own).
gl::Program linkStudentAs(const ProgramSource& source, bool capture, bool& captures,
                          const std::vector<std::string>& feedback) {
    const std::vector<gl::StageSource> stages = {stage(GL_VERTEX_SHADER, source.vertex),
                                                 stage(GL_FRAGMENT_SHADER, source.fragment)};
    captures = false;
    if (!feedback.empty())
        return gl::Program(stages, {}, feedback);
    if (capture) {
        try {
            gl::Program p(stages, {}, {"gl_Position"});
            captures = true;
            return p;
        } catch (const GlError&) {
        }
    }
    return gl::Program(stages, {});
}

gl::Program linkStudent(const ProgramSource& source, bool capture, bool& captures,
                        const std::vector<std::string>& feedback) {
#ifdef __EMSCRIPTEN__
    // WebGL2 compiles GLSL ES 3.00 only: the page translates the course's GLSL (and caps its
    // loops: a browser cannot stop a draw), and maps the driver's log back to the student's
    // lines (PageJobs.cpp).
    try {
        return linkStudentAs(pageSource(source), capture, captures, feedback);
    } catch (const GlError& e) {
        throw GlError(pageLog(e.what(), source));
    }
#else
    return linkStudentAs(source, capture, captures, feedback);
#endif
}

// A fragment shader that discards or writes its depth can show a back face through a front
// one: its objects are drawn whole.
bool mayShowBackFaces(const ProgramSource& source) {
    static const std::regex word(R"(\b(discard|gl_FragDepth)\b)");
    for (const auto& piece : source.fragment)
        if (std::regex_search(piece.second, word))
            return true;
    return false;
}

// Appends the bits of `n` floats to a key (compared bit for bit).
void appendBits(std::vector<std::uint32_t>& key, const float* v, std::size_t n) {
    const std::size_t at = key.size();
    key.resize(at + n);
    std::memcpy(key.data() + at, v, n * sizeof(float));
}

// `m` with each triangle's corners as vertices of their own, in order: vertex 3t + k is
// corner k of triangle t, so a draw that is not indexed has gl_VertexID / 3 = t.
Mesh trianglesApart(const Mesh& m) {
    Mesh out;
    const std::size_t n = m.indices.size();
    out.positions.reserve(n);
    out.normals.reserve(n);
    out.ambient.reserve(n);
    out.diffuse.reserve(n);
    out.specular.reserve(n);
    out.shininess.reserve(n);
    for (std::uint32_t i : m.indices) {
        out.positions.push_back(m.positions[i]);
        out.normals.push_back(i < m.normals.size() ? m.normals[i] : glm::vec3(0.0f));
        out.ambient.push_back(i < m.ambient.size() ? m.ambient[i] : glm::vec3(0.0f));
        out.diffuse.push_back(i < m.diffuse.size() ? m.diffuse[i] : glm::vec3(0.0f));
        out.specular.push_back(i < m.specular.size() ? m.specular[i] : glm::vec3(0.0f));
        out.shininess.push_back(i < m.shininess.size() ? m.shininess[i] : 0.0f);
    }
    out.indices.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        out.indices[i] = std::uint32_t(i);
    return out;
}

} // namespace

// An object's buffers as the student's attributes take them.
struct UploadedObject {
    gl::VertexArray vao;
    std::vector<gl::Buffer> vbos;
    gl::Buffer indices;
    GLsizei count = 0;
    // Exact culling: the mesh's facts, its triangles' neighbours, the student's gl_Position
    // of each vertex (captured), and the triangles chosen for the view of `bandKey`.
    SurfaceFacts surface;
    gl::Neighbours neighbours;
    gl::Buffer feedback;
    gl::Buffer band;
    GLsizei bandCount = -1; ///< -1: every triangle is drawn in that view
    std::vector<std::uint32_t> bandKey;
};

struct StudentRenderer::Impl {
    Impl(gl::Program p, bool capturing, bool showing)
        : program(std::move(p)), captures(capturing), showsBackFaces(showing) {}
    gl::Program program;
    bool captures = false;       ///< the program captures gl_Position: culling can be exact
    bool showsBackFaces = false; ///< its fragment shader discards or writes gl_FragDepth
    bool apart = false;          ///< each triangle's corners uploaded as vertices of their own
    std::vector<ActiveVariable> attributes, uniforms;
    std::optional<gl::RenderTarget> target;
    // The trace's float target: `floatOutputs` RGBA32F colours and a depth buffer.
    gl::Framebuffer floatFbo;
    std::vector<gl::Renderbuffer> floatColors;
    gl::Renderbuffer floatDepth;
    int floatWidth = 0, floatHeight = 0, floatOutputs = 0;
    gl::Buffer feedbackBuffer;
    std::vector<UploadedObject> uploaded; ///< the last render's objects
    std::uint64_t uploadedVersion = 0;    ///< their geometryVersion (0: not to be kept)
    std::size_t drawnTriangles = 0;
    // chooseBand's buffers, kept between views.
    std::vector<glm::vec4> clip;
    std::vector<glm::vec2> window;
    gl::TriangleChoice choice;
};

StudentRenderer::StudentRenderer(const ProgramSource& source, Culling culling,
                                 const std::vector<std::string>& feedback) {
    bool captures = false;
    gl::Program program = linkStudent(source, culling == Culling::Exact, captures, feedback);
    impl_.reset(new Impl{std::move(program), captures, mayShowBackFaces(source)});
    impl_->attributes = actives(impl_->program.id(), true);
    impl_->uniforms = actives(impl_->program.id(), false);
}

namespace {

// The triangles of `u` to draw in this view: its vertices drawn once by the student's
// program, gl_Position captured; when every one is the camera's projection of the vertex
// (proj·view·TG·vertex, to what float rounding can change in any order of the products),
// the mesh's facts and the view's say that the back faces far from the outline are never the
// nearest (ExactCulling.h), and they are chosen on the captured positions, as the rasteriser
// gets them. Otherwise (the student's own projection, a mistake in it) every triangle.
void chooseBand(UploadedObject& u, const Mesh& m, const glm::dmat4& toClip, const glm::dmat4& bound,
                bool mirrored, int w, int h, std::vector<glm::vec4>& clip,
                std::vector<glm::vec2>& window, gl::TriangleChoice& choice) {
    const std::size_t n = m.vertexCount();
    const auto bytes = GLsizeiptr(n * sizeof(glm::vec4));
    if (!u.feedback) {
        u.feedback = gl::Buffer::create();
        glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, u.feedback.id());
        glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
    }
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, u.feedback.id());
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, GLsizei(n));
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    clip.resize(n);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, u.feedback.id());
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, clip.data());
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    u.bandCount = -1;
    window.resize(n);
    const glm::vec2 half(0.5f * float(w), 0.5f * float(h));
    for (std::size_t v = 0; v < n; ++v) {
        const glm::dvec3 p(m.positions[v]);
        const glm::dvec4 exact = toClip * glm::dvec4(p, 1.0);
        // |proj|·|view|·|TG|·|vertex| bounds every partial product's size; float rounds each
        // of the dozen steps by at most 2^-24 of it.
        const glm::dvec4 size = bound * glm::dvec4(glm::abs(p), 1.0);
        const glm::dvec4 got(clip[v]);
        for (int k = 0; k < 4; ++k)
            if (!(std::abs(got[k] - exact[k]) <= 2e-6 * size[k]))
                return;
        if (!(clip[v].w > 0.0f))
            return;
        window[v] = (glm::vec2(clip[v]) / clip[v].w + 1.0f) * half;
    }
    const std::vector<std::uint32_t>& kept =
        choice.choose(window, m.indices, u.neighbours, mirrored);
    if (!u.band)
        u.band = gl::Buffer::create();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, u.band.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(kept.size() * sizeof(std::uint32_t)),
                 kept.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, u.indices.id());
    u.bandCount = GLsizei(kept.size());
}

glm::dmat4 absolute(const glm::mat4& m) {
    glm::dmat4 a;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            a[c][r] = std::abs(double(m[c][r]));
    return a;
}

} // namespace

StudentRenderer::~StudentRenderer() = default;

void StudentRenderer::drawTrianglesApart() {
    impl_->apart = true;
    impl_->uploaded.clear();
    impl_->uploadedVersion = 0;
}

const std::vector<ActiveVariable>& StudentRenderer::attributes() const {
    return impl_->attributes;
}
const std::vector<ActiveVariable>& StudentRenderer::uniforms() const {
    return impl_->uniforms;
}

std::size_t StudentRenderer::drawnTriangles() const {
    return impl_->drawnTriangles;
}

namespace {

// The state every draw of the student's program starts from: the background, a cleared
// depth buffer, depth test LESS, no culling, the last vertex provoking (as the lecture's).
void clearFor(const Scene& scene) {
    glClearColor(scene.image.background.r, scene.image.background.g, scene.image.background.b,
                 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void setInts(const gl::Program& p, const IntUniforms& ints) {
    for (const auto& [name, values] : ints) {
        GLint l = p.uniform(name);
        if (l < 0)
            l = p.uniform(name + "[0]"); // an array
        if (l >= 0 && !values.empty())
            glUniform1iv(l, GLsizei(values.size()), values.data());
    }
}

// A uniform that is no role, set to `v` as its GLSL type takes it (ints and bools from the
// floats).
void setUniformValue(GLint l, unsigned type, const float* v) {
    switch (type) {
    case GL_FLOAT:
        glUniform1fv(l, 1, v);
        break;
    case GL_FLOAT_VEC2:
        glUniform2fv(l, 1, v);
        break;
    case GL_FLOAT_VEC3:
        glUniform3fv(l, 1, v);
        break;
    case GL_FLOAT_VEC4:
        glUniform4fv(l, 1, v);
        break;
    case GL_FLOAT_MAT3:
        glUniformMatrix3fv(l, 1, GL_FALSE, v);
        break;
    case GL_FLOAT_MAT4:
        glUniformMatrix4fv(l, 1, GL_FALSE, v);
        break;
    case GL_UNSIGNED_INT:
        glUniform1ui(l, GLuint(v[0]));
        break;
    case GL_INT_VEC2:
        glUniform2i(l, GLint(v[0]), GLint(v[1]));
        break;
    case GL_INT_VEC3:
        glUniform3i(l, GLint(v[0]), GLint(v[1]), GLint(v[2]));
        break;
    case GL_INT_VEC4:
        glUniform4i(l, GLint(v[0]), GLint(v[1]), GLint(v[2]), GLint(v[3]));
        break;
    default: // int, bool
        glUniform1i(l, GLint(v[0]));
    }
}

// What the student's gl_Position can depend on in a view, for its culled triangles: every
// uniform bind() sets comes from these.
std::vector<std::uint32_t> viewKey(const Scene& scene, const glm::mat4& view, const glm::mat4& proj,
                                   const std::vector<glm::vec4>& pos,
                                   const std::vector<glm::vec3>& color, int lights,
                                   LightSpace space, std::uint64_t geometryVersion) {
    std::vector<std::uint32_t> key;
    appendBits(key, glm::value_ptr(proj), 16);
    appendBits(key, glm::value_ptr(view), 16);
    appendBits(key, glm::value_ptr(scene.camera.eye), 3);
    appendBits(key, glm::value_ptr(scene.ambient), 3);
    appendBits(key, glm::value_ptr(pos[0]), 4 * pos.size());
    appendBits(key, glm::value_ptr(color[0]), 3 * color.size());
    key.insert(key.end(), {std::uint32_t(lights), std::uint32_t(space),
                           std::uint32_t(scene.image.width), std::uint32_t(scene.image.height),
                           std::uint32_t(geometryVersion), std::uint32_t(geometryVersion >> 32)});
    return key;
}

// Which triangles of `u` the view of `frameKey` draws (its uniforms set, its VAO bound):
// those chooseBand keeps where the object's back faces are hidden, chosen again only when
// the view changed; otherwise every one.
void chooseView(UploadedObject& u, const Object& o, const std::vector<std::uint32_t>& frameKey,
                const glm::mat4& view, const glm::mat4& proj, const Camera& camera, int w, int h,
                std::vector<glm::vec4>& clip, std::vector<glm::vec2>& window,
                gl::TriangleChoice& choice) {
    bool mirrored = false;
    if (GLsizei(o.mesh.indices.size()) != u.count ||
        !gl::backFacesHidden(u.surface, o.transform, view, camera, mirrored)) {
        u.bandKey.clear();
        u.bandCount = -1;
        return;
    }
    std::vector<std::uint32_t> key = frameKey;
    appendBits(key, glm::value_ptr(o.transform), 16);
    if (key == u.bandKey)
        return;
    chooseBand(u, o.mesh, glm::dmat4(proj) * glm::dmat4(view) * glm::dmat4(o.transform),
               absolute(proj) * absolute(view) * absolute(o.transform), mirrored, w, h, clip,
               window, choice);
    u.bandKey = std::move(key);
}

// Draws what chooseBand chose for `u` (its VAO bound): the triangles that can be seen alone,
// or every one. Returns how many.
std::size_t drawChosen(const UploadedObject& u) {
    if (u.bandCount >= 0) {
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, u.band.id());
        glDrawElements(GL_TRIANGLES, u.bandCount, GL_UNSIGNED_INT, nullptr);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, u.indices.id());
        return std::size_t(u.bandCount) / 3;
    }
    glDrawElements(GL_TRIANGLES, u.count, GL_UNSIGNED_INT, nullptr);
    return std::size_t(u.count) / 3;
}

} // namespace

// What render() and the trace's draws set alike: the program, the roles' uniforms and the
// neutral values, for `scene` at w x h.
StudentRenderer::Frame StudentRenderer::bind(const Scene& scene, const Interface& roles,
                                             LightSpace space) {
    const int w = scene.image.width, h = scene.image.height;
    const gl::Program& p = impl_->program;
    glUseProgram(p.id());
    auto location = [&](const char* role) -> GLint {
        const RoleBinding* b = roles.find(role);
        return b ? p.uniform(b->variable.name) : -1;
    };
    const glm::mat4 view = scene.camera.view();
    const glm::mat4 proj = scene.camera.proj(float(w) / float(h));
    if (GLint l = location("proj"); l >= 0)
        glUniformMatrix4fv(l, 1, GL_FALSE, glm::value_ptr(proj));
    if (GLint l = location("view"); l >= 0)
        glUniformMatrix4fv(l, 1, GL_FALSE, glm::value_ptr(view));
    if (GLint l = location("Ia"); l >= 0)
        glUniform3fv(l, 1, glm::value_ptr(scene.ambient));

    const int slots = std::max(1, roles.lightSlots());
    const int lights = std::min<int>(int(scene.lights.size()), slots);
    Frame frame;
    frame.view = view;
    frame.proj = proj;
    frame.lights = lights;
    std::vector<glm::vec4>& pos = frame.pos;
    pos.assign(std::size_t(slots), glm::vec4(0, 0, 0, 1));
    std::vector<glm::vec3>& color = frame.color;
    color.assign(std::size_t(slots), glm::vec3(0.0f));
    for (int i = 0; i < lights; ++i) {
        // A light given in SCO (a model alone's light at the eye) is where the camera takes
        // it: in SCA that is inverse(view) of it.
        const Light& light = scene.lights[std::size_t(i)];
        const glm::vec4 given(light.position, 1.0f);
        const glm::vec4 world = light.space == Space::Eye ? glm::inverse(view) * given : given;
        const glm::vec4 eye = light.space == Space::Eye ? given : view * given;
        pos[std::size_t(i)] = space == LightSpace::World ? world : eye;
        color[std::size_t(i)] = scene.lights[std::size_t(i)].color;
    }
    // An unused slot (its colour 0) sits where the first light is: a loop's values for it then
    // equal that light's, and no quantity by chance (at the origin, L with w = 0 would be v).
    for (int i = lights; i < slots && lights > 0; ++i)
        pos[std::size_t(i)] = pos[0];
    if (const RoleBinding* b = roles.find("posFocus"); b && !b->numbered.empty()) {
        for (std::size_t i = 0; i < b->numbered.size(); ++i) {
            const GLint l = p.uniform(b->numbered[i]);
            if (l >= 0 && b->variable.type == GL_FLOAT_VEC4)
                glUniform4fv(l, 1, glm::value_ptr(pos[i]));
            else if (l >= 0)
                glUniform3fv(l, 1, glm::value_ptr(glm::vec3(pos[i])));
        }
    } else if (const RoleBinding* b = roles.find("posFocus");
               b && p.uniform(b->variable.name) >= 0) {
        const GLint l = p.uniform(b->variable.name);
        if (b->variable.type == GL_FLOAT_VEC4) {
            glUniform4fv(l, slots, glm::value_ptr(pos[0]));
        } else {
            std::vector<glm::vec3> xyz(pos.begin(), pos.end());
            glUniform3fv(l, slots, glm::value_ptr(xyz[0]));
        }
    }
    if (const RoleBinding* b = roles.find("If"); b && !b->numbered.empty()) {
        for (std::size_t i = 0; i < b->numbered.size() && int(i) < slots; ++i)
            if (const GLint l = p.uniform(b->numbered[i]); l >= 0)
                glUniform3fv(l, 1, glm::value_ptr(color[i]));
    } else if (GLint l = location("If"); l >= 0) {
        glUniform3fv(l, std::min(slots, roles.find("If")->variable.size), glm::value_ptr(color[0]));
    }
    if (const RoleBinding* b = roles.find("numLights"); b && p.uniform(b->variable.name) >= 0) {
        if (b->variable.type == GL_UNSIGNED_INT)
            glUniform1ui(p.uniform(b->variable.name), GLuint(lights));
        else
            glUniform1i(p.uniform(b->variable.name), lights);
    }

    // Uniforms that are no role: neutral values, or --set's.
    for (const UniformValue& u : roles.values) {
        const GLint l = p.uniform(u.name); // cached: the viewer draws this every frame
        if (l < 0)
            continue;
        const float* v = u.value.data();
        if (u.scenePosition) // as posFocus would be: the first light, in --light-space
            v = glm::value_ptr(pos[0]);
        const glm::vec4 eye =
            space == LightSpace::World ? glm::vec4(scene.camera.eye, 1.0f) : glm::vec4(0, 0, 0, 1);
        if (u.sceneEye)
            v = glm::value_ptr(eye);
        setUniformValue(l, u.type, v);
    }

    return frame;
}

// The scene's meshes in buffers the student's attributes take; kept while geometryVersion
// says they are the same.
void StudentRenderer::upload(const Scene& scene, const Interface& roles,
                             std::uint64_t geometryVersion) {
    const gl::Program& p = impl_->program;
    // One VAO per object, one VBO per attribute, as in the lecture; kept while the caller's
    // geometryVersion says the meshes are the same (the viewer, every frame).
    if (geometryVersion == 0 || geometryVersion != impl_->uploadedVersion ||
        impl_->uploaded.size() != scene.objects.size()) {
        impl_->uploaded.clear();
        for (const Object& o : scene.objects) {
            // Apart: a copy of the mesh whose vertex 3t + k is corner k of triangle t.
            Mesh copy;
            if (impl_->apart)
                copy = trianglesApart(o.mesh);
            const Mesh& m = impl_->apart ? copy : o.mesh;
            UploadedObject u;
            u.vao = gl::VertexArray::create();
            glBindVertexArray(u.vao.id());
            auto attribute = [&](const char* role, const void* data, std::size_t bytes, GLint n) {
                const RoleBinding* b = roles.find(role);
                const GLint loc = b ? p.attribute(b->variable.name) : -1;
                if (loc < 0)
                    return;
                u.vbos.push_back(gl::Buffer::create());
                glBindBuffer(GL_ARRAY_BUFFER, u.vbos.back().id());
                glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
                glVertexAttribPointer(GLuint(loc), n, GL_FLOAT, GL_FALSE, 0, nullptr);
                glEnableVertexAttribArray(GLuint(loc));
            };
            const std::size_t v3 = m.vertexCount() * sizeof(glm::vec3);
            attribute("vertex", m.positions.data(), v3, 3);
            attribute("normal", m.normals.data(), v3, 3);
            attribute("matamb", m.ambient.data(), v3, 3);
            attribute("matdiff", m.diffuse.data(), v3, 3);
            attribute("matspec", m.specular.data(), v3, 3);
            attribute("matshin", m.shininess.data(), m.vertexCount() * sizeof(float), 1);
            u.indices = gl::Buffer::create();
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, u.indices.id());
            glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                         GLsizeiptr(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
                         GL_STATIC_DRAW);
            u.count = GLsizei(m.indices.size());
            if (impl_->captures && geometryVersion != 0) {
                u.surface = surfaceFacts(m);
                if (u.surface.backFacesHiddenFromOutside())
                    u.neighbours = gl::triangleNeighbours(m);
            }
            glBindVertexArray(0);
            impl_->uploaded.push_back(std::move(u));
        }
        impl_->uploadedVersion = geometryVersion;
    }
}

Image StudentRenderer::render(const Scene& scene, const Interface& roles, LightSpace space,
                              std::uint64_t geometryVersion) {
    const int w = scene.image.width, h = scene.image.height;
    if (!impl_->target || impl_->target->width() != w || impl_->target->height() != h)
        impl_->target.emplace(w, h, 1);
    impl_->target->bind();
    clearFor(scene);
    const Frame frame = bind(scene, roles, space);
    const glm::mat4& view = frame.view;
    const glm::mat4& proj = frame.proj;
    const std::vector<glm::vec4>& pos = frame.pos;
    const std::vector<glm::vec3>& color = frame.color;
    const int lights = frame.lights;
    upload(scene, roles, geometryVersion);
    const gl::Program& p = impl_->program;
    auto location = [&](const char* role) -> GLint {
        const RoleBinding* b = roles.find(role);
        return b ? p.uniform(b->variable.name) : -1;
    };
    const bool cull = impl_->captures && !impl_->showsBackFaces && geometryVersion != 0;
    const std::vector<std::uint32_t> frameKey =
        cull ? viewKey(scene, view, proj, pos, color, lights, space, geometryVersion)
             : std::vector<std::uint32_t>{};
    impl_->drawnTriangles = 0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        UploadedObject& u = impl_->uploaded[i];
        if (GLint l = location("TG"); l >= 0)
            glUniformMatrix4fv(l, 1, GL_FALSE, glm::value_ptr(o.transform));
        if (GLint l = location("NormalMatrix"); l >= 0)
            glUniformMatrix3fv(l, 1, GL_FALSE, glm::value_ptr(normalMatrix(view, o.transform)));
        glBindVertexArray(u.vao.id());
        if (cull) {
            chooseView(u, o, frameKey, view, proj, scene.camera, w, h, impl_->clip, impl_->window,
                       impl_->choice);
        } else {
            u.bandKey.clear();
            u.bandCount = -1;
        }
        impl_->drawnTriangles += drawChosen(u);
        glBindVertexArray(0);
    }
    return impl_->target->readback();
}

void StudentRenderer::drawFloatTarget(const Scene& scene, const Interface& roles, LightSpace space,
                                      int outputs, const IntUniforms& ints,
                                      const std::string& objectUniform, const glm::ivec4* scissor) {
    const int w = scene.image.width, h = scene.image.height;
    Impl& m = *impl_;
    if (!m.floatFbo || m.floatWidth != w || m.floatHeight != h || m.floatOutputs != outputs) {
        m.floatFbo = gl::Framebuffer::create();
        m.floatColors.clear();
        glBindFramebuffer(GL_FRAMEBUFFER, m.floatFbo.id());
        std::vector<GLenum> buffers;
        for (int i = 0; i < outputs; ++i) {
            m.floatColors.push_back(gl::Renderbuffer::create());
            glBindRenderbuffer(GL_RENDERBUFFER, m.floatColors.back().id());
            glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, w, h);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i),
                                      GL_RENDERBUFFER, m.floatColors.back().id());
            buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
        }
        m.floatDepth = gl::Renderbuffer::create();
        glBindRenderbuffer(GL_RENDERBUFFER, m.floatDepth.id());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                  m.floatDepth.id());
        glDrawBuffers(GLsizei(buffers.size()), buffers.data());
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw GlError("the driver cannot make a " + std::to_string(w) + "x" +
                          std::to_string(h) + " framebuffer of " + std::to_string(outputs) +
                          " float colours");
        m.floatWidth = w;
        m.floatHeight = h;
        m.floatOutputs = outputs;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, m.floatFbo.id());
    glViewport(0, 0, w, h);
    // A scissor keeps the rasterisation the render's and shades only what is read.
    if (scissor) {
        glEnable(GL_SCISSOR_TEST);
        glScissor((*scissor)[0], (*scissor)[1], (*scissor)[2], (*scissor)[3]);
    }
    clearFor(scene);
    // The extra outputs start at 0: a pixel no fragment reached reads (0, 0, 0, 0) there.
    const GLfloat zero[4] = {0, 0, 0, 0};
    for (int i = 1; i < outputs; ++i)
        glClearBufferfv(GL_COLOR, i, zero);
    const Frame frame = bind(scene, roles, space);
    setInts(m.program, ints);
    upload(scene, roles, 0);
    const GLint tg = [&] {
        const RoleBinding* b = roles.find("TG");
        return b ? m.program.uniform(b->variable.name) : -1;
    }();
    const GLint nm = [&] {
        const RoleBinding* b = roles.find("NormalMatrix");
        return b ? m.program.uniform(b->variable.name) : -1;
    }();
    const GLint object = objectUniform.empty() ? -1 : m.program.uniform(objectUniform);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        if (tg >= 0)
            glUniformMatrix4fv(tg, 1, GL_FALSE, glm::value_ptr(o.transform));
        if (nm >= 0)
            glUniformMatrix3fv(nm, 1, GL_FALSE,
                               glm::value_ptr(normalMatrix(frame.view, o.transform)));
        if (object >= 0)
            glUniform1i(object, int(i));
        glBindVertexArray(m.uploaded[i].vao.id());
        if (m.apart)
            glDrawArrays(GL_TRIANGLES, 0, m.uploaded[i].count);
        else
            glDrawElements(GL_TRIANGLES, m.uploaded[i].count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
}

std::vector<glm::vec4> StudentRenderer::drawPixel(const Scene& scene, const Interface& roles,
                                                  LightSpace space, int x, int y, int outputs,
                                                  const IntUniforms& ints,
                                                  const std::string& objectUniform) {
    const int h = scene.image.height;
    const glm::ivec4 pixel(x, h - 1 - y, 1, 1); // row 0 at the top
    drawFloatTarget(scene, roles, space, outputs, ints, objectUniform, &pixel);
    glBindFramebuffer(GL_FRAMEBUFFER, impl_->floatFbo.id());
    std::vector<glm::vec4> out(static_cast<std::size_t>(outputs));
    for (int i = 0; i < outputs; ++i) {
        glReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + i));
        glReadPixels(x, h - 1 - y, 1, 1, GL_RGBA, GL_FLOAT, glm::value_ptr(out[std::size_t(i)]));
    }
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return out;
}

std::vector<std::vector<glm::vec4>>
StudentRenderer::drawFloat(const Scene& scene, const Interface& roles, LightSpace space,
                           int outputs, const IntUniforms& ints, const std::string& objectUniform,
                           const std::vector<int>& read) {
    const int w = scene.image.width, h = scene.image.height;
    drawFloatTarget(scene, roles, space, outputs, ints, objectUniform, nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, impl_->floatFbo.id());
    std::vector<std::vector<glm::vec4>> out;
    std::vector<glm::vec4> rows(std::size_t(w) * std::size_t(h));
    for (int k : read) {
        glReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + k));
        glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rows.data());
        std::vector<glm::vec4> flipped(rows.size());
        for (int y = 0; y < h; ++y)
            std::copy_n(rows.begin() + std::ptrdiff_t(y) * w, w,
                        flipped.begin() + std::ptrdiff_t(h - 1 - y) * w);
        out.push_back(std::move(flipped));
    }
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return out;
}

std::vector<glm::vec4> StudentRenderer::feedbackVertices(
    const Scene& scene, const Interface& roles, LightSpace space, std::size_t objectIndex,
    const std::array<std::uint32_t, 3>& vertices, int perVertex, const IntUniforms& ints) {
    Impl& m = *impl_;
    // A complete framebuffer bound, or the draw is refused (a surfaceless context has none).
    if (!m.target)
        m.target.emplace(1, 1, 1);
    m.target->bind();
    const Frame frame = bind(scene, roles, space);
    setInts(m.program, ints);
    upload(scene, roles, 0);
    const Object& o = scene.objects.at(objectIndex);
    if (const RoleBinding* b = roles.find("TG"); b && m.program.uniform(b->variable.name) >= 0)
        glUniformMatrix4fv(m.program.uniform(b->variable.name), 1, GL_FALSE,
                           glm::value_ptr(o.transform));
    if (const RoleBinding* b = roles.find("NormalMatrix");
        b && m.program.uniform(b->variable.name) >= 0)
        glUniformMatrix3fv(m.program.uniform(b->variable.name), 1, GL_FALSE,
                           glm::value_ptr(normalMatrix(frame.view, o.transform)));
    const auto bytes = GLsizeiptr(3 * std::size_t(perVertex) * sizeof(glm::vec4));
    if (!m.feedbackBuffer)
        m.feedbackBuffer = gl::Buffer::create();
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, m.feedbackBuffer.id());
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, m.feedbackBuffer.id());
    glBindVertexArray(m.uploaded.at(objectIndex).vao.id());
    // The three corners as points, one draw each, captured one after the other (gl_VertexID
    // is the vertex's index as in an indexed draw; WebGL2 refuses indexed draws while
    // transform feedback is active).
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    for (const std::uint32_t v : vertices)
        glDrawArrays(GL_POINTS, GLint(v), 1);
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    glBindVertexArray(0);
    std::vector<glm::vec4> out(3 * std::size_t(perVertex));
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, out.data());
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    return out;
}

} // namespace llum::check
