#include "Panel.h"

#include "Words.h"
#include "llum/lab/CameraMoves.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"
#include "llum/lab/SceneEdits.h"
#include "llum/lab/TraceView.h"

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

// A radio button of a vocabulary's value, by its name (in the panel's language).
template <class E> bool radio(Language l, E value, int& chosen) {
    const std::string name(format(value));
    return ImGui::RadioButton((shownName(l, name) + "##" + name).c_str(), &chosen, int(value));
}

bool shadingCombo(Language l, const char* id, Shading& s) {
    int i = int(s);
    std::vector<const char*> names = labels<Shading>();
    names[std::size_t(Shading::None)] = messageText("name.none", l);
    const std::string label = widget(l, id);
    const bool changed = ImGui::Combo(label.c_str(), &i, names.data(), int(names.size()));
    s = Shading(i);
    return changed;
}

void viewSection(lab::Session& st) {
    Scene& scene = st.scene;
    const Language l = st.language;
    int mode = int(scene.shading);
    for (const Named<Shading>& n : namesOf<Shading>()) {
        if (n.value != Shading::None)
            ImGui::SameLine();
        radio(l, n.value, mode);
    }
    scene.shading = Shading(mode);
    int spec = int(scene.specular);
    ImGui::TextUnformatted(messageText("lab.specular", l));
    ImGui::SameLine();
    ImGui::RadioButton("phong R.v", &spec, 0);
    ImGui::SameLine();
    ImGui::RadioButton("blinn N.H", &spec, 1);
    scene.specular = SpecularModel(spec);
    int prov = int(scene.provokingVertex);
    ImGui::TextUnformatted(messageText("view.provoking", l));
    ImGui::SameLine();
    ImGui::RadioButton(widget(l, "view.last").c_str(), &prov, 0);
    ImGui::SameLine();
    ImGui::RadioButton(widget(l, "view.first").c_str(), &prov, 1);
    scene.provokingVertex = ProvokingVertex(prov);
    ImGui::Checkbox(widget(l, "view.two-sided").c_str(), &scene.twoSided);
    ImGui::Checkbox(widget(l, "view.cull").c_str(), &scene.cullBackFaces);
    int proj = int(scene.camera.projection);
    ImGui::RadioButton(widget(l, "lab.perspective").c_str(), &proj, 0);
    ImGui::SameLine();
    ImGui::RadioButton(widget(l, "lab.orthographic").c_str(), &proj, 1);
    lab::camera::setProjection(scene.camera, Projection(proj));
    ImGui::ColorEdit3(widget(l, "lab.background").c_str(), glm::value_ptr(scene.image.background));

    ImGui::Separator();
    ImGui::TextDisabled("%s", messageText("lab.split-view", l));
    ImGui::Checkbox(widget(l, "lab.split").c_str(), &st.split.enabled);
    ImGui::SameLine();
    ImGui::Checkbox(widget(l, "lab.heat-map").c_str(), &st.split.heatMap);
    ImGui::SetNextItemWidth(110);
    shadingCombo(l, "lab.left", st.split.left);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    shadingCombo(l, "lab.right", st.split.right);
    ImGui::Checkbox(widget(l, "view.left-yours").c_str(), &st.split.yours[0]);
    ImGui::SameLine();
    ImGui::Checkbox(widget(l, "view.right-yours").c_str(), &st.split.yours[1]);

    ImGui::Separator();
    ImGui::TextDisabled("%s", messageText("view.overlays", l));
    ImGui::Checkbox(widget(l, "view.wireframe").c_str(), &st.overlays.wireframe);
    ImGui::SameLine();
    ImGui::Checkbox(widget(l, "view.light-markers").c_str(), &st.overlays.lightMarkers);
    ImGui::Checkbox(widget(l, "view.vertex-normals").c_str(), &st.overlays.vertexNormals);
    ImGui::SameLine();
    ImGui::Checkbox(widget(l, "view.face-normals").c_str(), &st.overlays.faceNormals);
    // Each object's normals at its own length (its mean edge), times this.
    ImGui::DragFloat(widget(l, "view.normal-length").c_str(), &st.overlays.normalScale, 0.01f, 0.0f,
                     10.0f);
}

void lightsSection(lab::Session& st) {
    Scene& scene = st.scene;
    const Language lang = st.language;
    ImGui::ColorEdit3(widget(lang, "view.ambient").c_str(), glm::value_ptr(scene.ambient),
                      ImGuiColorEditFlags_Float);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        ImGui::PushID(int(i));
        Light& l = scene.lights[i];
        if (ImGui::TreeNodeEx((lab::lightTitle(i, l, lang) + "##light").c_str(),
                              ImGuiTreeNodeFlags_DefaultOpen)) {
            if (l.directional)
                ImGui::DragFloat3(widget(lang, "lab.direction").c_str(),
                                  glm::value_ptr(l.direction), 0.01f);
            else
                ImGui::DragFloat3(widget(lang, "lab.position").c_str(), glm::value_ptr(l.position),
                                  0.01f);
            ImGui::ColorEdit3(widget(lang, "lab.colour").c_str(), glm::value_ptr(l.color),
                              ImGuiColorEditFlags_Float);
            int space = int(l.space);
            radio(lang, Space::World, space);
            ImGui::SameLine();
            radio(lang, Space::Eye, space);
            l.space = Space(space);
            ImGui::SameLine();
            bool attached = l.space == Space::Eye;
            if (ImGui::Checkbox(widget(lang, "view.attach").c_str(), &attached))
                st.attachLight(i, attached); // converts: the light stays where it is
            if (ImGui::Button(widget(lang, "view.remove").c_str())) {
                st.removeLight(int(i));
                ImGui::TreePop();
                ImGui::PopID();
                break;
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (scene.lights.size() < std::size_t(MAX_LIGHTS) &&
        ImGui::Button(widget(lang, "view.add-light").c_str()))
        st.addLight();
}

void objectSection(lab::Session& st) {
    Scene& scene = st.scene;
    const Language l = st.language;
    if (scene.objects.empty()) {
        ImGui::TextDisabled("%s", messageText("view.no-objects", l));
        return;
    }
    const std::vector<std::string> names = lab::objectNames(scene);
    st.selectedObject = std::clamp(st.selectedObject, 0, int(names.size()) - 1);
    if (ImGui::BeginCombo(widget(l, "lab.object").c_str(),
                          names[std::size_t(st.selectedObject)].c_str())) {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (ImGui::Selectable(names[i].c_str(), int(i) == st.selectedObject))
                st.selectedObject = int(i);
        ImGui::EndCombo();
    }
    const std::size_t i = std::size_t(st.selectedObject);
    Object& o = scene.objects[i];
    ObjectSpec& s = o.spec;
    ImGui::TextUnformatted(
        message("view.counts", l,
                {std::to_string(o.mesh.triangleCount()), std::to_string(o.mesh.vertexCount())})
            .c_str());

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
        ImGui::TextDisabled("%s", messageText("view.file-materials", l));

    bool rebuild = false;
    int normals = int(s.normals);
    ImGui::TextUnformatted(messageText("lab.normals", l));
    ImGui::SameLine();
    rebuild |= radio(l, NormalsMode::Vertex, normals);
    ImGui::SameLine();
    rebuild |= radio(l, NormalsMode::Face, normals);
    if (!s.primitive) {
        ImGui::SameLine();
        rebuild |= radio(l, NormalsMode::File, normals);
    }
    s.normals = NormalsMode(normals);
    int weighting = int(s.weighting);
    const char* weightings[] = {messageText("lab.weight.uniform", l),
                                messageText("lab.weight.area", l),
                                messageText("lab.weight.angle", l)};
    if (s.normals == NormalsMode::Vertex)
        rebuild |= ImGui::Combo(widget(l, "lab.weighting").c_str(), &weighting, weightings, 3);
    s.weighting = Weighting(weighting);
    if (s.primitive)
        for (const PrimitiveParameter& p : primitiveInfo(*s.primitive).parameters)
            rebuild |= ImGui::SliderInt(widget(l, "param." + std::string(p.name)).c_str(),
                                        &(s.*p.field), p.min, p.sliderMax);
    if (rebuild)
        st.markRebuild(i);
}

} // namespace

void Panel::draw(lab::Session& st, PanelRequests& r, const PanelStats& stats, int x, int height,
                 const std::function<void()>& yours) {
    const Language l = st.language;
    ImGui::SetNextWindowPos(ImVec2(float(x), 0.0f));
    ImGui::SetNextWindowSize(ImVec2(float(PANEL_WIDTH), float(height)));
    ImGui::Begin("llum", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextUnformatted(message("view.summary", l,
                                   {std::to_string(st.triangles()), std::to_string(stats.viewWidth),
                                    std::to_string(stats.viewHeight)})
                               .c_str());
    // First: a student who opened a pair reads its errors and diagnosis here.
    if (yours && ImGui::CollapsingHeader(widget(l, "lab.your-shaders").c_str(),
                                         ImGuiTreeNodeFlags_DefaultOpen))
        yours();
    if (ImGui::CollapsingHeader(widget(l, "view.shading-and-view").c_str(),
                                ImGuiTreeNodeFlags_DefaultOpen))
        viewSection(st);
    if (st.split.enabled && st.split.heatMap)
        ImGui::TextUnformatted(
            message("lab.heat-max", l, {std::to_string(stats.heatMapMax)}).c_str());
    if (ImGui::CollapsingHeader(widget(l, "lab.lights").c_str(), ImGuiTreeNodeFlags_DefaultOpen))
        lightsSection(st);
    if (ImGui::CollapsingHeader(widget(l, "lab.object-section").c_str(),
                                ImGuiTreeNodeFlags_DefaultOpen))
        objectSection(st);
    if (!st.inspected)
        ImGui::TextDisabled("%s", messageText("view.click-hint", l));
    if (ImGui::CollapsingHeader(widget(l, "view.files").c_str())) {
        ImGui::InputText("##open", &openPath_);
        ImGui::SameLine();
        if (ImGui::Button(widget(l, "view.open").c_str()) && !openPath_.empty())
            r.open = openPath_;
        ImGui::InputText("##save", &savePath_);
        ImGui::SameLine();
        if (ImGui::Button(widget(l, "view.save").c_str()) && !savePath_.empty())
            r.save = savePath_;
        ImGui::InputText("##shot", &screenshotPath_);
        ImGui::SameLine();
        if (ImGui::Button(widget(l, "view.screenshot").c_str()) && !screenshotPath_.empty())
            r.screenshot = screenshotPath_;
        ImGui::TextDisabled("%s", messageText("view.drop-hint", l));
    }
    if (!st.status.empty())
        ImGui::TextWrapped("%s", st.status.c_str());
    ImGui::TextDisabled("%s", stats.device.c_str());
    ImGui::End();
}

void drawInspector(const lab::Session& st, int windowWidth, int height) {
    if (!st.inspected)
        return;
    const float h = float(height);
    ImGui::SetNextWindowPos(ImVec2(float(windowWidth - PANEL_WIDTH), 0.45f * h),
                            ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(float(PANEL_WIDTH), 0.55f * h), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(160, 80), ImVec2(FLT_MAX, FLT_MAX));
    ImGui::SetNextWindowBgAlpha(1.0f); // opaque: it first lies over the panel
    const Language l = st.language;
    ImGui::Begin(widget(l, "view.inspector").c_str(), nullptr, ImGuiWindowFlags_NoCollapse);
    // Views are numbered as the script's `inspect X Y VIEW` numbers them.
    ImGui::TextWrapped("%s",
                       message("view.inspected", l,
                               {std::to_string(st.inspected->x), std::to_string(st.inspected->y),
                                std::to_string(st.inspectedView)})
                           .c_str());
    ImGui::Separator();
    ImGui::PushTextWrapPos(0.0f);
    if (st.inspectedYours()) {
        if (st.tracing)
            ImGui::TextDisabled("%s", messageText("view.tracing", l));
        else
            drawTrace(st.trace, l);
        ImGui::Separator();
    }
    ImGui::TextUnformatted(st.inspection.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
}

void drawTrace(const std::string& trace, Language l) {
    // The line marked >>> is where the student's value first leaves the reference's.
    const ImVec4 departure(1.0f, 0.55f, 0.2f, 1.0f), value(0.6f, 0.85f, 1.0f, 1.0f),
        good(0.45f, 0.9f, 0.45f, 1.0f), bad(1.0f, 0.4f, 0.35f, 1.0f);
    // First what to look at, without scrolling: the departure with the source line above it,
    // and whether the trace is the drawn pixel.
    const lab::TraceView t = lab::traceView(trace);
    if (t.departure) {
        ImGui::TextColored(departure, "%s", messageText("view.departure", l));
        if (t.before)
            ImGui::TextUnformatted(t.before->c_str());
        ImGui::TextColored(departure, "%s", t.departureLine.c_str());
    }
    for (const lab::TraceLine& v : t.verdicts)
        ImGui::TextColored(v.kind == lab::TraceLine::Match ? good : bad, "%s", v.text.c_str());
    if (t.separated)
        ImGui::Separator();
    for (const lab::TraceLine& line : t.lines) {
        switch (line.kind) {
        case lab::TraceLine::Departure:
            ImGui::TextColored(departure, "%s", line.text.c_str());
            break;
        case lab::TraceLine::Match:
            ImGui::TextColored(good, "%s", line.text.c_str());
            break;
        case lab::TraceLine::Mismatch:
            ImGui::TextColored(bad, "%s", line.text.c_str());
            break;
        case lab::TraceLine::Value:
            ImGui::TextColored(value, "%s", line.text.c_str());
            break;
        case lab::TraceLine::Plain:
            ImGui::TextUnformatted(line.text.c_str());
            break;
        }
    }
}

void drawHelp(int viewWidth, int viewHeight, Language l) {
    (void)viewHeight;
    ImGui::SetNextWindowPos(ImVec2(float(viewWidth) * 0.5f, 40.0f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin(widget(l, "view.keys").c_str(), nullptr,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse);
    for (const auto& [key, does] : lab::keyHelp(l)) {
        ImGui::TextUnformatted(key.c_str());
        ImGui::SameLine(230.0f);
        ImGui::TextUnformatted(does.c_str());
    }
    ImGui::End();
}

} // namespace llum::viewer
