#include "Panel.h"

#include "CameraController.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"
#include "llum/lab/SceneEdits.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace llum::viewer {

namespace {

// A vocabulary's names for ImGui (the table's are literals: each ends in a NUL).
template <class E> std::vector<const char*> labels() {
    std::vector<const char*> out;
    for (const Named<E>& n : namesOf<E>())
        out.push_back(n.name.data());
    return out;
}

// A radio button of a vocabulary's value, by its name.
template <class E> bool radio(E value, int& chosen) {
    return ImGui::RadioButton(format(value).data(), &chosen, int(value));
}

bool shadingCombo(const char* label, Shading& s) {
    int i = int(s);
    static const std::vector<const char*> names = labels<Shading>();
    const bool changed = ImGui::Combo(label, &i, names.data(), int(names.size()));
    s = Shading(i);
    return changed;
}

void viewSection(ViewerState& st) {
    Scene& scene = st.scene;
    int mode = int(scene.shading);
    for (const Named<Shading>& n : namesOf<Shading>()) {
        if (n.value != Shading::None)
            ImGui::SameLine();
        radio(n.value, mode);
    }
    scene.shading = Shading(mode);
    int spec = int(scene.specular);
    ImGui::Text("specular");
    ImGui::SameLine();
    ImGui::RadioButton("phong R.v", &spec, 0);
    ImGui::SameLine();
    ImGui::RadioButton("blinn N.H", &spec, 1);
    scene.specular = SpecularModel(spec);
    int prov = int(scene.provokingVertex);
    ImGui::Text("provoking vertex");
    ImGui::SameLine();
    ImGui::RadioButton("last", &prov, 0);
    ImGui::SameLine();
    ImGui::RadioButton("first", &prov, 1);
    scene.provokingVertex = ProvokingVertex(prov);
    ImGui::Checkbox("two-sided lighting", &scene.twoSided);
    ImGui::Checkbox("cull back faces (extension)", &scene.cullBackFaces);
    int proj = int(scene.camera.projection);
    ImGui::RadioButton("perspective", &proj, 0);
    ImGui::SameLine();
    ImGui::RadioButton("orthographic", &proj, 1);
    camera::setProjection(scene.camera, Projection(proj));
    ImGui::ColorEdit3("background", glm::value_ptr(scene.image.background));

    ImGui::Separator();
    ImGui::TextDisabled("split view");
    ImGui::Checkbox("split", &st.split.enabled);
    ImGui::SameLine();
    ImGui::Checkbox("difference heat map", &st.split.heatMap);
    ImGui::SetNextItemWidth(110);
    shadingCombo("left", st.split.left);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    shadingCombo("right", st.split.right);
    ImGui::Checkbox("left: yours", &st.split.yours[0]);
    ImGui::SameLine();
    ImGui::Checkbox("right: yours", &st.split.yours[1]);

    ImGui::Separator();
    ImGui::TextDisabled("overlays");
    ImGui::Checkbox("wireframe", &st.overlays.wireframe);
    ImGui::SameLine();
    ImGui::Checkbox("light markers", &st.overlays.lightMarkers);
    ImGui::Checkbox("vertex normals", &st.overlays.vertexNormals);
    ImGui::SameLine();
    ImGui::Checkbox("face normals", &st.overlays.faceNormals);
    // Each object's normals at its own length (its mean edge), times this.
    ImGui::DragFloat("normal length x", &st.overlays.normalScale, 0.01f, 0.0f, 10.0f);
}

void lightsSection(ViewerState& st) {
    Scene& scene = st.scene;
    ImGui::ColorEdit3("ambient Ia", glm::value_ptr(scene.ambient), ImGuiColorEditFlags_Float);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        ImGui::PushID(int(i));
        Light& l = scene.lights[i];
        const std::string title = "light " + std::to_string(i) +
                                  (l.directional ? " (directional)" : "") +
                                  (l.space == Space::Eye ? " [eye]" : " [world]");
        if (ImGui::TreeNodeEx(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
            if (l.directional)
                ImGui::DragFloat3("direction", glm::value_ptr(l.direction), 0.01f);
            else
                ImGui::DragFloat3("position", glm::value_ptr(l.position), 0.01f);
            ImGui::ColorEdit3("colour If", glm::value_ptr(l.color), ImGuiColorEditFlags_Float);
            int space = int(l.space);
            radio(Space::World, space);
            ImGui::SameLine();
            radio(Space::Eye, space);
            l.space = Space(space);
            ImGui::SameLine();
            bool attached = l.space == Space::Eye;
            if (ImGui::Checkbox("attach to camera", &attached))
                st.attachLight(i, attached); // converts: the light stays where it is
            if (ImGui::Button("remove")) {
                st.removeLight(int(i));
                ImGui::TreePop();
                ImGui::PopID();
                break;
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (scene.lights.size() < std::size_t(MAX_LIGHTS) && ImGui::Button("add a light"))
        st.addLight();
}

void objectSection(ViewerState& st) {
    Scene& scene = st.scene;
    if (scene.objects.empty()) {
        ImGui::TextDisabled("no objects");
        return;
    }
    std::vector<std::string> names;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectSpec& s = scene.objects[i].spec;
        names.push_back(std::to_string(i) + ": " +
                        (s.primitive ? std::string(primitiveInfo(*s.primitive).name)
                                     : s.mesh.filename().string()));
    }
    st.selectedObject = std::clamp(st.selectedObject, 0, int(names.size()) - 1);
    if (ImGui::BeginCombo("object", names[std::size_t(st.selectedObject)].c_str())) {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (ImGui::Selectable(names[i].c_str(), int(i) == st.selectedObject))
                st.selectedObject = int(i);
        ImGui::EndCombo();
    }
    const std::size_t i = std::size_t(st.selectedObject);
    Object& o = scene.objects[i];
    ObjectSpec& s = o.spec;
    ImGui::Text("%zu triangles, %zu vertices", o.mesh.triangleCount(), o.mesh.vertexCount());

    Material m = s.material.value_or(Material::defaults());
    bool mat = false;
    mat |= ImGui::ColorEdit3("ka (matamb)", glm::value_ptr(m.ambient), ImGuiColorEditFlags_Float);
    mat |= ImGui::ColorEdit3("kd (matdiff)", glm::value_ptr(m.diffuse), ImGuiColorEditFlags_Float);
    mat |= ImGui::ColorEdit3("ks (matspec)", glm::value_ptr(m.specular), ImGuiColorEditFlags_Float);
    mat |= ImGui::DragFloat("n (matshin)", &m.shininess, 0.5f, 0.0f, 4096.0f);
    if (mat) {
        try {
            st.setMaterial(i, lab::edit::material(m)); // a value typed in is checked too
        } catch (const Error& e) {
            st.status = e.what();
        }
    }
    if (!s.material)
        ImGui::TextDisabled("(the file's materials; editing sets one for the object)");

    bool rebuild = false;
    int normals = int(s.normals);
    ImGui::Text("normals");
    ImGui::SameLine();
    rebuild |= radio(NormalsMode::Vertex, normals);
    ImGui::SameLine();
    rebuild |= radio(NormalsMode::Face, normals);
    if (!s.primitive) {
        ImGui::SameLine();
        rebuild |= radio(NormalsMode::File, normals);
    }
    s.normals = NormalsMode(normals);
    int weighting = int(s.weighting);
    const char* weightings[] = {"uniform (lecture)", "area", "angle"};
    if (s.normals == NormalsMode::Vertex)
        rebuild |= ImGui::Combo("weighting", &weighting, weightings, 3);
    s.weighting = Weighting(weighting);
    if (s.primitive)
        for (const PrimitiveParameter& p : primitiveInfo(*s.primitive).parameters)
            rebuild |=
                ImGui::SliderInt(std::string(p.name).c_str(), &(s.*p.field), p.min, p.sliderMax);
    if (rebuild)
        st.markRebuild(i);
}

} // namespace

void Panel::draw(ViewerState& st, PanelRequests& r, const PanelStats& stats, int x, int height,
                 const std::function<void()>& yours) {
    ImGui::SetNextWindowPos(ImVec2(float(x), 0.0f));
    ImGui::SetNextWindowSize(ImVec2(float(PANEL_WIDTH), float(height)));
    ImGui::Begin("llum", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::Text("%zu triangles, view %dx%d", st.triangles(), stats.viewWidth, stats.viewHeight);
    // First: a student who opened a pair reads its errors and diagnosis here.
    if (yours && ImGui::CollapsingHeader("Your shaders", ImGuiTreeNodeFlags_DefaultOpen))
        yours();
    if (ImGui::CollapsingHeader("Shading and view", ImGuiTreeNodeFlags_DefaultOpen))
        viewSection(st);
    if (st.split.enabled && st.split.heatMap)
        ImGui::Text("heat map: largest difference %d/255", stats.heatMapMax);
    if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen))
        lightsSection(st);
    if (ImGui::CollapsingHeader("Object", ImGuiTreeNodeFlags_DefaultOpen))
        objectSection(st);
    if (!st.inspected)
        ImGui::TextDisabled("click a pixel in the view: what the pipeline computes there");
    if (ImGui::CollapsingHeader("Files")) {
        ImGui::InputText("##open", &openPath_);
        ImGui::SameLine();
        if (ImGui::Button("open") && !openPath_.empty())
            r.open = openPath_;
        ImGui::InputText("##save", &savePath_);
        ImGui::SameLine();
        if (ImGui::Button("save scene") && !savePath_.empty())
            r.save = savePath_;
        ImGui::InputText("##shot", &screenshotPath_);
        ImGui::SameLine();
        if (ImGui::Button("screenshot") && !screenshotPath_.empty())
            r.screenshot = screenshotPath_;
        ImGui::TextDisabled("or drop a model or scene on the window");
    }
    if (!st.status.empty())
        ImGui::TextWrapped("%s", st.status.c_str());
    ImGui::TextDisabled("%s", stats.device.c_str());
    ImGui::End();
}

void drawInspector(const ViewerState& st, int windowWidth, int height) {
    if (!st.inspected)
        return;
    const float h = float(height);
    ImGui::SetNextWindowPos(ImVec2(float(windowWidth - PANEL_WIDTH), 0.45f * h),
                            ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(float(PANEL_WIDTH), 0.55f * h), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(160, 80), ImVec2(FLT_MAX, FLT_MAX));
    ImGui::SetNextWindowBgAlpha(1.0f); // opaque: it first lies over the panel
    ImGui::Begin("Pixel inspector", nullptr, ImGuiWindowFlags_NoCollapse);
    // Views are numbered as the script's `inspect X Y VIEW` numbers them.
    ImGui::TextWrapped("pixel (%d, %d) of view %d: llum explain", st.inspected->x, st.inspected->y,
                       st.inspectedView);
    ImGui::Separator();
    ImGui::PushTextWrapPos(0.0f);
    if (st.inspectedYours()) {
        if (st.tracing)
            ImGui::TextDisabled("yours: tracing your program at this pixel...");
        else
            drawTrace(st.trace);
        ImGui::Separator();
    }
    ImGui::TextUnformatted(st.inspection.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
}

void drawTrace(const std::string& trace) {
    // The line marked >>> is where the student's value first leaves the reference's.
    const ImVec4 departure(1.0f, 0.55f, 0.2f, 1.0f), value(0.6f, 0.85f, 1.0f, 1.0f),
        good(0.45f, 0.9f, 0.45f, 1.0f), bad(1.0f, 0.4f, 0.35f, 1.0f);
    // First what to look at, without scrolling: the departure with the source line above it,
    // and whether the trace is the drawn pixel.
    const std::size_t mark = trace.find("  >>> |");
    if (mark != std::string::npos) {
        // The start of the line before the one at `line` (a line's start), or 0.
        auto previous = [&](std::size_t line) {
            const std::size_t nl = line < 2 ? std::string::npos : trace.rfind('\n', line - 2);
            return nl == std::string::npos ? std::size_t(0) : nl + 1;
        };
        std::size_t from = previous(mark);
        while (from > 0 && trace.compare(from, 7, "      |") == 0) // values: up to their line
            from = previous(from);
        const std::size_t end = trace.find('\n', mark);
        ImGui::TextColored(departure, "the first departure:");
        if (mark > from) // without its line end
            ImGui::TextUnformatted(trace.substr(from, mark - from - 1).c_str());
        ImGui::TextColored(departure, "%s", trace.substr(mark, end - mark).c_str());
    }
    for (const char* verdict : {"matches the drawn pixel", "does NOT match"}) {
        const std::size_t v = trace.find(verdict);
        if (v == std::string::npos)
            continue;
        const std::size_t from = trace.rfind('\n', v), end = trace.find('\n', v);
        const std::size_t b = from == std::string::npos ? 0 : from + 1;
        ImGui::TextColored(verdict[0] == 'm' ? good : bad, "%s",
                           trace.substr(b, end == std::string::npos ? end : end - b).c_str());
    }
    if (mark != std::string::npos || trace.find("match") != std::string::npos)
        ImGui::Separator();
    std::size_t at = 0;
    while (at < trace.size()) {
        std::size_t end = trace.find('\n', at);
        if (end == std::string::npos)
            end = trace.size();
        const std::string line = trace.substr(at, end - at);
        at = end + 1;
        if (line.find(">>>") != std::string::npos)
            ImGui::TextColored(departure, "%s", line.c_str());
        else if (line.find("matches the drawn pixel") != std::string::npos)
            ImGui::TextColored(good, "%s", line.c_str());
        else if (line.find("does NOT match") != std::string::npos || line.rfind("yours: ", 0) == 0)
            ImGui::TextColored(bad, "%s", line.c_str());
        else if (line.rfind("      |", 0) == 0) // a value under its line
            ImGui::TextColored(value, "%s", line.c_str());
        else
            ImGui::TextUnformatted(line.c_str());
    }
}

void drawHelp(int viewWidth, int viewHeight) {
    (void)viewHeight;
    ImGui::SetNextWindowPos(ImVec2(float(viewWidth) * 0.5f, 40.0f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("keys", nullptr,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse);
    static const char* KEYS[][2] = {
        {"left drag", "orbit (on a light marker: move the light)"},
        {"middle drag, shift + left drag", "pan"},
        {"wheel", "zoom"},
        {"click", "pick a pixel for the inspector"},
        {"1 2 3 4", "shading none / flat / gouraud / phong"},
        {"R", "reset the camera"},
        {"F", "frame the scene"},
        {"O", "perspective / orthographic"},
        {"S", "split view on / off"},
        {"D", "difference heat map on / off"},
        {"W", "wireframe"},
        {"N", "vertex normals"},
        {"L", "light markers"},
        {"P", "screenshot of the 3D view (PNG)"},
        {"H", "this help"},
        {"Esc", "quit"},
    };
    for (const auto& k : KEYS) {
        ImGui::TextUnformatted(k[0]);
        ImGui::SameLine(230.0f);
        ImGui::TextUnformatted(k[1]);
    }
    ImGui::End();
}

} // namespace llum::viewer
