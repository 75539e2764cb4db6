#include "StudentPair.h"

#include "Lab.h"
#include "WebGl.h"

#include "llum/check/StudentRenderer.h"
#include "llum/gl/GlApi.h"

#include "llum/check/BindingNotes.h"
#include "llum/check/Check.h"
#include "llum/check/ReadProgram.h"
#include "llum/check/StudentProgram.h"
#include "llum/check/Trace.h"
#include "llum/core/Error.h"
#include "llum/glsl/GlslEs.h"
#include "llum/glsl/LoopGuard.h"
#include "llum/lab/SplitViews.h"

#include <emscripten/html5.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <regex>
#include <sstream>

namespace llum::web {

namespace {

// The turns of all its loops one vertex or fragment of the student's may take on the page
// (llum/glsl/LoopGuard.h): the course's loops go over a few lights; an endless one stops here
// instead of blocking the tab (docs/web.md has the times).
constexpr int LOOP_LIMIT = 256;
// A pair is drawn only where its trial says it will take at most this long (a draw cannot be
// stopped once it started: the tab waits for it).
constexpr double DRAW_BUDGET_MS = 2000.0;
constexpr int TRIAL_SIDE = 32;

// The names the pair's stages have in messages: the diagnoses' "file" natively.
const char* const VERTEX = "vertex";
const char* const FRAGMENT = "fragment";

// `text` (a driver's log after gl::Program named its lines "vertex:N" and "fragment:N", N a
// line of the translation) with each N the student's own line.
std::string studentLines(const std::string& text, const glsl::EsTranslation& v,
                         const glsl::EsTranslation& f) {
    static const std::regex AT(R"(\b(vertex|fragment):(\d+))");
    std::string out;
    std::size_t cursor = 0;
    for (std::sregex_iterator it(text.begin(), text.end(), AT), end; it != end; ++it) {
        const std::smatch& m = *it;
        out.append(text, cursor, std::size_t(m.position(0)) - cursor);
        const glsl::EsTranslation& t = m[1] == VERTEX ? v : f;
        const long line = std::stol(m[2]);
        const long mine =
            line > 0 && std::size_t(line) < t.lineOf.size() ? t.lineOf[std::size_t(line)] : line;
        out += m[1].str() + ":" + std::to_string(mine);
        cursor = std::size_t(m.position(0) + m.length(0));
    }
    out.append(text, cursor, std::string::npos);
    return out;
}

// One diagnostic per line of `message` that names a stage's line; the message's other lines
// (a link error's) as one without a line.
nlohmann::json diagnosticsOf(const std::string& message) {
    static const std::regex AT(R"(\b(vertex|fragment):(\d+))");
    nlohmann::json out = nlohmann::json::array();
    std::istringstream in(message);
    std::string line;
    bool any = false;
    while (std::getline(in, line)) {
        std::smatch m;
        if (line.size() < 4000 && std::regex_search(line, m, AT)) {
            out.push_back({{"stage", m[1].str()}, {"line", std::stoi(m[2])}, {"text", line}});
            any = true;
        }
    }
    if (!any && !message.empty())
        out.push_back({{"stage", ""}, {"line", 0}, {"text", message}});
    return out;
}

// Where the pair computes its lighting, as llum check reads it in the program (its reading
// and trace, the viewer's yoursStage): "per-vertex", "per-fragment", or "" where it cannot be
// read (no light position uniform llum knows, a program that does not trace: `notes` say why).
check::ProgramReading readStage(const std::string& vertex, const std::string& fragment,
                                const check::Interface& roles) {
    try {
        return check::readStudentProgram({{{VERTEX, vertex}}, {{FRAGMENT, fragment}}}, roles);
    } catch (const std::exception& e) {
        check::ProgramReading failed;
        failed.notes.push_back(std::string("llum could not read the program: ") + e.what());
        return failed;
    }
}

bool contextLost(int context) {
    return context > 0 &&
           emscripten_is_webgl_context_lost(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(context));
}

} // namespace

struct StudentPair::Impl {
    int context = 0; ///< EMSCRIPTEN_WEBGL_CONTEXT_HANDLE of #student-canvas, 0: none yet
    std::unique_ptr<check::StudentRenderer> renderer;
    check::Interface roles;
    check::LightSpace space = check::LightSpace::World;
    std::string stage;      ///< readStage's, of the program compiled
    bool read = false;      ///< whether readStage ran for it (at its first draw within the budget)
    check::ShaderPair pair; ///< the student's own text, as compiled
    std::unique_ptr<check::Tracer> tracer; ///< made at the first trace of the program
    // The trial of the program (draw()'s first): a draw's fixed time (its vertices, the
    // overheads) and that of each pixel more, from the trial's squares.
    bool tried = false;
    double fixedMs = 0.0, pixelMs = 0.0;
    std::size_t triedVertices = 0; ///< the scene's vertices at the trial: another scene, again

    ~Impl() { drop(); }
    void drop() {
        if (context > 0)
            emscripten_webgl_make_context_current(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(context));
        renderer.reset(); // its GL objects go while the context is current (or lost: no-ops)
        if (context > 0)
            emscripten_webgl_destroy_context(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(context));
        context = 0;
    }
};

StudentPair::StudentPair() : impl_(new Impl) {}

StudentPair::~StudentPair() = default;

const std::string& StudentPair::stage() const {
    return impl_->stage;
}

bool StudentPair::compiled() const {
    return impl_->renderer != nullptr;
}

std::string StudentPair::compile(const std::string& vertex, const std::string& fragment) {
    nlohmann::json out = {{"ok", false},
                          {"message", ""},
                          {"diagnostics", nlohmann::json::array()},
                          {"notes", nlohmann::json::array()}};
    // The last program goes whatever happens: what is drawn as yours is what the editors say.
    if (impl_->context > 0)
        emscripten_webgl_make_context_current(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(impl_->context));
    impl_->renderer.reset();
    impl_->tracer.reset();
    impl_->stage.clear();
    readingNotes_.clear();
    impl_->tried = false;
    const glsl::EsTranslation v = glsl::toGlslEs(vertex, glsl::EsStage::Vertex);
    const glsl::EsTranslation f = glsl::toGlslEs(fragment, glsl::EsStage::Fragment);
    std::string message;
    for (const auto* t : {&v, &f}) {
        if (t->ok)
            continue;
        const std::string stage = t == &v ? VERTEX : FRAGMENT;
        const std::string text = stage + ":" + std::to_string(t->line) +
                                 ": cannot be translated to WebGL2's GLSL ES 3.00: " + t->why;
        out["diagnostics"].push_back({{"stage", stage}, {"line", t->line}, {"text", text}});
        message += (message.empty() ? "" : "\n") + text;
    }
    if (!message.empty()) {
        out["message"] = message;
        return out.dump();
    }
    try {
        if (contextLost(impl_->context))
            impl_->drop();
        if (impl_->context == 0)
            impl_->context = makeWebGl2Context("#student-canvas");
        emscripten_webgl_make_context_current(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(impl_->context));
        const glsl::GuardedStage gv = glsl::guardLoops(v.text, LOOP_LIMIT);
        const glsl::GuardedStage gf = glsl::guardLoops(f.text, LOOP_LIMIT);
        auto renderer = std::make_unique<check::StudentRenderer>(
            check::ProgramSource{{{VERTEX, gv.text}}, {{FRAGMENT, gf.text}}});
        check::Interface roles =
            check::mapInterface(renderer->attributes(), renderer->uniforms(), {});
        check::mapByUse(roles, vertex, fragment);
        check::assignValues(roles, renderer->uniforms(), {});
        impl_->space = check::lightSpaceFor(roles, check::CheckOptions{});
        impl_->roles = std::move(roles);
        impl_->renderer = std::move(renderer);
        impl_->pair = {VERTEX, vertex, FRAGMENT, fragment};
        impl_->read = false;
        out["ok"] = true;
        std::vector<std::string> notes = check::bindingNotes(impl_->roles, impl_->space);
        if (gv.loops + gf.loops > 0)
            notes.push_back(std::to_string(gv.loops + gf.loops) +
                            " loop(s): on the page every vertex and fragment stops after " +
                            std::to_string(LOOP_LIMIT) +
                            " turns of its loops in all (a browser cannot stop a shader "
                            "that never ends)");
        out["notes"] = notes;
        out["loops"] = gv.loops + gf.loops;
        out["loopLimit"] = LOOP_LIMIT;
    } catch (const std::exception& e) {
        // The driver's log with the student's lines, without gl::Program's numbered copy of
        // the translation (the editors number the student's own).
        std::string text = e.what();
        if (const auto cut = text.find("\n--- "); cut != std::string::npos)
            text.resize(cut);
        text = studentLines(text, v, f);
        out["message"] = text;
        out["diagnostics"] = diagnosticsOf(text);
    }
    return out.dump();
}

std::string StudentPair::draw(Lab& lab, const std::string& reference) {
    if (!impl_->renderer)
        return "no program of yours yet: compile your pair first";
    if (contextLost(impl_->context)) {
        impl_->drop();
        return "the WebGL2 context of your pair was lost: compile your pair again";
    }
    if (reference != "auto" && reference != "gouraud" && reference != "phong")
        return "the reference is auto, gouraud or phong, not \"" + reference + "\"";
    try {
        const Scene& scene = lab.scene();
        emscripten_webgl_make_context_current(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(impl_->context));
        const auto timed = [&](const Scene& s, Image* image) {
            const auto start = std::chrono::steady_clock::now();
            Image drawn = impl_->renderer->render(s, impl_->roles, impl_->space);
            if (image)
                *image = std::move(drawn);
            return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                             start)
                .count();
        };
        const std::string lost = "your shader took too long: the browser stopped it and lost "
                                 "its WebGL2 context (an endless loop?); fix it and compile again";
        std::size_t vertices = 0;
        for (const Object& o : scene.objects)
            vertices += o.mesh.vertexCount();
        if (!impl_->tried || impl_->triedVertices != vertices) {
            // Drawn small first: 1x1 twice (the first compiles), then TRIAL_SIDE square and,
            // where that was quick, twice that side: a pixel's time is the two squares'
            // difference per pixel (a draw's fixed cost, its read back above all, is in both,
            // and on a loaded machine it is most of a small draw's).
            Scene trial = scene;
            trial.image.width = trial.image.height = 1;
            timed(trial, nullptr);
            impl_->fixedMs = timed(trial, nullptr);
            trial.image.width = trial.image.height = TRIAL_SIDE;
            const double square = timed(trial, nullptr);
            const double side = TRIAL_SIDE * TRIAL_SIDE;
            impl_->pixelMs = std::max(0.0, square - impl_->fixedMs) / side;
            if (square < DRAW_BUDGET_MS / 4 &&
                impl_->fixedMs + impl_->pixelMs * scene.image.width * scene.image.height >
                    DRAW_BUDGET_MS) {
                trial.image.width = trial.image.height = 2 * TRIAL_SIDE;
                const double twice = timed(trial, nullptr);
                impl_->pixelMs = std::max(0.0, twice - square) / (3 * side);
                impl_->fixedMs = std::max(0.0, twice - impl_->pixelMs * 4 * side);
            }
            impl_->tried = true;
            impl_->triedVertices = vertices;
            trialMs_ = square;
            if (contextLost(impl_->context)) {
                impl_->drop();
                return lost;
            }
        }
        predictedMs_ = impl_->fixedMs + impl_->pixelMs * scene.image.width * scene.image.height;
        if (predictedMs_ > DRAW_BUDGET_MS) {
            char text[400];
            std::snprintf(text, sizeof text,
                          "your shader took too long: %dx%d took %.0f ms, so %dx%d would take "
                          "about %.0f s (an endless loop? on the page each vertex and fragment "
                          "stops after %d turns of its loops); fix it, or make the picture smaller",
                          TRIAL_SIDE, TRIAL_SIDE, trialMs_, scene.image.width, scene.image.height,
                          predictedMs_ / 1000.0, LOOP_LIMIT);
            return text;
        }
        // Read once the trial says the program's draws are quick: the reading draws it too.
        if (!impl_->read) {
            const check::ProgramReading reading =
                readStage(impl_->pair.vertexText, impl_->pair.fragmentText, impl_->roles);
            impl_->read = true;
            impl_->stage = reading.stage;
            readingNotes_ = impl_->stage.empty() ? reading.notes : std::vector<std::string>{};
            readingNotes_.push_back(
                impl_->stage.empty()
                    ? std::string("llum could not read where your program computes its "
                                  "lighting: the reference is phong")
                    : "llum read your program: the lighting is computed " + impl_->stage +
                          ", so the reference is " +
                          (impl_->stage == "per-vertex" ? "gouraud" : "phong"));
            emscripten_webgl_make_context_current(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(impl_->context));
        }
        Image yours;
        pairMs_ = timed(scene, &yours);
        if (contextLost(impl_->context)) {
            impl_->drop();
            return lost;
        }
        // The reference of the program's own stage, as the viewer's follows it.
        const Shading shading =
            reference == "gouraud" || (reference == "auto" && impl_->stage == "per-vertex")
                ? Shading::Gouraud
                : Shading::Phong;
        referenceShading_ = toString(shading);
        const Image ref = lab.renderShaded(shading);
        const lab::HeatMapView heat = lab::heatMapView(yours, ref);
        heatMax_ = heat.maxDiff;
        Image out = lab::composeViews({&yours, &ref, &heat.image}, yours.width, 3 * yours.width,
                                      yours.height, scene.image.background);
        image_ = std::move(out);
        return {};
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string StudentPair::trace(Lab& lab, int x, int y) {
    if (!impl_->renderer)
        return "no program of yours yet: compile your pair first";
    if (contextLost(impl_->context)) {
        impl_->drop();
        return "the WebGL2 context of your pair was lost: compile your pair again";
    }
    try {
        emscripten_webgl_make_context_current(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(impl_->context));
        const auto start = std::chrono::steady_clock::now();
        if (!impl_->tracer)
            impl_->tracer = std::make_unique<check::Tracer>(impl_->pair, check::CheckOptions{});
        const check::PixelTrace t = impl_->tracer->trace(lab.scene(), x, y);
        traceMs_ =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        std::string text = check::traceText(t, impl_->pair);
        // What could not be traced, and why (a copy that does not compile here, ...).
        for (const std::string& n : t.fragment.notes)
            text += "note: " + n + "\n";
        return text;
    } catch (const std::exception& e) {
        return e.what();
    }
}

void StudentPair::loseContext() {
    impl_->drop();
}

std::string StudentPair::deviceName() const {
    if (impl_->context <= 0)
        return {};
    emscripten_webgl_make_context_current(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(impl_->context));
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(r ? r : "") + ", " + (v ? v : "");
}

} // namespace llum::web
