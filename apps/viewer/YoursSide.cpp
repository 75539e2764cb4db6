#include "YoursSide.h"

#include "Viewer.h"

#include "llum/Error.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>

namespace llum::viewer {

namespace fs = std::filesystem;

namespace {

// How long a script waits: for a pair to be tried (the trial's own limit and a fork), for a
// change on disk, for a whole llum check (its probes take seconds on llvmpipe).
// A probe's scene is drawn at the view's size; this is only its file's.
constexpr int PROBE_SIZE = 96;
constexpr double SETTLE_SECONDS = 30.0, CHANGE_SECONDS = 10.0, CHECK_SECONDS = 300.0;

void printLine(const std::string& text) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

} // namespace

YoursSide::YoursSide(const ViewerOptions& options)
    : shaders_(options.checkOptions, options.self, options.checkArguments),
      check_(options.self, options.checkArguments) {}

void YoursSide::open(const fs::path& vertex, const fs::path& fragment, ViewerState& state) {
    shaders_.open(vertex, fragment);
    vertexPath_ = vertex.string();
    fragmentPath_ = fragment.string();
    if (!state.split.enabled || (!state.split.yours[0] && !state.split.yours[1])) {
        state.split.enabled = true;
        state.split.heatMap = true;
        state.split.yours = {true, false};
        state.split.right = Shading::Phong;
    }
}

bool YoursSide::drop(const fs::path& file, ViewerState& state) {
    const std::string ext = file.extension().string();
    if (ext != ".vert" && ext != ".frag")
        return false;
    (ext == ".vert" ? vertexPath_ : fragmentPath_) = file.string();
    if (!vertexPath_.empty() && !fragmentPath_.empty())
        open(vertexPath_, fragmentPath_, state);
    return true;
}

void YoursSide::showProbe(const std::string& id, ViewerState& state) {
    std::string ids;
    for (auto& [name, scene] : check::probeScenes(PROBE_SIZE)) {
        if (name == id) {
            state.setScene(std::move(scene), "");
            state.home = state.scene.camera;
            state.status = "llum check's probe " + id;
            return;
        }
        ids += (ids.empty() ? "" : ", ") + name;
    }
    throw Error("probe " + id + ": no such probe (llum check's are " + ids + ")");
}

void YoursSide::startCheck() {
    check_.start(shaders_.vertexFile(), shaders_.fragmentFile(), shaders_.generation());
    checkedGeneration_ = shaders_.generation();
}

void YoursSide::update(ViewerState& state, bool scripted) {
    shaders_.update();
    state.shaderNames = shaders_.drawnNames();
    state.yoursGeneration = shaders_.generation();
    if (shaders_.generation() > 0 && shaders_.generation() != checkedGeneration_)
        startCheck(); // every good reload
    check_.poll();
    reference_.reset();
    if (check_.generation() == shaders_.generation() && shaders_.generation() > 0 &&
        check_.fixedLight()) {
        reference_ = *check_.fixedLight();
        if (!check_.fixedLightColour() && !state.scene.lights.empty())
            reference_->color = state.scene.lights[0].color; // If is a uniform: the scene's
    }
    // As ViewRenderer lights the reference sides: only while a process of the student's draws.
    state.referenceLight = server() ? reference_ : std::nullopt;
    followStage(state, scripted);
    if (scripted && shaders_.status() != printed_) {
        printed_ = shaders_.status();
        printLine("llum view: " + printed_);
        if (!shaders_.error().empty() && printed_.find(shaders_.error()) == std::string::npos)
            printLine(shaders_.error());
    }
}

void YoursSide::followStage(ViewerState& state, bool scripted) {
    const int g = shaders_.generation();
    if (g == 0 || check_.generation() != g) {
        state.yoursStage.clear(); // not known for this version yet
        return;
    }
    state.yoursStage = check_.stage();
    if (stageFollowed_ == g || state.yoursStage.empty())
        return;
    stageFollowed_ = g;
    // Once per version: the user may pick another shading for the reference afterwards (its
    // label then says that the student's stage differs).
    if (!state.split.enabled || state.split.yours[0] == state.split.yours[1])
        return;
    const Shading follows = state.yoursStage == "per-vertex" ? Shading::Gouraud : Shading::Phong;
    Shading& reference = state.split.yours[0] ? state.split.right : state.split.left;
    if (scripted && reference != follows)
        printLine("llum view: the reference follows your program's stage: " + state.yoursStage +
                  ", so " + toString(follows));
    reference = follows;
}

void YoursSide::apply(const WindowAction& a, ViewerState& state) {
    const char* command = a.kind == WindowAction::Reload ? "reload" : "wait-reload";
    switch (a.kind) {
    case WindowAction::Shaders:
        open(a.path, a.second, state);
        startWait(Wait::Settle);
        break;
    case WindowAction::Reload:
    case WindowAction::WaitReload:
        if (!active())
            throw Error(std::string(command) + ": no shaders open (shaders VERT FRAG first)");
        if (a.kind == WindowAction::Reload)
            reload();
        startWait(a.kind == WindowAction::Reload ? Wait::Settle : Wait::Change);
        break;
    case WindowAction::Check:
        startWait(Wait::Check);
        break;
    case WindowAction::Probe:
        showProbe(a.path, state);
        break;
    default:
        break;
    }
}

void YoursSide::startWait(Wait w) {
    if (w == Wait::Check && !active())
        throw Error("check: no shaders open (shaders VERT FRAG first)");
    if (w == Wait::Change)
        waitFrom_ = shaders_.changesSeen();
    if (w == Wait::Check && (checkedGeneration_ != shaders_.generation() ||
                             (!check_.running() && check_.generation() != checkedGeneration_)))
        startCheck(); // a pair that never compiled is checked too: its verdict is "error"
    wait_ = w;
    waitStart_ = std::chrono::steady_clock::now();
}

bool YoursSide::waiting() {
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - waitStart_).count();
    switch (wait_) {
    case Wait::None:
        return false;
    case Wait::Settle:
        if (shaders_.settled())
            break;
        if (waited > SETTLE_SECONDS)
            throw Error("the shaders were not tried within " + std::to_string(int(SETTLE_SECONDS)) +
                        " s");
        return true;
    case Wait::Change:
        if (shaders_.changesSeen() > waitFrom_ && shaders_.settled())
            break;
        if (waited > CHANGE_SECONDS)
            throw Error("wait-reload: neither shader changed on disk within " +
                        std::to_string(int(CHANGE_SECONDS)) + " s");
        return true;
    case Wait::Check:
        if (!shaders_.settled() || check_.running() || check_.generation() != checkedGeneration_) {
            if (waited > CHECK_SECONDS)
                throw Error("check: llum check did not finish within " +
                            std::to_string(int(CHECK_SECONDS)) + " s");
            return true;
        }
        if (check_.json().empty())
            throw Error("check: " + check_.error());
        printLine(check_.json());
        break;
    }
    wait_ = Wait::None;
    return false;
}

void YoursSide::drawPanel(ViewerState& state) {
    ImGui::InputText("vertex", &vertexPath_);
    ImGui::InputText("fragment", &fragmentPath_);
    if (ImGui::Button("open pair") && !vertexPath_.empty() && !fragmentPath_.empty())
        open(vertexPath_, fragmentPath_, state);
    ImGui::SameLine();
    if (ImGui::Button("reload") && active())
        reload();
    if (!active()) {
        ImGui::TextDisabled("no shaders open: llum view --shaders A.vert B.frag");
        return;
    }
    ImGui::TextWrapped("%s", shaders_.status().c_str());
    if (!shaders_.error().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 100, 255));
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(shaders_.error().c_str());
        ImGui::PopTextWrapPos();
        ImGui::PopStyleColor();
    }
    ImGui::Separator();
    if (check_.running() || (shaders_.generation() > 0 && check_.generation() < 0)) {
        ImGui::TextDisabled("llum check: running in the background...");
    } else if (check_.generation() >= 0) {
        ImGui::Text("llum check: %s (%.1f s)%s", check_.verdict().c_str(), check_.seconds(),
                    check_.generation() == shaders_.generation() ? "" : ", of an older version");
        if (!check_.error().empty())
            ImGui::TextWrapped("%s", check_.error().c_str());
        for (const CheckFinding& f : check_.findings())
            ImGui::TextWrapped("%s (%.0f%%): %s", f.id.c_str(), 100.0 * f.confidence,
                               f.text.c_str());
        if (const Light* l = referenceLight()) {
            const glm::vec3 v = l->directional ? l->direction : l->position;
            ImGui::TextWrapped("your shader fixes the light: the reference is lit by the %s llum "
                               "check read back, (%.2f, %.2f, %.2f) in %s",
                               l->directional ? "direction" : "position", v.x, v.y, v.z,
                               l->space == Space::World ? "SCA" : "SCO");
        }
        if (!state.yoursStage.empty())
            ImGui::TextWrapped("your program lights per %s: the reference beside it is %s",
                               state.yoursStage == "per-vertex" ? "vertex" : "fragment",
                               state.yoursStage == "per-vertex" ? "gouraud" : "phong");
        for (const std::string& p : check_.failedProbes())
            if (ImGui::Button(("show probe " + p).c_str()))
                showProbe(p, state); // errors cannot happen: the id is llum check's own
    }
}

} // namespace llum::viewer
