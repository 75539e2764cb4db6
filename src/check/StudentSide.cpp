#include "llum/check/StudentSide.h"

#include "llum/core/Error.h"

#include <cstdio>
#include <utility>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

// How long a script waits: for a pair to be tried (the trial's own limit and a fork), for a
// change on disk, for a whole llum check (its probes take seconds on llvmpipe).
// A probe's scene is drawn at the view's size; this is only its file's.
constexpr int PROBE_SIZE = 96;
constexpr double SETTLE_SECONDS = 30.0, CHANGE_SECONDS = 10.0, CHECK_SECONDS = 300.0;
// A trace or a watch ends by its own deadline (StudentTools.h); this only guards the script.
constexpr double TOOL_WAIT_SECONDS = 30.0;
// Interactively, a trace or a watch starts once what it shows has held still this long: a drag
// of the camera does not start (and kill) a process every frame.
constexpr double STILL_SECONDS = 0.15;

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

CheckLines checkLines(const CheckFacts& f, Language l) {
    CheckLines out;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f", f.seconds);
    const std::string verdict = "verdict." + f.verdict;
    out.result = message("view.check-result", l,
                         {hasMessage(verdict) ? messageText(verdict, l) : f.verdict, seconds}) +
                 (f.older ? messageText("view.older", l) : "");
    if (!f.error.empty())
        out.lines.push_back(f.error);
    for (const CheckFinding& finding : f.findings) {
        // The mistake's sentence in the student's language where the catalogue has it; the
        // diagnosis's own details are English.
        const std::string id = "mistake." + finding.id;
        char share[32];
        std::snprintf(share, sizeof share, " (%.0f%%): ", 100.0 * finding.confidence);
        out.lines.push_back(
            finding.id + share +
            (l != Language::English && hasMessage(id) ? messageText(id, l) : finding.text));
    }
    if (const Light* light = f.fixedLight) {
        const glm::vec3 v = light->directional ? light->direction : light->position;
        char at[96];
        std::snprintf(at, sizeof at, "(%.2f, %.2f, %.2f)", v.x, v.y, v.z);
        out.lines.push_back(
            message("view.fixed-light", l,
                    {messageText(light->directional ? "lab.direction" : "lab.position", l), at,
                     light->space == Space::World ? "SCA" : "SCO"}));
    }
    if (!f.stage.empty())
        out.lines.push_back(
            messageText(f.stage == "per-vertex" ? "view.stage-vertex" : "view.stage-fragment", l));
    return out;
}

CheckLines StudentSide::checkLines(const lab::Session& state) const {
    CheckFacts f{check_.verdict(),
                 check_.error(),
                 state.yoursStage,
                 check_.seconds(),
                 check_.generation() != shaders_.generation(),
                 check_.findings(),
                 referenceLight()};
    return check::checkLines(f, state.language);
}

StudentSide::StudentSide(CheckOptions options, const fs::path& llum,
                         const std::vector<std::string>& arguments, std::FILE* out)
    : shaders_(std::move(options), llum, arguments), check_(llum, arguments),
      tools_(llum, arguments), out_(out) {}

void StudentSide::print(const std::string& text) const {
    std::fwrite(text.data(), 1, text.size(), out_);
    std::fputc('\n', out_);
    std::fflush(out_);
}

void StudentSide::open(const fs::path& vertex, const fs::path& fragment, lab::Session& state) {
    shaders_.open(vertex, fragment);
    vertexPath = vertex.string();
    fragmentPath = fragment.string();
    if (!state.split.enabled || (!state.split.yours[0] && !state.split.yours[1])) {
        state.split.enabled = true;
        state.split.heatMap = true;
        state.split.yours = {true, false};
        state.split.right = Shading::Phong;
    }
}

bool StudentSide::drop(const fs::path& file, lab::Session& state) {
    const std::string ext = file.extension().string();
    if (ext != ".vert" && ext != ".frag")
        return false;
    (ext == ".vert" ? vertexPath : fragmentPath) = file.string();
    if (!vertexPath.empty() && !fragmentPath.empty())
        open(vertexPath, fragmentPath, state);
    return true;
}

void StudentSide::showProbe(const std::string& id, lab::Session& state) {
    std::string ids;
    for (auto& [name, scene] : probeScenes(PROBE_SIZE)) {
        if (name == id) {
            state.setScene(std::move(scene), "");
            state.home = state.scene.camera;
            state.status = message("view.probe", state.language, {id});
            return;
        }
        ids += (ids.empty() ? "" : ", ") + name;
    }
    throw Error("probe " + id + ": no such probe (llum check's are " + ids + ")");
}

void StudentSide::startCheck() {
    check_.start(shaders_.vertexFile(), shaders_.fragmentFile(), shaders_.generation());
    checkedGeneration_ = shaders_.generation();
}

void StudentSide::update(lab::Session& state, bool scripted, int viewWidth, int viewHeight) {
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
    tools_.poll();
    updateTrace(state, scripted);
    updateWatch(state, scripted, viewWidth, viewHeight);
    if (scripted && shaders_.status() != printed_) {
        printed_ = shaders_.status();
        print("llum view: " + printed_);
        if (!shaders_.error().empty() && printed_.find(shaders_.error()) == std::string::npos)
            print(shaders_.error());
    }
}

void StudentSide::followStage(lab::Session& state, bool scripted) {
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
    if (const std::optional<Shading> follows = state.followStage(); follows && scripted)
        print("llum view: the reference follows your program's stage: " + state.yoursStage +
              ", so " + toString(*follows));
}

void StudentSide::updateTrace(lab::Session& state, bool scripted) {
    if (state.inspections != inspectionSeen_) {
        inspectionSeen_ = state.inspections;
        inspectionSince_ = Clock::now();
    }
    if (inspectionTraced_ == state.inspections) {
        if (state.tracing && !tools_.tracing()) {
            state.trace = tools_.traceText();
            state.tracing = false;
        }
        return;
    }
    if (!state.inspectedYours()) {
        inspectionTraced_ = state.inspections;
        state.tracing = false;
        return;
    }
    if (shaders_.generation() == 0) {
        inspectionTraced_ = state.inspections;
        state.trace = "yours: no program of yours has drawn yet: nothing to trace\n";
        state.tracing = false;
        return;
    }
    state.tracing = true; // the inspector says so until the trace is there
    if (!scripted && since(inspectionSince_) < STILL_SECONDS)
        return;
    const int n = state.split.views();
    {
        const StudentView view(state.scene, state.inspectedArea.x / n, state.inspectedArea.y,
                               state.split.referenceShading(state.inspectedView));
        tools_.trace(state.scene, shaders_.drawnPair(), state.inspected->x, state.inspected->y);
    }
    inspectionTraced_ = state.inspections;
    if (!tools_.tracing()) { // it could not start: the text says why
        state.trace = tools_.traceText();
        state.tracing = false;
    }
}

void StudentSide::updateWatch(lab::Session& state, bool scripted, int viewWidth, int viewHeight) {
    if (state.watch.empty()) {
        tools_.stopWatch();
        watchWanted_.clear();
        watchStarted_.clear();
        return;
    }
    if (shaders_.generation() == 0)
        return;
    const int n = state.split.views();
    const int w = std::max(1, viewWidth / n), h = std::max(1, viewHeight);
    const std::string wanted = state.watch + "|" + state.inspectionKey(w, h);
    if (wanted != watchWanted_) {
        watchWanted_ = wanted;
        watchSince_ = Clock::now();
    }
    if (watchStarted_ == watchWanted_ || (!scripted && since(watchSince_) < STILL_SECONDS))
        return;
    {
        const StudentView view(state.scene, w, h, state.scene.shading);
        tools_.watch(state.scene, shaders_.drawnPair(), state.watch);
    }
    watchStarted_ = watchWanted_;
}

const Image* StudentSide::watchImage(const lab::Session& state) const {
    static const Image none;
    if (state.watch.empty())
        return nullptr;
    return tools_.watchImage() ? &*tools_.watchImage() : &none;
}

void StudentSide::apply(const lab::Action& a, lab::Session& state) {
    const char* command = a.kind == lab::Action::Reload ? "reload" : "wait-reload";
    switch (a.kind) {
    case lab::Action::Shaders:
        open(a.path, a.second, state);
        startWait(Wait::Settle);
        break;
    case lab::Action::Reload:
    case lab::Action::WaitReload:
        if (!active())
            throw Error(std::string(command) + ": no shaders open (shaders VERT FRAG first)");
        if (a.kind == lab::Action::Reload)
            reload();
        startWait(a.kind == lab::Action::Reload ? Wait::Settle : Wait::Change);
        break;
    case lab::Action::Check:
        startWait(Wait::Check);
        break;
    case lab::Action::Probe:
        showProbe(a.path, state);
        break;
    case lab::Action::Inspect:
    case lab::Action::Inspector:
        startWait(Wait::Trace);
        break;
    case lab::Action::Watch:
        if (!state.watch.empty()) {
            if (!active())
                throw Error("watch: no shaders open (shaders VERT FRAG first)");
            startWait(Wait::Watch);
        }
        break;
    default:
        break;
    }
}

void StudentSide::startWait(Wait w) {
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

bool StudentSide::waiting(const lab::Session& state) {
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
        print(check_.json());
        break;
    case Wait::Trace:
        if (inspectionTraced_ != state.inspections || state.tracing) {
            if (waited > TOOL_WAIT_SECONDS)
                throw Error("inspect: the trace did not end within " +
                            std::to_string(int(TOOL_WAIT_SECONDS)) + " s");
            return true;
        }
        if (state.inspectedYours()) {
            print(state.trace);
            char took[128];
            std::snprintf(took, sizeof took, "llum view: the trace took %.2f s (%.2f s of CPU)",
                          tools_.traceSeconds(), tools_.traceCpuSeconds());
            print(took);
        }
        std::fwrite(state.inspection.data(), 1, state.inspection.size(), out_);
        std::fflush(out_);
        break;
    case Wait::Watch:
        if (shaders_.settled() && shaders_.generation() == 0) {
            print("llum view: yours: nothing to watch: no program of yours has drawn");
            break;
        }
        if (!shaders_.settled() || watchWanted_.empty() || watchStarted_ != watchWanted_ ||
            tools_.watching()) {
            if (waited > TOOL_WAIT_SECONDS)
                throw Error("watch: no image within " + std::to_string(int(TOOL_WAIT_SECONDS)) +
                            " s");
            return true;
        }
        print("llum view: " + tools_.watchNote());
        break;
    }
    wait_ = Wait::None;
    return false;
}

} // namespace llum::check
