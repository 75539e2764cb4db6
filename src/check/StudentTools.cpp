#include "llum/check/StudentTools.h"

#include "llum/io/CpuTime.h"

#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"
#include "llum/io/Png.h"
#include "llum/io/Subprocess.h"
#include "llum/scene/SceneWriter.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

// What `llum explain --shaders` prints after the trace: the reference's explanation, which
// the inspector computes itself with the reference side's settings.
constexpr const char* REFERENCE_HEADING = "\nthe reference (llum's own pipeline):";

std::string lastLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
        text.pop_back();
    const std::size_t cut = text.rfind('\n');
    return cut == std::string::npos ? text : text.substr(cut + 1);
}

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
    if (from.empty())
        return;
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", s);
    return text;
}

} // namespace

std::vector<Light> studentLights(const Scene& scene) {
    std::vector<Light> lights = scene.lights;
    const glm::mat4 toWorld = glm::inverse(scene.camera.view());
    for (Light& l : lights) {
        if (l.space != Space::Eye)
            continue;
        l.position = glm::vec3(toWorld * glm::vec4(l.position, 1.0f));
        const glm::vec3 d = glm::vec3(toWorld * glm::vec4(l.direction, 0.0f));
        if (glm::length(d) > 0.0f)
            l.direction = glm::normalize(d);
        l.space = Space::World;
    }
    return lights;
}

std::vector<std::string> traceArguments(const std::vector<std::string>& arguments, bool* names) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i + 1 < arguments.size(); i += 2) {
        if (arguments[i] == "--set")
            out.insert(out.end(), {arguments[i], arguments[i + 1]});
        else if (arguments[i] == "--names" && names)
            *names = true;
    }
    return out;
}

ChildCommand::ChildCommand(const std::vector<std::string>& argv, const fs::path& dir,
                           const std::string& name, double cpuSeconds, double wallSeconds)
    : out_(dir / (name + ".out")), err_(dir / (name + ".err")), cpuLimit_(cpuSeconds),
      wallLimit_(wallSeconds) {
    io::Subprocess::Spec spec;
    spec.argv = argv;
    spec.out = io::Subprocess::Stream::File;
    spec.outFile = out_;
    spec.errFile = err_;
    process_ = std::make_unique<io::Subprocess>(spec);
}

ChildCommand::~ChildCommand() = default; // Subprocess's destructor kills it while it runs

double ChildCommand::seconds() const {
    return process_->seconds();
}

ChildCommand::State ChildCommand::poll() {
    if (state_ != State::Running)
        return state_;
    if (const double cpu = io::cpuSeconds(process_->pid()); cpu > cpu_)
        cpu_ = cpu; // before it is reaped: a process that ended has no stat
    if (const std::optional<io::ExitStatus> exit = process_->poll()) {
        if (exit->status() == 0) {
            state_ = State::Done;
            output_ = readWholeFile(out_);
        } else {
            state_ = State::Failed;
            const std::string why = lastLine(readWholeFile(err_));
            error_ = exit->signal != 0
                         ? "the driver crashed (signal " + std::to_string(exit->signal) + ")"
                     : why.empty() ? "exit status " + std::to_string(exit->code)
                                   : why;
        }
    } else if (cpu_ > cpuLimit_ || process_->seconds() > wallLimit_) {
        process_->kill();
        state_ = State::TimedOut;
    }
    return state_;
}

StudentTools::StudentTools(fs::path llum, std::vector<std::string> arguments)
    : llum_(std::move(llum)), arguments_(traceArguments(arguments, &names_)) {}

StudentTools::~StudentTools() {
    trace_.reset();
    watch_.reset();
    if (!dir_.empty()) {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
}

StudentTools::Files StudentTools::write(const std::string& job, const Scene& scene,
                                        const ShaderPair& pair) {
    if (dir_.empty()) {
        std::string pattern = (fs::temp_directory_path() / "llum-view-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr)
            throw IoError("cannot make a temporary folder in " +
                          fs::temp_directory_path().string());
        dir_ = pattern;
    }
    // Each job its own folder: a trace and a watch may run at once.
    const fs::path d = dir_ / job;
    fs::create_directories(d / "vertex");
    fs::create_directories(d / "fragment");
    Files f;
    f.scene = d / "scene.json";
    // The student's file names, so that the trace names them as the student knows them.
    auto name = [](const std::string& n, const char* fallback) {
        const fs::path p = fs::path(n).filename();
        return p.empty() ? fs::path(fallback) : p;
    };
    f.vertex = d / "vertex" / name(pair.vertexName, "student.vert");
    f.fragment = d / "fragment" / name(pair.fragmentName, "student.frag");
    writeScene(scene, f.scene);
    std::ofstream(f.vertex, std::ios::binary) << pair.vertexText;
    std::ofstream(f.fragment, std::ios::binary) << pair.fragmentText;
    return f;
}

void StudentTools::trace(const Scene& scene, const ShaderPair& pair, int x, int y) {
    trace_.reset();
    traceSeconds_ = traceCpu_ = 0.0;
    try {
        traceFiles_ = write("trace", scene, pair);
        tracePair_ = pair;
        std::vector<std::string> argv = {llum_.string(),
                                         "explain",
                                         traceFiles_.scene.string(),
                                         "--pixel",
                                         std::to_string(x) + "," + std::to_string(y),
                                         "--no-gpu",
                                         "--shaders",
                                         traceFiles_.vertex.string(),
                                         traceFiles_.fragment.string()};
        argv.insert(argv.end(), arguments_.begin(), arguments_.end());
        trace_ =
            std::make_unique<ChildCommand>(argv, dir_, "trace", TRACE_SECONDS, TOOL_WALL_SECONDS);
        traceText_.clear();
    } catch (const Error& e) {
        traceText_ = std::string("yours: cannot trace: ") + e.what();
    }
}

void StudentTools::watch(const Scene& scene, const ShaderPair& pair, const std::string& spec) {
    watch_.reset();
    watchWidth_ = scene.image.width;
    try {
        const Files f = write("watch", scene, pair);
        std::vector<std::string> argv = {llum_.string(),
                                         "render",
                                         f.scene.string(),
                                         "--shaders",
                                         f.vertex.string(),
                                         f.fragment.string(),
                                         "--watch",
                                         spec,
                                         "--watch-alone",
                                         "--quiet",
                                         "-o",
                                         (dir_ / "watch.png").string()};
        argv.insert(argv.end(), arguments_.begin(), arguments_.end());
        watch_ =
            std::make_unique<ChildCommand>(argv, dir_, "watch", WATCH_SECONDS, TOOL_WALL_SECONDS);
    } catch (const Error& e) {
        watchImage_.reset();
        watchNote_ = std::string("yours: cannot watch: ") + e.what();
    }
}

bool StudentTools::poll() {
    bool ended = false;
    if (trace_ && trace_->poll() != ChildCommand::State::Running) {
        ended = true;
        traceSeconds_ = trace_->seconds();
        traceCpu_ = trace_->cpuSeconds();
        switch (trace_->state()) {
        case ChildCommand::State::Done: {
            std::string text = trace_->output();
            if (const std::size_t cut = text.find(REFERENCE_HEADING); cut != std::string::npos)
                text.resize(cut + 1);
            replaceAll(text, traceFiles_.vertex.string(), tracePair_.vertexName);
            replaceAll(text, traceFiles_.fragment.string(), tracePair_.fragmentName);
            if (names_)
                text += "note: the trace binds your uniforms by their names and use: llum "
                        "explain takes no --names yet\n";
            traceText_ = text;
            break;
        }
        case ChildCommand::State::TimedOut:
            traceText_ = "yours: the trace timed out: no answer after " + seconds(TRACE_SECONDS) +
                         " of computing (an endless loop at this pixel?); the window goes on\n";
            break;
        default:
            traceText_ = "yours: the trace failed: " + trace_->error() + "\n";
            break;
        }
        trace_.reset();
    }
    if (watch_ && watch_->poll() != ChildCommand::State::Running) {
        ended = true;
        watchSeconds_ = watch_->seconds();
        watchImage_.reset();
        switch (watch_->state()) {
        case ChildCommand::State::Done:
            try {
                watchImage_ = readPng(dir_ / "watch.png");
                // llum render puts the reference's quantity beside the variable when one
                // matches: the view shows the variable, its left part.
                if (watchImage_->width > watchWidth_) {
                    Image left(watchWidth_, watchImage_->height);
                    for (int y = 0; y < left.height; ++y)
                        for (int x = 0; x < left.width; ++x)
                            left.set(x, y, watchImage_->at(x, y));
                    watchImage_ = std::move(left);
                }
                watchNote_ = "watching " + lastLine(readWholeFile(dir_ / "watch.err"));
                replaceAll(watchNote_, "watching llum: note: ", "watching ");
            } catch (const Error& e) {
                watchNote_ = std::string("yours: the watch failed: ") + e.what();
            }
            break;
        case ChildCommand::State::TimedOut:
            watchNote_ = "yours: the watch timed out: no image after " + seconds(WATCH_SECONDS) +
                         " of computing (an endless loop?)";
            break;
        default:
            watchNote_ = "yours: the watch failed: " + watch_->error();
            break;
        }
        watch_.reset();
    }
    return ended;
}

} // namespace llum::check
