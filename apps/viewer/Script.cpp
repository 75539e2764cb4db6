#include "Script.h"

#include "CameraController.h"

#include "llum/Error.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace llum::viewer {

namespace {

// Each command's accepted forms. Tokens: NUM a finite number, INT an integer, PATH any word,
// a|b one of the words, anything else the word itself.
const std::map<std::string, std::vector<std::string>, std::less<>>& grammar() {
    static const std::map<std::string, std::vector<std::string>, std::less<>> g = {
        {"shading", {"none|flat|gouraud|phong"}},
        {"specular", {"phong|blinn"}},
        {"provoking", {"first|last"}},
        {"two-sided", {"on|off"}},
        {"cull-back-faces", {"on|off"}},
        {"projection", {"perspective|orthographic"}},
        {"ambient", {"NUM NUM NUM"}},
        {"background", {"NUM NUM NUM"}},
        {"light",
         {"add", "remove INT", "INT position NUM NUM NUM", "INT direction NUM NUM NUM",
          "INT color NUM NUM NUM", "INT space world|eye", "INT attach on|off"}},
        {"select", {"INT"}},
        {"normals", {"vertex|face|file"}},
        {"weighting", {"uniform|area|angle"}},
        {"subdivisions", {"INT"}},
        {"material", {"ka|kd|ks NUM NUM NUM", "n NUM"}},
        {"camera",
         {"orbit NUM NUM", "pan NUM NUM", "zoom NUM", "reset", "frame", "eye NUM NUM NUM",
          "target NUM NUM NUM"}},
        {"split", {"none|flat|gouraud|phong none|flat|gouraud|phong", "off"}},
        {"heatmap", {"on|off"}},
        {"wireframe", {"on|off"}},
        {"vertex-normals", {"on|off"}},
        {"face-normals", {"on|off"}},
        {"light-markers", {"on|off"}},
        {"help", {"on|off"}},
        {"open", {"PATH"}},
        {"save", {"PATH"}},
        {"screenshot", {"PATH"}},
        {"window-screenshot", {"PATH"}},
        {"inspect", {"INT INT", "INT INT INT"}},
        {"mouse", {"NUM NUM none|left|middle|shift-left"}},
        {"scroll", {"NUM NUM NUM"}},
        {"drop", {"PATH"}},
        {"wait", {"INT"}},
        {"benchmark", {"INT"}},
        {"quit", {""}},
    };
    return g;
}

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
    const glm::vec3 c = vec(w, at);
    if (c.r < 0 || c.g < 0 || c.b < 0)
        throw Error("a colour has no negative component");
    return c;
}

std::size_t lightIndex(const ViewerState& s, int i) {
    if (i < 0 || std::size_t(i) >= s.scene.lights.size())
        throw Error("light " + std::to_string(i) + ": the scene has " +
                    std::to_string(s.scene.lights.size()) + " light(s), numbered from 0");
    return std::size_t(i);
}

Object& selected(ViewerState& s) {
    Object* o = s.object();
    if (o == nullptr)
        throw Error("the scene has no object to change");
    return *o;
}

// "a quad (1..1024) or an icosphere (0..8)": the primitives that take `parameter`, and its
// range in each.
std::string rangesOf(std::string_view parameter) {
    std::string text;
    for (const PrimitiveInfo& info : primitives())
        if (const PrimitiveParameter* p = findParameter(info.primitive, parameter)) {
            const bool vowel =
                std::string_view("aeiou").find(info.name[0]) != std::string_view::npos;
            text += std::string(text.empty() ? "" : " or ") + (vowel ? "an " : "a ") +
                    std::string(info.name) + " (" + std::to_string(p->min) + ".." +
                    std::to_string(p->max) + ")";
        }
    return text;
}

} // namespace

const std::vector<std::string>& scriptCommands() {
    static const std::vector<std::string> list = [] {
        std::vector<std::string> l;
        for (const auto& [name, forms] : grammar())
            for (const std::string& f : forms)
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
        const auto it = grammar().find(l.words[0]);
        if (it == grammar().end())
            throw ParseError(s.where(l) + "unknown command \"" + l.words[0] +
                             "\" (see docs/viewer.md for the script language)");
        bool ok = false;
        for (const std::string& form : it->second)
            ok = ok || matches(l.words, form);
        if (!ok) {
            std::string forms;
            for (const std::string& f : it->second)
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
    const std::vector<std::string>& w = line.words;
    const std::string& c = w[0];
    Scene& scene = s.scene;
    auto on = [&](std::size_t i) { return w[i] == "on"; };
    (void)viewWidth;
    if (c == "shading") {
        scene.shading = parseShading(w[1]);
    } else if (c == "specular") {
        scene.specular = w[1] == "blinn" ? SpecularModel::Blinn : SpecularModel::Phong;
    } else if (c == "provoking") {
        scene.provokingVertex = w[1] == "first" ? ProvokingVertex::First : ProvokingVertex::Last;
    } else if (c == "two-sided") {
        scene.twoSided = on(1);
    } else if (c == "cull-back-faces") {
        scene.cullBackFaces = on(1);
    } else if (c == "projection") {
        camera::setProjection(scene.camera, w[1] == "orthographic" ? Projection::Orthographic
                                                                   : Projection::Perspective);
    } else if (c == "ambient") {
        scene.ambient = colour(w, 1);
    } else if (c == "background") {
        const glm::vec3 b = colour(w, 1);
        if (b.r > 1 || b.g > 1 || b.b > 1)
            throw Error("the background is a colour in [0, 1]");
        scene.image.background = b;
    } else if (c == "light") {
        if (w[1] == "add") {
            if (!s.addLight())
                throw Error("light add: the scene has 8 lights already, the most there can be");
        } else if (w[1] == "remove") {
            s.removeLight(lightIndex(s, integer(w[2])));
        } else {
            Light& l = scene.lights[lightIndex(s, integer(w[1]))];
            if (w[2] == "position") {
                l.position = vec(w, 3);
                l.directional = false;
            } else if (w[2] == "direction") {
                const glm::vec3 d = vec(w, 3);
                if (glm::length(d) == 0.0f)
                    throw Error("a light's direction must not be the zero vector");
                l.direction = glm::normalize(d);
                l.directional = true;
            } else if (w[2] == "color") {
                l.color = colour(w, 3);
            } else if (w[2] == "space") {
                l.space = w[3] == "eye" ? Space::Eye : Space::World;
            } else if (w[2] == "attach") {
                s.attachLight(std::size_t(integer(w[1])), on(3));
            }
        }
    } else if (c == "select") {
        const int i = integer(w[1]);
        if (i < 0 || std::size_t(i) >= scene.objects.size())
            throw Error("select " + w[1] + ": the scene has " +
                        std::to_string(scene.objects.size()) + " object(s), numbered from 0");
        s.selectedObject = i;
    } else if (c == "normals") {
        Object& o = selected(s);
        const NormalsMode m = w[1] == "face"   ? NormalsMode::Face
                              : w[1] == "file" ? NormalsMode::File
                                               : NormalsMode::Vertex;
        if (m == NormalsMode::File && o.spec.primitive)
            throw Error("a primitive has no file normals (use vertex or face)");
        o.spec.normals = m;
        s.markRebuild(std::size_t(s.selectedObject));
    } else if (c == "weighting") {
        Object& o = selected(s);
        o.spec.weighting = w[1] == "area"    ? Weighting::Area
                           : w[1] == "angle" ? Weighting::Angle
                                             : Weighting::Uniform;
        s.markRebuild(std::size_t(s.selectedObject));
    } else if (c == "subdivisions") {
        Object& o = selected(s);
        const int n = integer(w[1]);
        const PrimitiveParameter* p =
            o.spec.primitive ? findParameter(*o.spec.primitive, "subdivisions") : nullptr;
        if (p == nullptr || n < p->min || n > p->max)
            throw Error("subdivisions apply to " + rangesOf("subdivisions"));
        o.spec.*p->field = n;
        s.markRebuild(std::size_t(s.selectedObject));
    } else if (c == "material") {
        Object& o = selected(s);
        Material m = o.spec.material.value_or(Material::defaults());
        if (w[1] == "n") {
            m.shininess = num(w[2]);
            if (m.shininess < 0)
                throw Error("the shininess n is not negative");
        } else {
            (w[1] == "ka" ? m.ambient : w[1] == "kd" ? m.diffuse : m.specular) = colour(w, 2);
        }
        s.setMaterial(std::size_t(s.selectedObject), m);
    } else if (c == "camera") {
        Camera& cam = scene.camera;
        if (w[1] == "orbit")
            camera::orbit(cam, num(w[2]), num(w[3]));
        else if (w[1] == "pan")
            camera::pan(cam, num(w[2]) * float(viewHeight), num(w[3]) * float(viewHeight),
                        viewHeight);
        else if (w[1] == "zoom")
            camera::zoom(cam, num(w[2]));
        else if (w[1] == "reset")
            cam = s.home;
        else if (w[1] == "frame")
            camera::frame(cam, scene);
        else
            (w[1] == "eye" ? cam.eye : cam.target) = vec(w, 2);
        if (glm::length(cam.eye - cam.target) == 0.0f)
            throw Error("the camera's eye and target are the same point");
    } else if (c == "split") {
        s.split.enabled = w[1] != "off";
        if (s.split.enabled) {
            s.split.left = parseShading(w[1]);
            s.split.right = parseShading(w[2]);
        }
    } else if (c == "heatmap") {
        s.split.heatMap = on(1);
    } else if (c == "wireframe") {
        s.overlays.wireframe = on(1);
    } else if (c == "vertex-normals") {
        s.overlays.vertexNormals = on(1);
    } else if (c == "face-normals") {
        s.overlays.faceNormals = on(1);
    } else if (c == "light-markers") {
        s.overlays.lightMarkers = on(1);
    } else if (c == "help") {
        s.help = on(1);
    } else if (c == "open") {
        return {WindowAction::Open, w[1], 0};
    } else if (c == "save") {
        return {WindowAction::Save, w[1], 0};
    } else if (c == "inspect") {
        // The pixel inspector, as a click at (x, y) of view v would: the text goes to stdout.
        s.inspect(integer(w[1]), integer(w[2]), w.size() > 3 ? integer(w[3]) : 0, viewWidth,
                  viewHeight);
        std::fwrite(s.inspection.data(), 1, s.inspection.size(), stdout);
        std::fflush(stdout);
    } else if (c == "mouse" || c == "scroll") {
        // The pointer as the window would report it: the mouse code cannot tell the two apart.
        WindowAction a{WindowAction::Mouse, "", 0};
        a.x = num(w[1]);
        a.y = num(w[2]);
        if (c == "mouse") {
            a.left = w[3] == "left" || w[3] == "shift-left";
            a.middle = w[3] == "middle";
            a.shift = w[3] == "shift-left";
        } else {
            a.scroll = num(w[3]);
        }
        return a;
    } else if (c == "drop") {
        return {WindowAction::Drop, w[1], 0};
    } else if (c == "screenshot") {
        return {WindowAction::Screenshot, w[1], 0};
    } else if (c == "window-screenshot") {
        return {WindowAction::WindowScreenshot, w[1], 0};
    } else if (c == "wait") {
        return {WindowAction::Wait, "", std::max(0, integer(w[1]))};
    } else if (c == "benchmark") {
        return {WindowAction::Benchmark, "", std::max(1, integer(w[1]))};
    } else if (c == "quit") {
        return {WindowAction::Quit, "", 0};
    }
    return {};
}

} // namespace llum::viewer
