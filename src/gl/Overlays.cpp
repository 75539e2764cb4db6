#include "Overlays.h"

#include "llum/gl/ShaderSources.h"

#include "llum/core/Error.h"
#include "llum/core/Lighting.h"

#include <glm/gtc/type_ptr.hpp>

#include <array>

namespace llum::gl {

namespace {

StageSource stage(GLenum type, const std::string& prelude, const char* file) {
    return StageSource{type, {{"prelude", prelude}, {file, std::string(shaders::file(file))}}};
}

const std::vector<std::pair<std::string, GLuint>> ATTRIBUTES = {{"vertex", 0}, {"normal", 1}};

} // namespace

OverlayRenderer::Drawn::Drawn(Program p)
    : program(std::move(p)), proj(program.uniform("proj")), view(program.uniform("view")),
      TG(program.uniform("TG")), normalMatrix(program.uniform("NormalMatrix")),
      color(program.uniform("color")), normalLength(program.uniform("normalLength")),
      orientation(program.uniform("orientation")), markerPos(program.uniform("markerPos[0]")),
      markerColor(program.uniform("markerColor[0]")), markerSize(program.uniform("markerSize")) {}

OverlayRenderer::Drawn& OverlayRenderer::program(const std::string& variant) {
    auto it = programs_.find(variant);
    if (it != programs_.end())
        return it->second;
    const std::string prelude = "#version 330 core\n#define " + variant + "\n";
    std::vector<StageSource> stages;
    if (variant == "WIREFRAME" || variant == "MARKERS") {
        stages = {stage(GL_VERTEX_SHADER, prelude, "overlay.vert"),
                  stage(GL_FRAGMENT_SHADER, prelude, "overlay.frag")};
    } else {
        stages = {stage(GL_VERTEX_SHADER, prelude, "normals.vert"),
                  stage(GL_GEOMETRY_SHADER, prelude, "normals.geom"),
                  stage(GL_FRAGMENT_SHADER, prelude, "overlay.frag")};
    }
    return programs_.emplace(variant, Drawn(Program(stages, ATTRIBUTES))).first->second;
}

void OverlayRenderer::draw(const Scene& scene, std::span<const OverlayMesh> meshes,
                           const OverlayOptions& o, float aspect) {
    if (!o.wireframe && !o.vertexNormals && !o.faceNormals && !o.lightMarkers)
        return;
    const glm::mat4 view = scene.camera.view();
    const glm::mat4 proj = scene.camera.proj(aspect);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    auto perObject = [&](const std::string& variant, const glm::vec3& color, auto&& drawOne) {
        Drawn& d = program(variant);
        glUseProgram(d.program.id());
        glUniformMatrix4fv(d.proj, 1, GL_FALSE, glm::value_ptr(proj));
        glUniformMatrix4fv(d.view, 1, GL_FALSE, glm::value_ptr(view));
        glUniform3fv(d.color, 1, glm::value_ptr(color));
        for (const OverlayMesh& m : meshes) {
            if (d.normalLength >= 0)
                glUniform1f(d.normalLength, o.normalScale * m.normalLength);
            glUniformMatrix4fv(d.TG, 1, GL_FALSE, glm::value_ptr(m.tg));
            if (d.normalMatrix >= 0)
                glUniformMatrix3fv(d.normalMatrix, 1, GL_FALSE,
                                   glm::value_ptr(shaderNormalMatrix(view, m.tg)));
            if (d.orientation >= 0)
                glUniform1f(d.orientation, glm::determinant(glm::mat3(m.tg)) < 0.0f ? -1.0f : 1.0f);
            glBindVertexArray(m.vao);
            drawOne(m);
        }
    };

    if (o.wireframe) {
        // Pulled towards the eye so the lines win the depth test against their own faces.
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(-1.0f, -1.0f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        perObject("WIREFRAME", o.wireframeColor, [](const OverlayMesh& m) {
            glDrawElements(GL_TRIANGLES, m.indexCount, GL_UNSIGNED_INT, nullptr);
        });
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glDisable(GL_POLYGON_OFFSET_LINE);
    }
    if (o.vertexNormals)
        perObject("VERTEX_NORMALS", o.vertexNormalColor,
                  [](const OverlayMesh& m) { glDrawArrays(GL_POINTS, 0, m.vertexCount); });
    if (o.faceNormals)
        perObject("FACE_NORMALS", o.faceNormalColor, [](const OverlayMesh& m) {
            glDrawElements(GL_TRIANGLES, m.indexCount, GL_UNSIGNED_INT, nullptr);
        });
    if (o.lightMarkers && !scene.lights.empty()) {
        const std::vector<EyeLight> lights = eyeLights(scene, view);
        std::array<glm::vec4, MAX_LIGHTS> pos{};
        std::array<glm::vec3, MAX_LIGHTS> color{};
        int n = 0;
        for (std::size_t i = 0; i < lights.size() && n < MAX_LIGHTS; ++i) {
            if (lights[i].position.w == 0.0f)
                continue; // a directional light has no place to mark
            pos[std::size_t(n)] = lights[i].position;
            color[std::size_t(n)] = glm::min(lights[i].color, glm::vec3(1.0f));
            ++n;
        }
        if (n > 0) {
            Drawn& d = program("MARKERS");
            glUseProgram(d.program.id());
            glUniformMatrix4fv(d.proj, 1, GL_FALSE, glm::value_ptr(proj));
            glUniform4fv(d.markerPos, n, glm::value_ptr(pos[0]));
            glUniform3fv(d.markerColor, n, glm::value_ptr(color[0]));
            glUniform1f(d.markerSize, o.markerSize);
            if (!empty_)
                empty_ = VertexArray::create();
            glBindVertexArray(empty_.id());
            glEnable(GL_PROGRAM_POINT_SIZE);
            glDisable(GL_DEPTH_TEST); // a light is marked even behind an object
            glDrawArrays(GL_POINTS, 0, n);
            glEnable(GL_DEPTH_TEST);
        }
    }
    glBindVertexArray(0);
    glDepthFunc(GL_LESS);
}

} // namespace llum::gl
