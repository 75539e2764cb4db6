// Binds a probe scene to a student's program: attributes by the student's names, uniforms
// by role, as the lecture's application code does.
#include "CheckInternal.h"

#include "GlObjects.h"
#include "Program.h"
#include "RenderTarget.h"

#include "llum/Camera.h"
#include "llum/Error.h"

#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <optional>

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

} // namespace

// An object's buffers as the student's attributes take them.
struct UploadedObject {
    gl::VertexArray vao;
    std::vector<gl::Buffer> vbos;
    gl::Buffer indices;
    GLsizei count = 0;
};

struct StudentRenderer::Impl {
    gl::Program program;
    std::vector<ActiveVariable> attributes, uniforms;
    std::optional<gl::RenderTarget> target;
    std::vector<UploadedObject> uploaded; ///< the last render's objects
    std::uint64_t uploadedVersion = 0;    ///< their geometryVersion (0: not to be kept)
};

StudentRenderer::StudentRenderer(const ProgramSource& source)
    : impl_(new Impl{gl::Program({stage(GL_VERTEX_SHADER, source.vertex),
                                  stage(GL_FRAGMENT_SHADER, source.fragment)},
                                 {}),
                     {},
                     {},
                     {}}) {
    impl_->attributes = actives(impl_->program.id(), true);
    impl_->uniforms = actives(impl_->program.id(), false);
}

StudentRenderer::~StudentRenderer() = default;

const std::vector<ActiveVariable>& StudentRenderer::attributes() const {
    return impl_->attributes;
}
const std::vector<ActiveVariable>& StudentRenderer::uniforms() const {
    return impl_->uniforms;
}

Image StudentRenderer::render(const Scene& scene, const Interface& roles, LightSpace space,
                              std::uint64_t geometryVersion) {
    const int w = scene.image.width, h = scene.image.height;
    if (!impl_->target || impl_->target->width() != w || impl_->target->height() != h)
        impl_->target.emplace(w, h, 1);
    impl_->target->bind();
    glClearColor(scene.image.background.r, scene.image.background.g, scene.image.background.b,
                 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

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
    std::vector<glm::vec4> pos(std::size_t(slots), glm::vec4(0, 0, 0, 1));
    std::vector<glm::vec3> color(std::size_t(slots), glm::vec3(0.0f));
    for (int i = 0; i < lights; ++i) {
        const glm::vec4 world(scene.lights[std::size_t(i)].position, 1.0f);
        pos[std::size_t(i)] = space == LightSpace::World ? world : view * world;
        color[std::size_t(i)] = scene.lights[std::size_t(i)].color;
    }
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
        switch (u.type) {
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

    // One VAO per object, one VBO per attribute, as in the lecture; kept while the caller's
    // geometryVersion says the meshes are the same (the viewer, every frame).
    if (geometryVersion == 0 || geometryVersion != impl_->uploadedVersion ||
        impl_->uploaded.size() != scene.objects.size()) {
        impl_->uploaded.clear();
        for (const Object& o : scene.objects) {
            const Mesh& m = o.mesh;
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
            glBindVertexArray(0);
            impl_->uploaded.push_back(std::move(u));
        }
        impl_->uploadedVersion = geometryVersion;
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        if (GLint l = location("TG"); l >= 0)
            glUniformMatrix4fv(l, 1, GL_FALSE, glm::value_ptr(o.transform));
        if (GLint l = location("NormalMatrix"); l >= 0)
            glUniformMatrix3fv(l, 1, GL_FALSE, glm::value_ptr(normalMatrix(view, o.transform)));
        glBindVertexArray(impl_->uploaded[i].vao.id());
        glDrawElements(GL_TRIANGLES, impl_->uploaded[i].count, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }
    return impl_->target->readback();
}

} // namespace llum::check
