// Every light of the program judged. The check draws and traces with one light, the one llum
// maps (posFocus, If), the others' colours set to 0; each of those others whose colour is a
// uniform is then traced again on its own: its colour mapped as If (and its position uniform,
// if it has one, as posFocus), the first light's colour set to 0, in the space the exercise
// gives that light. A light with no position uniform (L = normalize(-vertSCO)) is a camera
// light: the trace probe's light is put at the eye. In each reading the statements that only
// the other lights' uniforms reach name nothing: they are judged in their own reading.
#include "CheckInternal.h"

#include "llum/glsl/Reading.h"

#include <algorithm>
#include <cctype>

namespace llum::check {

namespace {

std::string lower(std::string s) {
    for (char& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string baseName(const std::string& n) {
    return n.substr(0, n.find('['));
}

// What a light's uniforms share once the word for what they hold is cut off: colFocusCam and
// posFocusCam both give "focuscam"; a space suffix (SCO, SCA) goes too.
std::string residue(const std::string& name) {
    std::string n = lower(baseName(name));
    n.erase(std::remove(n.begin(), n.end(), '_'), n.end());
    for (const char* prefix :
         {"colour", "color", "col", "intensitat", "intens", "posicio", "position", "pos"})
        if (n.rfind(prefix, 0) == 0) {
            n = n.substr(std::string(prefix).size());
            break;
        }
    for (const char* suffix : {"sco", "sca"})
        if (n.size() > 3 && n.compare(n.size() - 3, 3, suffix) == 0)
            n.resize(n.size() - 3);
    return n;
}

bool allZero(const std::vector<float>& v) {
    return !v.empty() && std::all_of(v.begin(), v.end(), [](float x) { return x == 0.0f; });
}

// The variables of `r` that are these uniforms.
std::vector<int> uniformsIn(const glsl::StageReading& r, const std::vector<std::string>& names) {
    std::vector<int> out;
    for (const std::string& n : names)
        if (!n.empty())
            if (const int v = r.variable(baseName(n), glsl::Storage::Uniform); v >= 0)
                out.push_back(v);
    return out;
}

bool reaches(const glsl::StageReading& r, const glsl::Statement& st, const std::vector<int>& vars) {
    for (int read : st.reads) {
        if (std::find(vars.begin(), vars.end(), read) != vars.end())
            return true;
        for (int d : r.dependencies(read))
            if (std::find(vars.begin(), vars.end(), d) != vars.end())
                return true;
    }
    return false;
}

const char* kindText(const ExtraLight& x) {
    return x.space == LightSpace::Eye ? "a camera light, given in SCO" : "a scene light, in SCA";
}

} // namespace

std::vector<ExtraLight> extraLights(const Interface& roles, const CheckOptions& options) {
    std::vector<ExtraLight> out;
    const RoleBinding* colour = roles.find("If");
    const RoleBinding* position = roles.find("posFocus");
    if (!colour || colour->variable.size > 1 || (position && position->variable.size > 1))
        return out; // an array's lights are drawn together: none is off
    // The colours switchOffExtraLights set to 0 (a leftover's neutral value is 1).
    std::vector<std::string> positions, cameraNamed;
    for (const UniformValue& u : roles.values) {
        if (u.scenePosition)
            positions.push_back(u.name);
        // A light's position named for the camera too (posFocusCam: given the eye's position
        // as an observer's would be): only by its name's match with a colour's.
        const std::string n = lower(u.name);
        if (u.sceneEye &&
            (n.find("foc") != std::string::npos || n.find("light") != std::string::npos ||
             n.find("llum") != std::string::npos || n.find("luz") != std::string::npos))
            cameraNamed.push_back(u.name);
        if (!u.fromSet && !u.scenePosition && !u.sceneEye && u.type == 0x8B51 && allZero(u.value))
            out.push_back({u.name, "", LightSpace::World, ""});
    }
    // The exercise's kinds beyond the first light's (the one llum maps), in its order.
    std::vector<std::string> kinds;
    if (options.exercise.given && options.exercise.lights.size() > 1)
        kinds.assign(options.exercise.lights.begin() + 1, options.exercise.lights.end());
    auto takeKind = [&](const std::string& wanted) {
        auto it = std::find(kinds.begin(), kinds.end(), wanted);
        if (wanted.empty() && !kinds.empty())
            it = kinds.begin();
        if (it == kinds.end())
            return std::string();
        const std::string k = *it;
        kinds.erase(it);
        return k;
    };
    for (ExtraLight& x : out) {
        for (const auto* list : {&positions, &cameraNamed})
            for (const std::string& p : *list)
                if (residue(p) == residue(x.colour))
                    x.position = p;
        if (x.position.empty() && out.size() == 1 && positions.size() == 1)
            x.position = positions.front();
        if (x.position.empty()) {
            // No uniform for its position: a camera light (its L from the point alone) where
            // the exercise has a camera light left for it or its name says so; any other
            // (a car's headlights, constants moved by a matrix) is not judged on its own.
            const std::string n = lower(x.colour);
            const bool named = n.find("cam") != std::string::npos ||
                               n.find("obs") != std::string::npos ||
                               n.find("eye") != std::string::npos;
            const bool asked = !takeKind("camera").empty();
            x.space = LightSpace::Eye;
            x.camera = true;
            x.judged = named || asked;
            x.why = asked   ? "no uniform gives its position: the exercise's camera light"
                    : named ? "no uniform gives its position, its name says camera: at the eye"
                            : "no uniform gives its position, and neither its name nor the "
                              "exercise says it is a camera light";
            continue;
        }
        const std::string n = lower(x.position);
        const bool saysSco = n.size() > 3 && n.compare(n.size() - 3, 3, "sco") == 0;
        const bool saysSca = n.size() > 3 && n.compare(n.size() - 3, 3, "sca") == 0;
        const std::string kind = takeKind(saysSco ? "camera" : saysSca ? "scene" : "");
        x.space = saysSco || (!saysSca && kind == "camera") ? LightSpace::Eye : LightSpace::World;
        x.why = saysSco || saysSca ? "its name says " + std::string(saysSco ? "SCO" : "SCA")
                : kind.empty()     ? std::string(options.exercise.given
                                                     ? "the exercise names no other light: in SCA"
                                                     : "no --exercise: in SCA")
                                   : "the exercise's " + kind + " light";
    }
    return out;
}

std::set<std::pair<std::string, int>> otherLightLines(const std::string& vertexSource,
                                                      const std::string& fragmentSource,
                                                      const std::vector<std::string>& judged,
                                                      const std::vector<std::string>& others) {
    std::set<std::pair<std::string, int>> out;
    const glsl::StageReading stages[] = {
        glsl::readStage(glsl::Stage::Vertex, vertexSource, "vertex"),
        glsl::readStage(glsl::Stage::Fragment, fragmentSource, "fragment")};
    for (const glsl::StageReading& r : stages) {
        if (!r.read)
            continue;
        const std::vector<int> mine = uniformsIn(r, judged), theirs = uniformsIn(r, others);
        if (theirs.empty())
            continue;
        for (const glsl::Statement& st : r.statements)
            if (reaches(r, st, theirs) && !reaches(r, st, mine))
                out.insert({r.stage == glsl::Stage::Vertex ? "vertex" : "fragment", st.line});
    }
    return out;
}

std::vector<std::string> lightUniforms(const Interface& roles) {
    std::vector<std::string> out;
    for (const char* role : {"If", "posFocus"})
        if (const RoleBinding* b = roles.find(role))
            out.push_back(b->variable.name);
    return out;
}

void judgeExtraLights(const ProgramSource& student, const std::vector<ExtraLight>& extras,
                      const CheckOptions& options, const TraceFixed& mainFixed,
                      CheckReport& report) {
    const Interface& roles = report.interface;
    const RoleBinding* colour = roles.find("If");
    if (!colour)
        return;
    const std::string& vs = student.vertex.front().second;
    const std::string& fs = student.fragment.front().second;
    const std::vector<std::string> mainLight = lightUniforms(roles);
    for (const ExtraLight& x : extras) {
        if (!x.judged) {
            report.program.notes.push_back(
                "the light " + x.colour + " is not judged on its own (" + x.why +
                "): an exercise file with a camera light for it (--exercise) judges it at the eye");
            continue;
        }
        CheckOptions o = options;
        o.names["If"] = baseName(x.colour);
        if (!x.position.empty())
            o.names["posFocus"] = baseName(x.position);
        o.set[baseName(colour->variable.name)] = std::vector<float>(3, 0.0f);
        o.set.erase(baseName(x.colour));
        o.lightSpace = x.space;
        o.lightSpaceGiven = true;
        // The interface as that reading sees it: this light's uniforms in the roles.
        Interface mine = roles;
        std::erase_if(mine.values, [&](const UniformValue& u) {
            return u.name == x.colour || u.name == x.position;
        });
        for (RoleBinding& b : mine.bound) {
            const std::string wanted = b.role == "If"         ? x.colour
                                       : b.role == "posFocus" ? x.position
                                                              : "";
            if (wanted.empty())
                continue;
            for (const ActiveVariable& v : roles.leftover)
                if (v.name == wanted) {
                    b.variable = v;
                    b.spaceHint.clear();
                }
        }
        TraceFixed f = mainFixed;
        f.otherLines.clear();
        if (x.camera) {
            f.light = true;
            f.world = false;
            f.position = glm::vec3(0.0f);
        }
        std::vector<std::string> judged = {x.colour, x.position}, others = mainLight;
        for (const ExtraLight& y : extras)
            if (&y != &x) {
                others.push_back(y.colour);
                others.push_back(y.position);
            }
        f.otherLines = otherLightLines(vs, fs, judged, others);
        const ProgramReading r = readProgram(student, mine, o, f);
        std::string said = "the light " + x.colour + " (" + kindText(x) + ": " + x.why +
                           (x.position.empty() ? "" : "; its position " + x.position) +
                           ") judged on its own, the others off: ";
        if (!r.read) {
            report.program.notes.push_back(said + "not read (" +
                                           (r.notes.empty() ? "" : r.notes.front()) + ")");
            continue;
        }
        int named = 0;
        for (Diagnosis d : r.diagnoses) {
            // The ambient term is no light's: judged in the first reading (here the first
            // light's code still adds it, under its colour 0: Lambert() + Phong() would read
            // as ambient once per light).
            if (d.id == "no-ambient" || d.id == "ambient-without-ka" || d.id == "ambient-per-light")
                continue;
            const bool again =
                std::any_of(report.program.diagnoses.begin(), report.program.diagnoses.end(),
                            [&](const Diagnosis& m) {
                                return m.id == d.id && m.file == d.file && m.line == d.line;
                            });
            if (again)
                continue;
            d.text = "the light " + x.colour + ": " + d.text;
            report.program.diagnoses.push_back(std::move(d));
            ++named;
        }
        report.program.notes.push_back(said + (named == 0
                                                   ? "no mistake of its own"
                                                   : std::to_string(named) + " mistake" +
                                                         (named > 1 ? "s" : "") + " of its own"));
    }
}

} // namespace llum::check
