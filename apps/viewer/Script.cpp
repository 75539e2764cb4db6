#include "Script.h"

#include "CameraController.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"
#include "llum/lab/SceneEdits.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace llum::viewer {

namespace {

std::vector<std::string> split(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> w;
    for (std::string t; in >> t;)
        w.push_back(t);
    return w;
}

bool isNumber(const std::string& s, bool integer) {
    if (integer) {
        long v = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        return ec == std::errc() && p == s.data() + s.size();
    }
    float v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
}

bool matches(const std::vector<std::string>& words, const std::string& form) {
    const std::vector<std::string> tokens = split(form);
    if (tokens.size() + 1 != words.size())
        return false;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const std::string& t = tokens[i];
        const std::string& w = words[i + 1];
        if (t == "NUM" || t == "INT") {
            if (!isNumber(w, t == "INT"))
                return false;
        } else if (t != "PATH") {
            bool any = false;
            std::istringstream alts(t);
            for (std::string a; std::getline(alts, a, '|');)
                any = any || a == w;
            if (!any)
                return false;
        }
    }
    return true;
}

float num(const std::string& s) {
    float v = 0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    return v;
}

int integer(const std::string& s) {
    int v = 0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    return v;
}

glm::vec3 vec(const std::vector<std::string>& w, std::size_t at) {
    return {num(w[at]), num(w[at + 1]), num(w[at + 2])};
}

glm::vec3 colour(const std::vector<std::string>& w, std::size_t at) {
    return lab::edit::colour(vec(w, at));
}

Object& selected(ViewerState& s) {
    Object* o = s.object();
    if (o == nullptr)
        throw Error("the scene has no object to change");
    return *o;
}

using Words = std::vector<std::string>;

// The 3D area a line acts on, in pixels.
struct ViewSize {
    int width = 0, height = 0;
};

// A command: its accepted forms (tokens: NUM a finite number, INT an integer, PATH any word,
// a|b one of the words, anything else the word itself), which are also its help text, and
// what a line does. A handler only sees lines that match a form.
struct Command {
    std::vector<std::string> forms;
    WindowAction (*handler)(const Words& w, ViewerState& s, ViewSize view);
};

bool on(const std::string& word) {
    return word == "on";
}

WindowAction light(const Words& w, ViewerState& s, ViewSize) {
    if (w[1] == "add") {
        s.addLight();
        return {};
    }
    if (w[1] == "remove") {
        s.removeLight(integer(w[2]));
        return {};
    }
    Light& l = lab::edit::light(s.scene, integer(w[1]));
    if (w[2] == "position")
        lab::edit::setPosition(l, vec(w, 3));
    else if (w[2] == "direction")
        lab::edit::setDirection(l, vec(w, 3));
    else if (w[2] == "color")
        lab::edit::setColour(l, vec(w, 3));
    else if (w[2] == "space")
        l.space = parse<Space>(w[3]).value(); // the form let only a name through
    else if (w[2] == "attach")
        lab::edit::attach(l, s.scene.camera, on(w[3]));
    return {};
}

WindowAction selectObject(const Words& w, ViewerState& s, ViewSize) {
    lab::edit::object(s.scene, integer(w[1]));
    s.selectedObject = integer(w[1]);
    return {};
}

WindowAction normals(const Words& w, ViewerState& s, ViewSize) {
    lab::edit::setNormals(selected(s).spec, parse<NormalsMode>(w[1]).value());
    s.markRebuild(std::size_t(s.selectedObject));
    return {};
}

WindowAction weighting(const Words& w, ViewerState& s, ViewSize) {
    selected(s).spec.weighting = parse<Weighting>(w[1]).value();
    s.markRebuild(std::size_t(s.selectedObject));
    return {};
}

WindowAction subdivisions(const Words& w, ViewerState& s, ViewSize) {
    lab::edit::setSubdivisions(selected(s).spec, integer(w[1]));
    s.markRebuild(std::size_t(s.selectedObject));
    return {};
}

WindowAction material(const Words& w, ViewerState& s, ViewSize) {
    Material m = selected(s).spec.material.value_or(Material::defaults());
    if (w[1] == "n")
        m.shininess = num(w[2]);
    else
        (w[1] == "ka" ? m.ambient : w[1] == "kd" ? m.diffuse : m.specular) = vec(w, 2);
    s.setMaterial(std::size_t(s.selectedObject), lab::edit::material(m));
    return {};
}

WindowAction cameraMove(const Words& w, ViewerState& s, ViewSize view) {
    Camera& cam = s.scene.camera;
    if (w[1] == "orbit")
        camera::orbit(cam, num(w[2]), num(w[3]));
    else if (w[1] == "pan")
        camera::pan(cam, num(w[2]) * float(view.height), num(w[3]) * float(view.height),
                    view.height);
    else if (w[1] == "zoom")
        camera::zoom(cam, num(w[2]));
    else if (w[1] == "reset")
        cam = s.home;
    else if (w[1] == "frame")
        camera::frame(cam, s.scene);
    else
        (w[1] == "eye" ? cam.eye : cam.target) = vec(w, 2);
    if (glm::length(cam.eye - cam.target) == 0.0f)
        throw Error("the camera's eye and target are the same point");
    return {};
}

// A side is a shading mode of llum's, or "yours": the student's program.
WindowAction splitView(const Words& w, ViewerState& s, ViewSize) {
    s.split.enabled = w[1] != "off";
    if (s.split.enabled) {
        for (int side = 0; side < 2; ++side) {
            const std::string& word = w[std::size_t(side + 1)];
            s.split.yours[std::size_t(side)] = word == "yours";
            if (word != "yours")
                (side == 0 ? s.split.left : s.split.right) = parseShading(word);
        }
    }
    return {};
}

WindowAction shaderPair(const Words& w, ViewerState&, ViewSize) {
    WindowAction a{WindowAction::Shaders, w[1], 0};
    a.second = w[2];
    return a;
}

template <WindowAction::Kind KIND> WindowAction only(const Words&, ViewerState&, ViewSize) {
    return {KIND, "", 0};
}

// The pixel inspector, as a click at (x, y) of view v would: the text goes to stdout. On a
// "yours" view the window prints it once the trace of the student's program is done.
WindowAction inspectPixel(const Words& w, ViewerState& s, ViewSize view) {
    s.inspect(integer(w[1]), integer(w[2]), w.size() > 3 ? integer(w[3]) : 0, view.width,
              view.height);
    if (s.inspectedYours())
        return {WindowAction::Inspect, "", 0};
    std::fwrite(s.inspection.data(), 1, s.inspection.size(), stdout);
    std::fflush(stdout);
    return {};
}

// `watch NAME[@LINE]`: the yours view shows that variable of the student's fragment shader.
WindowAction watchVariable(const Words& w, ViewerState& s, ViewSize) {
    s.watch = w[1] == "off" ? "" : w[1];
    return {WindowAction::Watch, s.watch, 0};
}

// The pointer as the window would report it: the mouse code cannot tell the two apart.
WindowAction pointer(const Words& w, ViewerState&, ViewSize) {
    WindowAction a{WindowAction::Mouse, "", 0};
    a.x = num(w[1]);
    a.y = num(w[2]);
    if (w[0] == "mouse") {
        a.left = w[3] == "left" || w[3] == "shift-left";
        a.middle = w[3] == "middle";
        a.shift = w[3] == "shift-left";
    } else {
        a.scroll = num(w[3]);
    }
    return a;
}

// The commands that hand the window a path, or a count of frames.
template <WindowAction::Kind KIND> WindowAction withPath(const Words& w, ViewerState&, ViewSize) {
    return {KIND, w[1], 0};
}

WindowAction waitFrames(const Words& w, ViewerState&, ViewSize) {
    return {WindowAction::Wait, "", std::max(0, integer(w[1]))};
}

WindowAction timeFrames(const Words& w, ViewerState&, ViewSize) {
    return {WindowAction::Benchmark, "", std::max(1, integer(w[1]))};
}

WindowAction quitWindow(const Words&, ViewerState&, ViewSize) {
    return {WindowAction::Quit, "", 0};
}

const std::map<std::string, Command, std::less<>>& commands() {
    static const std::map<std::string, Command, std::less<>> table = {
        {"shading",
         {{"none|flat|gouraud|phong"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.scene.shading = parseShading(w[1]);
              return WindowAction{};
          }}},
        {"specular",
         {{"phong|blinn"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.scene.specular = parse<SpecularModel>(w[1]).value();
              return WindowAction{};
          }}},
        {"provoking",
         {{"first|last"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.scene.provokingVertex = parse<ProvokingVertex>(w[1]).value();
              return WindowAction{};
          }}},
        {"two-sided",
         {{"on|off"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.scene.twoSided = on(w[1]);
              return WindowAction{};
          }}},
        {"cull-back-faces",
         {{"on|off"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.scene.cullBackFaces = on(w[1]);
              return WindowAction{};
          }}},
        {"projection",
         {{"perspective|orthographic"},
          [](const Words& w, ViewerState& s, ViewSize) {
              camera::setProjection(s.scene.camera, w[1] == "orthographic"
                                                        ? Projection::Orthographic
                                                        : Projection::Perspective);
              return WindowAction{};
          }}},
        {"ambient",
         {{"NUM NUM NUM"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.scene.ambient = colour(w, 1);
              return WindowAction{};
          }}},
        {"background",
         {{"NUM NUM NUM"},
          [](const Words& w, ViewerState& s, ViewSize) {
              const glm::vec3 b = colour(w, 1);
              if (b.r > 1 || b.g > 1 || b.b > 1)
                  throw Error("the background is a colour in [0, 1]");
              s.scene.image.background = b;
              return WindowAction{};
          }}},
        {"light",
         {{"add", "remove INT", "INT position NUM NUM NUM", "INT direction NUM NUM NUM",
           "INT color NUM NUM NUM", "INT space world|eye", "INT attach on|off"},
          light}},
        {"select", {{"INT"}, selectObject}},
        {"normals", {{"vertex|face|file"}, normals}},
        {"weighting", {{"uniform|area|angle"}, weighting}},
        {"subdivisions", {{"INT"}, subdivisions}},
        {"material", {{"ka|kd|ks NUM NUM NUM", "n NUM"}, material}},
        {"camera",
         {{"orbit NUM NUM", "pan NUM NUM", "zoom NUM", "reset", "frame", "eye NUM NUM NUM",
           "target NUM NUM NUM"},
          cameraMove}},
        {"split",
         {{"none|flat|gouraud|phong|yours none|flat|gouraud|phong|yours", "off"}, splitView}},
        {"shaders", {{"PATH PATH"}, shaderPair}},
        {"reload", {{""}, only<WindowAction::Reload>}},
        {"wait-reload", {{""}, only<WindowAction::WaitReload>}},
        {"check", {{""}, only<WindowAction::Check>}},
        {"probe", {{"PATH"}, withPath<WindowAction::Probe>}},
        {"heatmap",
         {{"on|off"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.split.heatMap = on(w[1]);
              return WindowAction{};
          }}},
        {"wireframe",
         {{"on|off"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.overlays.wireframe = on(w[1]);
              return WindowAction{};
          }}},
        {"vertex-normals",
         {{"on|off"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.overlays.vertexNormals = on(w[1]);
              return WindowAction{};
          }}},
        {"face-normals",
         {{"on|off"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.overlays.faceNormals = on(w[1]);
              return WindowAction{};
          }}},
        {"light-markers",
         {{"on|off"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.overlays.lightMarkers = on(w[1]);
              return WindowAction{};
          }}},
        {"help",
         {{"on|off"},
          [](const Words& w, ViewerState& s, ViewSize) {
              s.help = on(w[1]);
              return WindowAction{};
          }}},
        {"open", {{"PATH"}, withPath<WindowAction::Open>}},
        {"save", {{"PATH"}, withPath<WindowAction::Save>}},
        {"screenshot", {{"PATH"}, withPath<WindowAction::Screenshot>}},
        {"window-screenshot", {{"PATH"}, withPath<WindowAction::WindowScreenshot>}},
        {"inspect", {{"INT INT", "INT INT INT"}, inspectPixel}},
        {"inspector", {{""}, only<WindowAction::Inspector>}},
        {"watch", {{"PATH", "off"}, watchVariable}},
        {"mouse", {{"NUM NUM none|left|middle|shift-left"}, pointer}},
        {"scroll", {{"NUM NUM NUM"}, pointer}},
        {"drop", {{"PATH"}, withPath<WindowAction::Drop>}},
        {"wait", {{"INT"}, waitFrames}},
        {"benchmark", {{"INT"}, timeFrames}},
        {"quit", {{""}, quitWindow}},
    };
    return table;
}

} // namespace

const std::vector<std::string>& scriptCommands() {
    static const std::vector<std::string> list = [] {
        std::vector<std::string> l;
        for (const auto& [name, command] : commands())
            for (const std::string& f : command.forms)
                l.push_back(f.empty() ? name : name + " " + f);
        return l;
    }();
    return list;
}

std::string Script::where(const ScriptLine& l) const {
    return source_ + ":" + std::to_string(l.line) + ": ";
}

Script Script::parse(std::string_view text, const std::string& sourceName) {
    Script s;
    s.source_ = sourceName;
    std::istringstream in{std::string(text)};
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        ScriptLine l{n, split(line)};
        if (l.words.empty() || l.words[0][0] == '#')
            continue;
        const auto it = commands().find(l.words[0]);
        if (it == commands().end())
            throw ParseError(s.where(l) + "unknown command \"" + l.words[0] +
                             "\" (see docs/viewer.md for the script language)");
        bool ok = false;
        for (const std::string& form : it->second.forms)
            ok = ok || matches(l.words, form);
        if (!ok) {
            std::string forms;
            for (const std::string& f : it->second.forms)
                forms += (forms.empty() ? "" : " | ") + l.words[0] + (f.empty() ? "" : " " + f);
            throw ParseError(s.where(l) + "malformed \"" + l.words[0] + "\" line (expected " +
                             forms + ")");
        }
        s.lines_.push_back(std::move(l));
    }
    return s;
}

Script Script::load(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError("cannot open script " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), path.string());
}

WindowAction apply(const ScriptLine& line, ViewerState& s, int viewWidth, int viewHeight) {
    const auto it = commands().find(line.words.at(0));
    return it == commands().end() ? WindowAction{}
                                  : it->second.handler(line.words, s, {viewWidth, viewHeight});
}

} // namespace llum::viewer
