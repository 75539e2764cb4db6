#include "llum/lab/Script.h"

#include "llum/lab/CameraMoves.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"
#include "llum/lab/SceneEdits.h"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace llum::lab {

namespace {

std::vector<std::string> split(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> w;
    for (std::string t; in >> t;)
        w.push_back(t);
    return w;
}

// A float as std::from_chars reads one (no leading '+' or space, no hex), converted by strtof
// (correctly rounded, as from_chars): emscripten's libc++ has no float from_chars, and the page
// compiles this file too.
bool parseFloat(const std::string& s, float& v) {
    const std::size_t digits = s.rfind('-', 0) == 0 ? 1 : 0;
    if (s.empty() || s[0] == '+' || std::isspace(static_cast<unsigned char>(s[0])) ||
        s.compare(digits, 2, "0x") == 0 || s.compare(digits, 2, "0X") == 0)
        return false;
    char* end = nullptr;
    errno = 0;
    v = std::strtof(s.c_str(), &end);
    return end == s.c_str() + s.size() && errno != ERANGE;
}

bool isNumber(const std::string& s, bool integer) {
    if (integer) {
        long v = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        return ec == std::errc() && p == s.data() + s.size();
    }
    float v = 0;
    return parseFloat(s, v) && std::isfinite(v);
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
    parseFloat(s, v);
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
    return edit::colour(vec(w, at));
}

Object& selected(Session& s) {
    Object* o = s.object();
    if (o == nullptr)
        throw Error("the scene has no object to change");
    return *o;
}

using Words = std::vector<std::string>;

Action act(Action::Kind kind, std::string path = {}, int frames = 0) {
    Action a;
    a.kind = kind;
    a.path = std::move(path);
    a.frames = frames;
    return a;
}

// The 3D area a line acts on, in pixels.
struct ViewSize {
    int width = 0, height = 0;
};

// A command: its accepted forms (tokens: NUM a finite number, INT an integer, PATH any word,
// a|b one of the words, anything else the word itself), which are also its help text, and
// what a line does. A handler only sees lines that match a form.
struct Command {
    std::vector<std::string> forms;
    Action (*handler)(const Words& w, Session& s, ViewSize view);
};

bool on(const std::string& word) {
    return word == "on";
}

Action light(const Words& w, Session& s, ViewSize) {
    if (w[1] == "add") {
        s.addLight();
        return {};
    }
    if (w[1] == "remove") {
        s.removeLight(integer(w[2]));
        return {};
    }
    Light& l = edit::light(s.scene, integer(w[1]));
    if (w[2] == "position")
        edit::setPosition(l, vec(w, 3));
    else if (w[2] == "direction")
        edit::setDirection(l, vec(w, 3));
    else if (w[2] == "color")
        edit::setColour(l, vec(w, 3));
    else if (w[2] == "space")
        l.space = parse<Space>(w[3]).value(); // the form let only a name through
    else if (w[2] == "attach")
        edit::attach(l, s.scene.camera, on(w[3]));
    return {};
}

Action selectObject(const Words& w, Session& s, ViewSize) {
    edit::object(s.scene, integer(w[1]));
    s.selectedObject = integer(w[1]);
    return {};
}

Action normals(const Words& w, Session& s, ViewSize) {
    edit::setNormals(selected(s).spec, parse<NormalsMode>(w[1]).value());
    s.markRebuild(std::size_t(s.selectedObject));
    return {};
}

Action weighting(const Words& w, Session& s, ViewSize) {
    selected(s).spec.weighting = parse<Weighting>(w[1]).value();
    s.markRebuild(std::size_t(s.selectedObject));
    return {};
}

Action subdivisions(const Words& w, Session& s, ViewSize) {
    edit::setSubdivisions(selected(s).spec, integer(w[1]));
    s.markRebuild(std::size_t(s.selectedObject));
    return {};
}

Action material(const Words& w, Session& s, ViewSize) {
    Material m = selected(s).spec.material.value_or(Material::defaults());
    if (w[1] == "n")
        m.shininess = num(w[2]);
    else
        (w[1] == "ka" ? m.ambient : w[1] == "kd" ? m.diffuse : m.specular) = vec(w, 2);
    s.setMaterial(std::size_t(s.selectedObject), edit::material(m));
    return {};
}

Action cameraMove(const Words& w, Session& s, ViewSize view) {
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
Action splitView(const Words& w, Session& s, ViewSize) {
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

Action shaderPair(const Words& w, Session&, ViewSize) {
    Action a = act(Action::Shaders, w[1]);
    a.second = w[2];
    return a;
}

template <Action::Kind KIND> Action only(const Words&, Session&, ViewSize) {
    return act(KIND);
}

// The pixel inspector, as a click at (x, y) of view v would: the text goes to stdout. On a
// "yours" view the window prints it once the trace of the student's program is done.
Action inspectPixel(const Words& w, Session& s, ViewSize view) {
    s.inspect(integer(w[1]), integer(w[2]), w.size() > 3 ? integer(w[3]) : 0, view.width,
              view.height);
    if (s.inspectedYours())
        return act(Action::Inspect);
    Action a = act(Action::Print);
    a.text = s.inspection;
    return a;
}

// `watch NAME[@LINE]`: the yours view shows that variable of the student's fragment shader.
Action watchVariable(const Words& w, Session& s, ViewSize) {
    s.watch = w[1] == "off" ? "" : w[1];
    return act(Action::Watch, s.watch);
}

// The pointer as the window would report it: the mouse code cannot tell the two apart.
Action pointer(const Words& w, Session&, ViewSize) {
    Action a = act(Action::Mouse);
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
template <Action::Kind KIND> Action withPath(const Words& w, Session&, ViewSize) {
    return act(KIND, w[1]);
}

Action waitFrames(const Words& w, Session&, ViewSize) {
    return act(Action::Wait, "", std::max(0, integer(w[1])));
}

Action timeFrames(const Words& w, Session&, ViewSize) {
    return act(Action::Benchmark, "", std::max(1, integer(w[1])));
}

Action quitWindow(const Words&, Session&, ViewSize) {
    return act(Action::Quit);
}

const std::map<std::string, Command, std::less<>>& commands() {
    static const std::map<std::string, Command, std::less<>> table = {
        {"shading",
         {{"none|flat|gouraud|phong"},
          [](const Words& w, Session& s, ViewSize) {
              s.scene.shading = parseShading(w[1]);
              return Action{};
          }}},
        {"specular",
         {{"phong|blinn"},
          [](const Words& w, Session& s, ViewSize) {
              s.scene.specular = parse<SpecularModel>(w[1]).value();
              return Action{};
          }}},
        {"provoking",
         {{"first|last"},
          [](const Words& w, Session& s, ViewSize) {
              s.scene.provokingVertex = parse<ProvokingVertex>(w[1]).value();
              return Action{};
          }}},
        {"two-sided",
         {{"on|off"},
          [](const Words& w, Session& s, ViewSize) {
              s.scene.twoSided = on(w[1]);
              return Action{};
          }}},
        {"cull-back-faces",
         {{"on|off"},
          [](const Words& w, Session& s, ViewSize) {
              s.scene.cullBackFaces = on(w[1]);
              return Action{};
          }}},
        {"projection",
         {{"perspective|orthographic"},
          [](const Words& w, Session& s, ViewSize) {
              camera::setProjection(s.scene.camera, w[1] == "orthographic"
                                                        ? Projection::Orthographic
                                                        : Projection::Perspective);
              return Action{};
          }}},
        {"ambient",
         {{"NUM NUM NUM"},
          [](const Words& w, Session& s, ViewSize) {
              s.scene.ambient = colour(w, 1);
              return Action{};
          }}},
        {"background",
         {{"NUM NUM NUM"},
          [](const Words& w, Session& s, ViewSize) {
              const glm::vec3 b = colour(w, 1);
              if (b.r > 1 || b.g > 1 || b.b > 1)
                  throw Error("the background is a colour in [0, 1]");
              s.scene.image.background = b;
              return Action{};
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
        {"reload", {{""}, only<Action::Reload>}},
        {"wait-reload", {{""}, only<Action::WaitReload>}},
        {"check", {{""}, only<Action::Check>}},
        {"probe", {{"PATH"}, withPath<Action::Probe>}},
        {"heatmap",
         {{"on|off"},
          [](const Words& w, Session& s, ViewSize) {
              s.split.heatMap = on(w[1]);
              return Action{};
          }}},
        {"wireframe",
         {{"on|off"},
          [](const Words& w, Session& s, ViewSize) {
              s.overlays.wireframe = on(w[1]);
              return Action{};
          }}},
        {"vertex-normals",
         {{"on|off"},
          [](const Words& w, Session& s, ViewSize) {
              s.overlays.vertexNormals = on(w[1]);
              return Action{};
          }}},
        {"face-normals",
         {{"on|off"},
          [](const Words& w, Session& s, ViewSize) {
              s.overlays.faceNormals = on(w[1]);
              return Action{};
          }}},
        {"light-markers",
         {{"on|off"},
          [](const Words& w, Session& s, ViewSize) {
              s.overlays.lightMarkers = on(w[1]);
              return Action{};
          }}},
        {"lang",
         {{"ca|es|en"},
          [](const Words& w, Session& s, ViewSize) {
              s.language = parseLanguage(w[1]).value_or(Language::English); // parse checked
              return Action{};
          }}},
        {"panel-text", {{"PATH"}, withPath<Action::PanelText>}},
        {"help",
         {{"on|off"},
          [](const Words& w, Session& s, ViewSize) {
              s.help = on(w[1]);
              return Action{};
          }}},
        {"open", {{"PATH"}, withPath<Action::Open>}},
        {"save", {{"PATH"}, withPath<Action::Save>}},
        {"screenshot", {{"PATH"}, withPath<Action::Screenshot>}},
        {"window-screenshot", {{"PATH"}, withPath<Action::WindowScreenshot>}},
        {"inspect", {{"INT INT", "INT INT INT"}, inspectPixel}},
        {"inspector", {{""}, only<Action::Inspector>}},
        {"watch", {{"PATH", "off"}, watchVariable}},
        {"mouse", {{"NUM NUM none|left|middle|shift-left"}, pointer}},
        {"scroll", {{"NUM NUM NUM"}, pointer}},
        {"drop", {{"PATH"}, withPath<Action::Drop>}},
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

Action apply(const ScriptLine& line, Session& s, int viewWidth, int viewHeight) {
    const auto it = commands().find(line.words.at(0));
    return it == commands().end() ? Action{}
                                  : it->second.handler(line.words, s, {viewWidth, viewHeight});
}

} // namespace llum::lab
