#include "Viewer.h"

#include "Panel.h"
#include "Vectors.h"
#include "ViewRenderer.h"
#include "Words.h"
#include "YoursSide.h"

#include "llum/core/Error.h"
#include "llum/gl/ImageBlit.h"
#include "llum/io/Png.h"
#include "llum/lab/Input.h"
#include "llum/lab/PictureClicks.h"
#include "llum/lab/SceneSync.h"
#include "llum/lab/Script.h"
#include "llum/lab/Session.h"
#include "llum/lab/WindowText.h"
#include "llum/scene/SceneLoader.h"

#include <epoxy/gl.h>
// GLFW after epoxy: it must not pull in a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h> // ImGuiContext::LogEnabled

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace llum::viewer {

namespace {

using lab::Mouse, lab::Pointer, lab::Script, lab::ScriptLine;

using Clock = std::chrono::steady_clock;

double seconds() {
    return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

std::string glfwMessage;

void glfwError(int, const char* description) {
    glfwMessage = description ? description : "unknown GLFW error";
}

// What the GLFW callbacks collect between frames.
struct Events {
    std::vector<int> keys;
    double scroll = 0.0;
    std::vector<std::string> drops;
};

Events& events(GLFWwindow* w) {
    return *static_cast<Events*>(glfwGetWindowUserPointer(w));
}

struct Glfw {
    Glfw() {
        const char* display = std::getenv("DISPLAY");
        const char* wayland = std::getenv("WAYLAND_DISPLAY");
        if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0'))
            throw Error("no display to open a window on ($DISPLAY is not set); use llum "
                        "render to render headless");
        glfwSetErrorCallback(glfwError);
        if (!glfwInit())
            throw Error("cannot open a window on display " +
                        std::string(display ? display : wayland) + " (" + glfwMessage +
                        "); use llum render to render headless");
    }
    ~Glfw() { glfwTerminate(); }
};

struct ImGuiContext {
    explicit ImGuiContext(GLFWwindow* window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // no imgui.ini left in the user's folder
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window, true); // chains the callbacks set before
        ImGui_ImplOpenGL3_Init("#version 330 core");
    }
    ~ImGuiContext() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
};

Pointer windowPointer(GLFWwindow* window) {
    Pointer m;
    double cx = 0, cy = 0;
    glfwGetCursorPos(window, &cx, &cy);
    m.p = glm::vec2(cx, cy);
    m.left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    m.middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    m.shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
              glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    m.scroll = std::exchange(events(window).scroll, 0.0);
    m.overPanel = ImGui::GetIO().WantCaptureMouse;
    return m;
}

// Everything that can be checked is checked before a window opens.
Script loadScript(const ViewerOptions& options) {
    Script script;
    if (options.script)
        script = Script::load(*options.script);
    if (options.benchmarkFrames > 0) {
        script.append({0, {"benchmark", std::to_string(options.benchmarkFrames)}});
        script.append({0, {"quit"}});
    }
    return script;
}

using Window = std::unique_ptr<GLFWwindow, void (*)(GLFWwindow*)>;

// An OpenGL 3.3 core window whose callbacks collect into `ev`, its context current.
Window openWindow(int width, int height, bool resizable, const std::string& title, Events& ev,
                  bool vsync) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, resizable ? GLFW_TRUE : GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window == nullptr)
        throw GlError("cannot open an OpenGL 3.3 core window (" + glfwMessage + ")");
    Window owner(window, glfwDestroyWindow);
    glfwSetWindowUserPointer(window, &ev);
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        if (action == GLFW_PRESS)
            events(w).keys.push_back(key);
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double y) { events(w).scroll += y; });
    glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
        for (int i = 0; i < count; ++i)
            events(w).drops.emplace_back(paths[i]);
    });
    glfwMakeContextCurrent(window);
    glfwSwapInterval(vsync ? 1 : 0);
    return owner;
}

// A script run one line a frame, except while it waits or times frames.
struct ScriptRun {
    Script script;
    std::size_t next = 0;
    int waitFrames = 0, benchFrames = 0, benchTotal = 0;
    Clock::time_point benchStart;
    double benchYours = 0.0;        // the views' "yours" seconds when it started
    std::optional<Pointer> pointer; // from its first `mouse` line on, replaces the window's

    bool scripted() const { return !script.lines().empty(); }
};

// What one frame must do beside drawing, and the script line that asked for it.
struct FrameWork {
    PanelRequests requests;
    std::string windowShot;
    std::string panelText; // `panel-text PATH`: the words drawn this frame go there
    const ScriptLine* line = nullptr;
    bool quit = false;

    // An error of this frame: a script line's names the line.
    Error fromLine(const ScriptRun& run, const Error& e) const {
        return Error((line ? run.script.where(*line) : std::string()) + e.what());
    }
};

// Runs the script's next line, if its turn has come, and takes what it asks of the window.
void runScriptLine(ScriptRun& run, lab::Session& state, Events& ev, FrameWork& frame, int viewWidth,
                   int viewHeight, YoursSide& yours) {
    if (run.waitFrames > 0) {
        --run.waitFrames;
        return;
    }
    try {
        if (yours.waiting(state))
            return;
    } catch (const Error& e) {
        throw Error((run.next > 0 ? run.script.where(run.script.lines()[run.next - 1])
                                  : std::string("--shaders: ")) +
                    e.what());
    }
    if (run.benchFrames != 0 || run.next >= run.script.lines().size())
        return;
    frame.line = &run.script.lines()[run.next++];
    try {
        const lab::Action a = apply(*frame.line, state, viewWidth, viewHeight);
        switch (a.kind) {
        case lab::Action::Open:
            frame.requests.open = a.path;
            break;
        case lab::Action::Save:
            frame.requests.save = a.path;
            break;
        case lab::Action::Screenshot:
            frame.requests.screenshot = a.path;
            break;
        case lab::Action::WindowScreenshot:
            frame.windowShot = a.path;
            break;
        case lab::Action::PanelText:
            frame.panelText = a.path;
            break;
        case lab::Action::Wait:
            run.waitFrames = a.frames;
            break;
        case lab::Action::Benchmark:
            run.benchFrames = run.benchTotal = a.frames;
            run.benchStart = Clock::now();
            run.benchYours = -1.0; // read at the next frame's end (ViewRenderer's count)
            break;
        case lab::Action::Quit:
            frame.quit = true;
            break;
        case lab::Action::Mouse:
            run.pointer = Pointer{{a.x, a.y}, a.left, a.middle, a.shift, a.scroll};
            break;
        case lab::Action::Drop:
            ev.drops.push_back(a.path); // as a file dropped on the window
            break;
        case lab::Action::Shaders:
        case lab::Action::Reload:
        case lab::Action::WaitReload:
        case lab::Action::Check:
        case lab::Action::Probe:
        case lab::Action::Inspect:
        case lab::Action::Inspector:
        case lab::Action::Watch:
            yours.apply(a, state);
            break;
        case lab::Action::Print:
            std::fwrite(a.text.data(), 1, a.text.size(), stdout);
            std::fflush(stdout);
            break;
        case lab::Action::None:
            break;
        }
    } catch (const Error& e) {
        throw frame.fromLine(run, e);
    }
}

// Keys and the mouse (the window's, or the script's pointer) change the state.
void handleInput(GLFWwindow* window, Events& ev, ScriptRun& run, Mouse& mouse, lab::Session& state,
                 FrameWork& frame, int viewWidth, int viewHeight) {
    if (!ImGui::GetIO().WantCaptureKeyboard)
        for (int key : std::exchange(ev.keys, {})) {
            const lab::KeyAction k =
                lab::pressKey(state, key == GLFW_KEY_ESCAPE ? lab::KEY_ESCAPE : key);
            if (k == lab::KeyAction::Screenshot)
                frame.requests.screenshot = lab::freeScreenshotName();
            frame.quit = frame.quit || k == lab::KeyAction::Quit;
        }
    ev.keys.clear();
    Pointer pointer = windowPointer(window);
    if (run.pointer) {
        pointer = *run.pointer;
        run.pointer->scroll = 0.0; // a scroll happens once
    }
    mouse.update(pointer, state, viewWidth, viewHeight);
}

// Frames per second and triangles in the view's top-left corner.
void drawCorner(const lab::Session& state, float fps) {
    ImGui::GetForegroundDrawList()->AddText(ImVec2(8, 6), IM_COL32(255, 255, 255, 230),
                                            lab::cornerText(state, fps).c_str());
}

// Logs the next window's words to `panel-text`'s file, unless the log is still on (the window
// before drew nothing).
void logWindows(const FrameWork& frame) {
    if (!frame.panelText.empty() && !ImGui::GetCurrentContext()->LogEnabled)
        ImGui::LogToFile(-1, frame.panelText.c_str());
}

// `panel-text PATH`: ImGui's log of every word drawn since LogToFile (the panel, the
// inspector, the keys), then what the foreground draws with no log: the views' labels and
// the corner.
void finishPanelText(const FrameWork& frame, const ScriptRun& run, const lab::Session& state,
                     float fps) {
    if (ImGui::GetCurrentContext()->LogEnabled)
        ImGui::LogFinish();
    std::ofstream out(frame.panelText, std::ios::app);
    if (!(out << lab::panelTextTail(state, fps)))
        throw frame.fromLine(run, IoError("cannot write " + frame.panelText));
}

// Each view of a split says what it shows, where a screenshot has its label too.
void drawLabels(const lab::Session& state, int viewWidth) {
    const int n = state.split.views();
    if (n < 2)
        return;
    const int w = std::max(1, viewWidth / n);
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    for (int v = 0; v < n; ++v) {
        const std::string label = state.viewLabel(v);
        const ImVec2 at(float(v * w + LABEL_X), float(LABEL_Y));
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        dl->PushClipRect(ImVec2(float(v * w), 0.0f), ImVec2(float((v + 1) * w), 1e6f), false);
        dl->AddRectFilled(at, ImVec2(at.x + size.x + 2 * LABEL_PAD, at.y + size.y + 2 * LABEL_PAD),
                          IM_COL32(0, 0, 0, 255));
        dl->AddText(ImVec2(at.x + LABEL_PAD, at.y + LABEL_PAD), IM_COL32(255, 255, 255, 255),
                    label.c_str());
        dl->PopClipRect();
    }
}

// Opens and saves files as asked and brings the GPU's copy of the scene up to date. Errors go
// to the panel interactively, and end a script run.
void syncScene(lab::Session& state, ViewRenderer& views, const FrameWork& frame,
               const ScriptRun& run) {
    try {
        if (!frame.requests.open.empty())
            lab::openScene(state, frame.requests.open);
        if (!frame.requests.save.empty())
            lab::saveScene(state, frame.requests.save);
        views.sync(state);
    } catch (const Error& e) {
        if (frame.line != nullptr || run.scripted())
            throw frame.fromLine(run, e);
        state.status = e.what();
        state.dirty.assign(state.scene.objects.size(), 0);
    }
}

// The views, the screenshot asked for, the panel over them and the window's screenshot.
void drawWindow(lab::Session& state, ViewRenderer& views, const FrameWork& frame,
                const ScriptRun& run, int fbw, int fbh, int viewWidth, int viewHeight,
                check::StudentServer* yours, const Light* referenceLight, const Image* watch) {
    const glm::vec3 bg = state.scene.image.background;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fbw, fbh);
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const std::string& shot = frame.requests.screenshot;
    views.draw(state, viewWidth, viewHeight, !shot.empty(), yours, referenceLight, watch);
    if (!shot.empty()) {
        try {
            writePng(views.image(), shot);
            state.status = message("view.wrote", state.language, {shot});
        } catch (const Error& e) {
            if (frame.line != nullptr)
                throw frame.fromLine(run, e);
            state.status = e.what();
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fbw, fbh);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!frame.windowShot.empty()) {
        try {
            writePng(gl::readWindow(fbw, fbh), frame.windowShot);
        } catch (const Error& e) {
            throw frame.fromLine(run, e);
        }
    }
}

// After a script's `benchmark N` line's N frames: their time, on stdout.
void countBenchmarkFrame(ScriptRun& run, const lab::Session& state, const ViewRenderer& views,
                         int viewWidth, int viewHeight) {
    if (run.benchYours < 0.0)
        run.benchYours = views.yoursSeconds();
    if (run.benchFrames == 0 || --run.benchFrames != 0)
        return;
    glFinish();
    const double s = std::chrono::duration<double>(Clock::now() - run.benchStart).count();
    const std::string line = lab::benchmarkLine(state, run.benchTotal, viewWidth, viewHeight, s,
                                                views.yoursSeconds() - run.benchYours);
    std::fwrite(line.data(), 1, line.size(), stdout);
    std::fflush(stdout);
}

} // namespace

int runViewer(const ViewerOptions& options) {
    ScriptRun run;
    run.script = loadScript(options);
    lab::Session state;
    state.language = options.language;
    Scene scene = options.input ? loadInput(*options.input, options.load) : defaultScene();
    if (!options.input)
        applyView(scene.camera, options.load);
    state.setScene(std::move(scene), options.input.value_or(""));
    const bool fixed = options.width && options.height;
    int viewWidth = options.width.value_or(1280), viewHeight = options.height.value_or(720);

    Glfw glfw;
    const std::string title =
        "llum view" + (state.source.empty() ? std::string() : " - " + state.source.string());
    Events ev;
    const Window window =
        openWindow(viewWidth + PANEL_WIDTH, viewHeight, !fixed, title, ev, !run.scripted());
    ViewRenderer views;
    ImGuiContext imgui(window.get());
    YoursSide yours(options);
    if (options.shaders) {
        yours.open(options.shaders->first, options.shaders->second, state);
        if (run.scripted()) // the script starts on the pair tried
            yours.startWait(YoursSide::Wait::Settle);
    }
    Panel panel;
    Mouse mouse;
    lab::FrameRate rate(seconds());
    bool quit = false;

    while (!quit && !glfwWindowShouldClose(window.get())) {
        glfwPollEvents();
        int fbw = 0, fbh = 0;
        glfwGetFramebufferSize(window.get(), &fbw, &fbh);
        if (!fixed) {
            viewWidth = std::max(1, fbw - PANEL_WIDTH);
            viewHeight = std::max(1, fbh);
        }
        FrameWork frame;
        // What the inspected pixel depends on changed last frame: it is inspected again (and a
        // yours view's trace run again) before this frame's line sees it.
        state.refreshInspection(viewWidth, viewHeight);
        runScriptLine(run, state, ev, frame, viewWidth, viewHeight, yours);
        for (const std::string& path : std::exchange(ev.drops, {}))
            if (!yours.drop(path, state)) // a shader goes to "yours", anything else opens
                frame.requests.open = path;

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        handleInput(window.get(), ev, run, mouse, state, frame, viewWidth, viewHeight);
        if (!frame.panelText.empty()) {
            if (!std::ofstream(frame.panelText)) // ImGui's log appends, and asserts on a failure
                throw frame.fromLine(run, IoError("cannot write " + frame.panelText));
        }
        logWindows(frame); // ImGui's log ends with each window's End()
        const PanelStats stats{rate.fps, viewWidth, viewHeight, views.heatMapMax(),
                               views.deviceName()};
        panel.draw(state, frame.requests, stats, viewWidth, std::max(fbh, 1),
                   [&] { yours.drawPanel(state); });
        logWindows(frame);
        drawInspector(state, viewWidth + PANEL_WIDTH, std::max(fbh, 1));
        logWindows(frame);
        if (state.help)
            drawHelp(viewWidth, viewHeight, state.language);
        drawCorner(state, rate.fps);
        drawLabels(state, viewWidth);
        if (!frame.panelText.empty())
            finishPanelText(frame, run, state, rate.fps);
        if (state.point && state.point->view < std::min(2, state.split.views()))
            drawVectors(*state.point, state.scene, viewWidth, viewHeight, state.split.views(),
                        lab::vectorLength(state.scene), state.language);

        syncScene(state, views, frame, run);
        yours.update(state, run.scripted(), viewWidth, viewHeight);
        drawWindow(state, views, frame, run, fbw, fbh, viewWidth, viewHeight, yours.server(),
                   yours.referenceLight(), yours.watchImage(state));
        glfwSwapBuffers(window.get());
        rate.count(seconds());
        countBenchmarkFrame(run, state, views, viewWidth, viewHeight);
        quit = frame.quit;
    }
    return 0;
}

} // namespace llum::viewer
