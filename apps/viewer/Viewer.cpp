#include "Viewer.h"

#include "CameraController.h"
#include "Panel.h"
#include "Script.h"
#include "ViewRenderer.h"
#include "ViewerState.h"
#include "YoursSide.h"

#include "llum/core/Error.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneLoader.h"
#include "llum/scene/SceneWriter.h"

#include <epoxy/gl.h>
// GLFW after epoxy: it must not pull in a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace llum::viewer {

namespace {

using Clock = std::chrono::steady_clock;

// The inspector's arrows, in normals lengths (1.5% of the scene's size each): 7.5%.
constexpr float VECTOR_LENGTH = 5.0f;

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

// A name for key P's screenshots that is not taken yet.
std::string freeScreenshotName() {
    for (int i = 1;; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "llum-view-%03d.png", i);
        if (std::FILE* f = std::fopen(name, "rb"))
            std::fclose(f);
        else
            return name;
    }
}

Image readWindow(int width, int height) {
    Image img(width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
    Image flipped(width, height);
    const std::size_t row = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(img.pixels.data() + std::size_t(height - 1 - y) * row, row,
                    flipped.pixels.data() + std::size_t(y) * row);
    for (std::size_t i = 3; i < flipped.pixels.size(); i += 4)
        flipped.pixels[i] = 255;
    return flipped;
}

/// The pointer for one frame: from the window, or from a script's `mouse` / `scroll` lines.
struct Pointer {
    glm::vec2 p{0.0f};
    bool left = false, middle = false, shift = false;
    double scroll = 0.0;
    bool overPanel = false; // Dear ImGui wants the mouse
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

/// The mouse in the 3D view: orbit, pan, zoom, drag a light marker, click a pixel.
class Mouse {
  public:
    void update(const Pointer& m, ViewerState& s, int viewWidth, int viewHeight) {
        const glm::vec2 p = m.p;
        const bool left = m.left, middle = m.middle, shift = m.shift;
        const bool inView = p.x >= 0 && p.y >= 0 && p.x < float(viewWidth) &&
                            p.y < float(viewHeight) && !m.overPanel;
        const int n = s.split.views(), w = std::max(1, viewWidth / n);
        if ((left || middle) && !down_ && inView) {
            down_ = true;
            moved_ = false;
            press_ = last_ = p;
            light_ = left && !shift ? pickLight(s, p, w, viewHeight) : -1;
        }
        if (!left && !middle && down_) {
            if (!moved_) {
                const int v = std::min(int(p.x) / w, n - 1);
                s.inspect(int(p.x) - v * w, int(p.y), v, viewWidth, viewHeight);
            }
            down_ = false;
        }
        if (down_) {
            const glm::vec2 d = p - last_;
            moved_ = moved_ || glm::length(p - press_) > 2.0f;
            if (light_ >= 0)
                dragLight(s, p, w, viewHeight);
            else if (middle || shift)
                camera::pan(s.scene.camera, d.x, d.y, viewHeight);
            else if (d != glm::vec2(0))
                camera::orbit(s.scene.camera, 0.4f * d.x, 0.4f * d.y);
            last_ = p;
        }
        if (m.scroll != 0.0 && inView)
            camera::zoom(s.scene.camera, float(std::pow(1.1, m.scroll)));
    }

  private:
    int pickLight(const ViewerState& s, const glm::vec2& p, int w, int h) {
        if (!s.overlays.lightMarkers)
            return -1;
        const float x = std::fmod(p.x, float(w));
        for (std::size_t i = 0; i < s.scene.lights.size(); ++i) {
            const Light& l = s.scene.lights[i];
            if (l.directional)
                continue;
            const glm::vec3 win = camera::project(
                s.scene.camera, camera::lightWorldPosition(s.scene.camera, l), w, h);
            if (win.z > 0 && win.z < 1 && glm::length(glm::vec2(win.x - x, win.y - p.y)) < 8.0f) {
                depth_ = win.z;
                offset_ = float(int(p.x) / w * w);
                return int(i);
            }
        }
        return -1;
    }

    void dragLight(ViewerState& s, const glm::vec2& p, int w, int h) {
        if (std::size_t(light_) >= s.scene.lights.size())
            return;
        Light& l = s.scene.lights[std::size_t(light_)];
        camera::placeLight(
            s.scene.camera, l,
            camera::unproject(s.scene.camera, glm::vec3(p.x - offset_, p.y, depth_), w, h));
        s.selectedLight = light_;
    }

    bool down_ = false, moved_ = false;
    glm::vec2 press_{0}, last_{0};
    int light_ = -1;
    float depth_ = 0.5f, offset_ = 0.0f;
};

void handleKey(int key, ViewerState& s, bool& quit, std::string& screenshot) {
    switch (key) {
    case GLFW_KEY_1:
    case GLFW_KEY_2:
    case GLFW_KEY_3:
    case GLFW_KEY_4:
        s.scene.shading = Shading(key - GLFW_KEY_1);
        break;
    case GLFW_KEY_R:
        s.scene.camera = s.home;
        break;
    case GLFW_KEY_F:
        camera::frame(s.scene.camera, s.scene);
        break;
    case GLFW_KEY_O:
        camera::setProjection(s.scene.camera, s.scene.camera.projection == Projection::Perspective
                                                  ? Projection::Orthographic
                                                  : Projection::Perspective);
        break;
    case GLFW_KEY_S:
        s.split.enabled = !s.split.enabled;
        break;
    case GLFW_KEY_D:
        s.split.heatMap = !s.split.heatMap;
        break;
    case GLFW_KEY_W:
        s.overlays.wireframe = !s.overlays.wireframe;
        break;
    case GLFW_KEY_N:
        s.overlays.vertexNormals = !s.overlays.vertexNormals;
        break;
    case GLFW_KEY_L:
        s.overlays.lightMarkers = !s.overlays.lightMarkers;
        break;
    case GLFW_KEY_H:
        s.help = !s.help;
        break;
    case GLFW_KEY_P:
        screenshot = freeScreenshotName();
        break;
    case GLFW_KEY_ESCAPE:
        quit = true;
        break;
    default:
        break;
    }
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
    const ScriptLine* line = nullptr;
    bool quit = false;

    // An error of this frame: a script line's names the line.
    Error fromLine(const ScriptRun& run, const Error& e) const {
        return Error((line ? run.script.where(*line) : std::string()) + e.what());
    }
};

// Runs the script's next line, if its turn has come, and takes what it asks of the window.
void runScriptLine(ScriptRun& run, ViewerState& state, Events& ev, FrameWork& frame, int viewWidth,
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
        const WindowAction a = apply(*frame.line, state, viewWidth, viewHeight);
        switch (a.kind) {
        case WindowAction::Open:
            frame.requests.open = a.path;
            break;
        case WindowAction::Save:
            frame.requests.save = a.path;
            break;
        case WindowAction::Screenshot:
            frame.requests.screenshot = a.path;
            break;
        case WindowAction::WindowScreenshot:
            frame.windowShot = a.path;
            break;
        case WindowAction::Wait:
            run.waitFrames = a.frames;
            break;
        case WindowAction::Benchmark:
            run.benchFrames = run.benchTotal = a.frames;
            run.benchStart = Clock::now();
            run.benchYours = -1.0; // read at the next frame's end (ViewRenderer's count)
            break;
        case WindowAction::Quit:
            frame.quit = true;
            break;
        case WindowAction::Mouse:
            run.pointer = Pointer{{a.x, a.y}, a.left, a.middle, a.shift, a.scroll};
            break;
        case WindowAction::Drop:
            ev.drops.push_back(a.path); // as a file dropped on the window
            break;
        case WindowAction::Shaders:
        case WindowAction::Reload:
        case WindowAction::WaitReload:
        case WindowAction::Check:
        case WindowAction::Probe:
        case WindowAction::Inspect:
        case WindowAction::Inspector:
        case WindowAction::Watch:
            yours.apply(a, state);
            break;
        case WindowAction::None:
            break;
        }
    } catch (const Error& e) {
        throw frame.fromLine(run, e);
    }
}

// Keys and the mouse (the window's, or the script's pointer) change the state.
void handleInput(GLFWwindow* window, Events& ev, ScriptRun& run, Mouse& mouse, ViewerState& state,
                 FrameWork& frame, int viewWidth, int viewHeight) {
    if (!ImGui::GetIO().WantCaptureKeyboard)
        for (int key : std::exchange(ev.keys, {}))
            handleKey(key, state, frame.quit, frame.requests.screenshot);
    ev.keys.clear();
    Pointer pointer = windowPointer(window);
    if (run.pointer) {
        pointer = *run.pointer;
        run.pointer->scroll = 0.0; // a scroll happens once
    }
    mouse.update(pointer, state, viewWidth, viewHeight);
}

// Frames per second and triangles in the view's top-left corner.
void drawCorner(const ViewerState& state, float fps) {
    char corner[96];
    if (fps > 0.0f)
        std::snprintf(corner, sizeof corner, "%.1f fps  %zu triangles  %s", fps, state.triangles(),
                      toString(state.scene.shading));
    else // nothing measured in the first half second
        std::snprintf(corner, sizeof corner, "%zu triangles  %s", state.triangles(),
                      toString(state.scene.shading));
    ImGui::GetForegroundDrawList()->AddText(ImVec2(8, 6), IM_COL32(255, 255, 255, 230), corner);
}

// Each view of a split says what it shows, where a screenshot has its label too.
void drawLabels(const ViewerState& state, int viewWidth) {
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
void syncScene(ViewerState& state, ViewRenderer& views, const FrameWork& frame,
               const ScriptRun& run) {
    try {
        if (!frame.requests.open.empty()) {
            state.setScene(loadInput(frame.requests.open), frame.requests.open);
            state.status = "opened " + frame.requests.open;
        }
        if (!frame.requests.save.empty()) {
            writeScene(state.scene, frame.requests.save);
            state.status = "saved " + frame.requests.save;
        }
        views.sync(state);
    } catch (const Error& e) {
        if (frame.line != nullptr || run.scripted())
            throw frame.fromLine(run, e);
        state.status = e.what();
        state.dirty.assign(state.scene.objects.size(), 0);
    }
}

// The views, the screenshot asked for, the panel over them and the window's screenshot.
void drawWindow(ViewerState& state, ViewRenderer& views, const FrameWork& frame,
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
            state.status = "wrote " + shot;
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
            writePng(readWindow(fbw, fbh), frame.windowShot);
        } catch (const Error& e) {
            throw frame.fromLine(run, e);
        }
    }
}

// Frames per second over each half second.
struct FrameRate {
    Clock::time_point start = Clock::now();
    int frames = 0;
    float fps = 0.0f;

    void count() {
        ++frames;
        const double since = std::chrono::duration<double>(Clock::now() - start).count();
        if (since >= 0.5) {
            fps = float(frames / since);
            frames = 0;
            start = Clock::now();
        }
    }
};

// After a script's `benchmark N` line's N frames: their time, on stdout.
void countBenchmarkFrame(ScriptRun& run, const ViewerState& state, const ViewRenderer& views,
                         int viewWidth, int viewHeight) {
    if (run.benchYours < 0.0)
        run.benchYours = views.yoursSeconds();
    if (run.benchFrames == 0 || --run.benchFrames != 0)
        return;
    glFinish();
    const double s = std::chrono::duration<double>(Clock::now() - run.benchStart).count();
    const double yours = views.yoursSeconds() - run.benchYours;
    char extra[96] = "";
    if (yours > 0.0) // the student's view: drawn, read back, shown through a texture
        std::snprintf(extra, sizeof extra, ", yours %.2f ms of it",
                      1000.0 * yours / run.benchTotal);
    std::printf("llum view: %d frames of %dx%d (%s, %zu triangles) in %.3f s: %.1f fps "
                "(%.2f ms per frame%s)\n",
                run.benchTotal, viewWidth, viewHeight, toString(state.scene.shading),
                state.triangles(), s, run.benchTotal / s, 1000.0 * s / run.benchTotal, extra);
    std::fflush(stdout);
}

} // namespace

int runViewer(const ViewerOptions& options) {
    ScriptRun run;
    run.script = loadScript(options);
    ViewerState state;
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
    FrameRate rate;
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
        const PanelStats stats{rate.fps, viewWidth, viewHeight, views.heatMapMax(),
                               views.deviceName()};
        panel.draw(state, frame.requests, stats, viewWidth, std::max(fbh, 1),
                   [&] { yours.drawPanel(state); });
        drawInspector(state, viewWidth + PANEL_WIDTH, std::max(fbh, 1));
        if (state.help)
            drawHelp(viewWidth, viewHeight);
        drawCorner(state, rate.fps);
        drawLabels(state, viewWidth);
        if (state.point && state.point->view < std::min(2, state.split.views()))
            drawVectors(*state.point, state.scene, viewWidth, viewHeight, state.split.views(),
                        VECTOR_LENGTH * state.sceneScale());

        syncScene(state, views, frame, run);
        yours.update(state, run.scripted(), viewWidth, viewHeight);
        drawWindow(state, views, frame, run, fbw, fbh, viewWidth, viewHeight, yours.server(),
                   yours.referenceLight(), yours.watchImage(state));
        glfwSwapBuffers(window.get());
        rate.count();
        countBenchmarkFrame(run, state, views, viewWidth, viewHeight);
        quit = frame.quit;
    }
    return 0;
}

} // namespace llum::viewer
