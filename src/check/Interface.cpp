// The student's active attributes and uniforms -> llum's roles, by synonyms and type.
#include "llum/check/Check.h"
#include "llum/check/StudentProgram.h"

#include "CheckInternal.h"

#include "llum/core/Error.h"

#include "llum/gl/GlApi.h" // the GL enums (OpenGL ES 3.0's on the page)
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace llum::check {

namespace {

struct Role {
    const char* name;
    bool attribute;
    std::vector<GLenum> types;
    std::vector<const char*> synonyms; // lower case; the role's own name is one of them
};

// Synonyms seen in this course's public coursework and in common tutorials.
const std::vector<Role>& roles() {
    static const std::vector<Role> r = {
        {"vertex",
         true,
         {GL_FLOAT_VEC3, GL_FLOAT_VEC4},
         {"vertex", "position", "pos", "vertexpos", "apos", "vertexposition", "vpos", "vertice"}},
        {"normal",
         true,
         {GL_FLOAT_VEC3},
         {"normal", "n", "norm", "anormal", "vertexnormal", "vnormal", "normals"}},
        {"matamb", true, {GL_FLOAT_VEC3}, {"matamb", "ka", "ambientcolor", "amatamb"}},
        {"matdiff", true, {GL_FLOAT_VEC3}, {"matdiff", "kd", "diffusecolor", "amatdiff", "color"}},
        {"matspec", true, {GL_FLOAT_VEC3}, {"matspec", "ks", "specularcolor", "amatspec"}},
        {"matshin", true, {GL_FLOAT}, {"matshin", "shininess", "ns", "shin", "amatshin"}},
        {"proj",
         false,
         {GL_FLOAT_MAT4},
         {"proj", "projection", "projmatrix", "projectionmatrix", "pm"}},
        {"view", false, {GL_FLOAT_MAT4}, {"view", "viewmatrix", "vm"}},
        {"TG", false, {GL_FLOAT_MAT4}, {"tg", "model", "modelmatrix", "mm"}},
        {"NormalMatrix", false, {GL_FLOAT_MAT3}, {"normalmatrix", "nm", "normalmat"}},
        {"posFocus",
         false,
         {GL_FLOAT_VEC3, GL_FLOAT_VEC4},
         {"posfocus", "posfoc", "posfocusos", "posllum", "lightpos", "lightposition", "focuspos",
          "posiciofocus", "posf", "posfoco", "posluz", "posllum", "posicionluz", "posiciollum",
          "posicionfoco", "focuspos", "focuposition"}},
        {"If",
         false,
         {GL_FLOAT_VEC3},
         {"if", "colorfocus", "colfocus", "colfoc", "colorfoc", "colfocusos", "lightcolor",
          "lightcolour", "colorllum", "colllum", "colorfoco", "colfoco", "colorluz", "colluz",
          "focuscolor", "focuscolour", "lightintensity", "intensitatfocus"}},
        {"Ia",
         false,
         {GL_FLOAT_VEC3},
         {"ia", "llumambient", "llumamb", "ambientlight", "ambient", "colorambient", "lightambient",
          "ambientcolor", "luzambiente", "luzambient", "colambient", "colorambiente",
          "llumambiental", "ambientllum"}},
        {"numLights",
         false,
         {GL_INT, GL_UNSIGNED_INT},
         {"numlights", "numfocus", "nfocus", "numfocusos", "nlights", "lightcount", "numllums",
          "nfocuses"}},
    };
    return r;
}

std::string lower(std::string s) {
    for (char& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// A name's hint of the space it is in (posFocusSCO, lightPosWorld, posFocus_SCA): the suffix
// cut off and the space returned ("SCO" or "SCA"), or "" without one.
std::string cutSpaceSuffix(std::string& n) {
    static const std::pair<const char*, const char*> SUFFIXES[] = {
        {"sco", "SCO"}, {"eye", "SCO"},   {"view", "SCO"}, {"camera", "SCO"},
        {"sca", "SCA"}, {"world", "SCA"}, {"mon", "SCA"}};
    for (const auto& [suffix, space] : SUFFIXES) {
        const std::size_t k = std::strlen(suffix);
        if (n.size() > k + 2 && n.compare(n.size() - k, k, suffix) == 0) {
            n.resize(n.size() - k);
            while (!n.empty() && n.back() == '_')
                n.pop_back();
            return space;
        }
    }
    return "";
}

std::string baseName(const std::string& active) {
    const auto b = active.find('[');
    return b == std::string::npos ? active : active.substr(0, b);
}

const char* typeName(GLenum t) {
    switch (t) {
    case GL_FLOAT:
        return "float";
    case GL_FLOAT_VEC2:
        return "vec2";
    case GL_FLOAT_VEC3:
        return "vec3";
    case GL_FLOAT_VEC4:
        return "vec4";
    case GL_FLOAT_MAT3:
        return "mat3";
    case GL_FLOAT_MAT4:
        return "mat4";
    case GL_INT:
        return "int";
    case GL_UNSIGNED_INT:
        return "uint";
    case GL_BOOL:
        return "bool";
    default:
        return "other";
    }
}

bool allows(const Role& r, GLenum type) {
    return std::find(r.types.begin(), r.types.end(), type) != r.types.end();
}

// Numbered lights instead of an array (posFocus0, posFocus1; colFocus1, colFocus2; llum1,
// llum2): the uniforms of the role's type whose name, its trailing number cut off, is a
// synonym (for the position also llum, focus, foc, light), numbered one after the other from
// 0 or 1, at least two. They are marked used and bound as one array; none: numbered is empty.
RoleBinding numberedLights(const Role& r, const std::vector<ActiveVariable>& uniforms,
                           std::vector<bool>& used) {
    if (std::string(r.name) != "posFocus" && std::string(r.name) != "If")
        return {};
    const bool position = std::string(r.name) == "posFocus";
    std::map<int, std::size_t> byNumber;
    std::string hint;
    GLenum type = 0;
    for (std::size_t i = 0; i < uniforms.size(); ++i) {
        const ActiveVariable& v = uniforms[i];
        if (used[i] || v.size != 1 || !allows(r, v.type) || v.name.find('[') != std::string::npos)
            continue;
        std::string n = lower(v.name);
        n.erase(std::remove(n.begin(), n.end(), '_'), n.end());
        std::size_t d = n.size();
        while (d > 0 && std::isdigit(static_cast<unsigned char>(n[d - 1])))
            --d;
        if (d == n.size() || d == 0 || n.size() - d > 2)
            continue;
        const int number = std::stoi(n.substr(d));
        n.resize(d);
        const std::string space = cutSpaceSuffix(n);
        const bool known =
            std::find(r.synonyms.begin(), r.synonyms.end(), n) != r.synonyms.end() ||
            (position && (n == "llum" || n == "focus" || n == "foc" || n == "light"));
        if (!known || (type != 0 && v.type != type) || byNumber.count(number))
            continue;
        type = v.type;
        hint = space;
        byNumber[number] = i;
    }
    if (byNumber.size() < 2 || byNumber.begin()->first > 1 ||
        byNumber.rbegin()->first - byNumber.begin()->first + 1 != int(byNumber.size()))
        return {};
    RoleBinding b{r.name, uniforms[byNumber.begin()->second], false, hint, {}};
    b.variable.size = int(byNumber.size());
    for (const auto& [number, i] : byNumber) {
        used[i] = true;
        b.numbered.push_back(uniforms[i].name);
    }
    return b;
}

} // namespace

std::string glslTypeName(unsigned type) {
    return typeName(GLenum(type));
}

bool lightLikeName(const std::string& name) {
    const std::string n = lower(name);
    for (const char* hint : {"pos", "foc", "light", "llum", "luz", "amb"})
        if (n.find(hint) != std::string::npos)
            return true;
    return false;
}

bool observerLike(const ActiveVariable& v) {
    if ((v.type != GL_FLOAT_VEC3 && v.type != GL_FLOAT_VEC4) || v.size != 1 ||
        v.name.find('[') != std::string::npos)
        return false;
    const std::string n = lower(v.name);
    for (const char* hint : {"obs", "cam", "eye"})
        if (n.find(hint) != std::string::npos)
            return true;
    return false;
}

bool positionLike(const ActiveVariable& v) {
    if ((v.type != GL_FLOAT_VEC3 && v.type != GL_FLOAT_VEC4) || v.size != 1 ||
        v.name.find('[') != std::string::npos || !lightLikeName(v.name) || observerLike(v))
        return false;
    const std::string n = lower(v.name);
    for (const char* other : {"col", "amb", "int", "dir"})
        if (n.find(other) != std::string::npos)
            return false;
    return true;
}

const RoleBinding* Interface::find(const std::string& role) const {
    for (const RoleBinding& b : bound)
        if (b.role == role)
            return &b;
    return nullptr;
}

int Interface::lightSlots() const {
    const RoleBinding* p = find("posFocus");
    return p ? p->variable.size : 0;
}

// llum/check/StudentProgram.h; here, with the interface, so that the page (web/) has it too.
LightSpace lightSpaceFor(const Interface& roles, const CheckOptions& options) {
    const RoleBinding* p = roles.find("posFocus");
    if (options.lightSpaceGiven || !p || p->spaceHint.empty())
        return options.lightSpace;
    return p->spaceHint == "SCO" ? LightSpace::Eye : LightSpace::World;
}

Interface mapInterface(const std::vector<ActiveVariable>& attributes,
                       const std::vector<ActiveVariable>& uniforms,
                       const std::map<std::string, std::string>& names) {
    Interface out;
    std::vector<bool> usedA(attributes.size()), usedU(uniforms.size());
    for (const auto& entry : names) {
        const std::string& role = entry.first; // a plain reference: clang 14 cannot capture
                                               // a structured binding
        const bool known = std::any_of(roles().begin(), roles().end(),
                                       [&](const Role& r) { return role == r.name; });
        if (!known)
            out.errors.push_back("--names: \"" + role + "\" is not a role");
    }
    for (const Role& r : roles()) {
        const auto& vars = r.attribute ? attributes : uniforms;
        auto& used = r.attribute ? usedA : usedU;
        const auto given = names.find(r.name);
        std::optional<std::size_t> hit;
        std::string hint;
        if (given != names.end()) {
            for (std::size_t i = 0; i < vars.size(); ++i)
                if (baseName(vars[i].name) == given->second)
                    hit = i;
            if (!hit)
                out.errors.push_back("--names: " + std::string(r.name) + " -> \"" + given->second +
                                     "\": the program has no active " +
                                     (r.attribute ? "attribute" : "uniform") + " of that name");
            else if (!allows(r, vars[*hit].type)) {
                out.errors.push_back("--names: " + std::string(r.name) + " -> \"" + given->second +
                                     "\" is a " + typeName(vars[*hit].type) + ", not a " +
                                     typeName(r.types.front()));
                hit.reset();
            }
        } else {
            auto known = [&](const std::string& n) {
                return std::find(r.synonyms.begin(), r.synonyms.end(), n) != r.synonyms.end();
            };
            for (std::size_t i = 0; i < vars.size() && !hit; ++i)
                if (!used[i] && allows(r, vars[i].type) && known(lower(baseName(vars[i].name))))
                    hit = i;
            // Then with the underscores dropped and a space suffix cut off (posFocusSCO).
            for (std::size_t i = 0; i < vars.size() && !hit; ++i) {
                std::string n = lower(baseName(vars[i].name));
                n.erase(std::remove(n.begin(), n.end(), '_'), n.end());
                const std::string space = cutSpaceSuffix(n);
                if (!used[i] && allows(r, vars[i].type) && known(n)) {
                    hit = i;
                    hint = space;
                }
            }
        }
        if (!hit && given == names.end() && !r.attribute) {
            if (RoleBinding b = numberedLights(r, uniforms, used); !b.numbered.empty()) {
                out.bound.push_back(std::move(b));
                continue;
            }
        }
        if (hit) {
            used[*hit] = true;
            out.bound.push_back({r.name, vars[*hit], given != names.end(), hint, {}});
        } else {
            out.missing.push_back(r.name);
        }
    }
    for (std::size_t i = 0; i < attributes.size(); ++i)
        if (!usedA[i] && attributes[i].name.rfind("gl_", 0) != 0)
            out.unmapped.push_back("attribute " + attributes[i].name + " (" +
                                   typeName(attributes[i].type) + ")");
    for (std::size_t i = 0; i < uniforms.size(); ++i)
        if (!usedU[i]) {
            out.leftover.push_back(uniforms[i]);
            out.unmapped.push_back("uniform " + uniforms[i].name + " (" +
                                   typeName(uniforms[i].type) + ")");
        }
    return out;
}

namespace {

int components(GLenum t) {
    switch (t) {
    case GL_FLOAT_VEC2:
    case GL_INT_VEC2:
        return 2;
    case GL_FLOAT_VEC3:
    case GL_INT_VEC3:
        return 3;
    case GL_FLOAT_VEC4:
    case GL_INT_VEC4:
        return 4;
    case GL_FLOAT_MAT3:
        return 9;
    case GL_FLOAT_MAT4:
        return 16;
    case GL_FLOAT:
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_BOOL:
        return 1;
    default:
        return 0; // samplers and the rest: left alone
    }
}

std::vector<float> neutral(GLenum t) {
    const int n = components(t);
    if (t == GL_FLOAT_MAT3 || t == GL_FLOAT_MAT4) {
        const int side = t == GL_FLOAT_MAT3 ? 3 : 4;
        std::vector<float> m(std::size_t(n), 0.0f);
        for (int i = 0; i < side; ++i)
            m[std::size_t(i * side + i)] = 1.0f;
        return m;
    }
    return std::vector<float>(std::size_t(n), 1.0f);
}

} // namespace

void assignValues(Interface& interface, const std::vector<ActiveVariable>& uniforms,
                  const std::map<std::string, std::vector<float>>& set) {
    for (const ActiveVariable& v : interface.leftover) {
        if (components(v.type) == 0)
            continue;
        const std::string base = baseName(v.name);
        if (positionLike(v)) {
            interface.values.push_back({base, v.type, neutral(v.type), false, true});
            continue;
        }
        if (observerLike(v)) {
            interface.values.push_back({base, v.type, neutral(v.type), false, false, true});
            continue;
        }
        for (int i = 0; i < v.size; ++i)
            interface.values.push_back({v.size > 1 || v.name.find('[') != std::string::npos
                                            ? base + "[" + std::to_string(i) + "]"
                                            : base,
                                        v.type, neutral(v.type), false});
    }
    for (const auto& [name, value] : set) {
        const std::string base = baseName(name);
        const ActiveVariable* hit = nullptr;
        for (const ActiveVariable& u : uniforms)
            if (baseName(u.name) == base)
                hit = &u;
        if (!hit) {
            interface.errors.push_back("--set " + name + ": the program has no active uniform " +
                                       base);
            continue;
        }
        if (const auto role = std::find_if(
                interface.bound.begin(), interface.bound.end(),
                [&](const RoleBinding& b) { return baseName(b.variable.name) == base; });
            role != interface.bound.end()) {
            interface.errors.push_back("--set " + name + ": " + base + " is the role " +
                                       role->role + ", which llum sets in every probe");
            continue;
        }
        if (int(value.size()) != components(hit->type)) {
            interface.errors.push_back("--set " + name + ": " + base + " is a " +
                                       typeName(hit->type) + ", " +
                                       std::to_string(components(hit->type)) + " value(s), not " +
                                       std::to_string(value.size()));
            continue;
        }
        std::string element = name;
        if (name == base && (hit->size > 1 || hit->name.find('[') != std::string::npos))
            element = base + "[0]";
        std::erase_if(interface.values, [&](const UniformValue& u) { return u.name == element; });
        interface.values.push_back({element, hit->type, value, true});
    }
}

std::pair<std::string, std::vector<float>> parseSetArgument(const std::string& text) {
    const auto eq = text.find('=');
    const std::string usage = "--set " + text + ": expected NAME=VALUE[,VALUE...]";
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw UsageError(usage);
    std::vector<float> values;
    std::istringstream in(text.substr(eq + 1));
    for (std::string item; std::getline(in, item, ',');) {
        if (item == "true" || item == "false") {
            values.push_back(item == "true" ? 1.0f : 0.0f);
            continue;
        }
        std::size_t used = 0;
        float f = 0.0f;
        try {
            f = std::stof(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != item.size() || !std::isfinite(f))
            throw UsageError(usage + " (\"" + item + "\" is not a number)");
        values.push_back(f);
    }
    return {text.substr(0, eq), values};
}

namespace {

// A small JSON file of the user's (--names, --exercise), parsed.
nlohmann::json readJsonFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError("cannot read " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    try {
        return nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::exception& e) {
        throw UsageError(path.string() + ": not JSON: " + e.what());
    }
}

} // namespace

std::map<std::string, std::string> readNamesFile(const std::filesystem::path& path) {
    const nlohmann::json j = readJsonFile(path);
    if (!j.is_object())
        throw UsageError(path.string() + ": expected one object of role -> name");
    std::map<std::string, std::string> names;
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (!it.value().is_string())
            throw UsageError(path.string() + ": " + it.key() + ": expected a string");
        names[it.key()] = it.value().get<std::string>();
    }
    return names;
}

Exercise readExerciseFile(const std::filesystem::path& path) {
    const nlohmann::json j = readJsonFile(path);
    if (!j.is_object())
        throw UsageError(path.string() + ": expected one object (stage, lights, specular)");
    Exercise x;
    x.given = true;
    x.file = path.string();
    auto oneOf = [&](const std::string& key, const nlohmann::json& v,
                     const std::vector<std::string>& allowed) {
        if (!v.is_string() ||
            std::find(allowed.begin(), allowed.end(), v.get<std::string>()) == allowed.end()) {
            std::string list;
            for (const std::string& a : allowed)
                list += (list.empty() ? "" : ", ") + a;
            throw UsageError(path.string() + ": " + key + ": expected one of " + list);
        }
        return v.get<std::string>();
    };
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        if (key == "stage") {
            x.stage = oneOf("stage", it.value(), {"per-vertex", "per-fragment", "either"});
        } else if (key == "rubric") {
            x.rubric = readRubric(it.value().dump(), path.string() + ": rubric");
        } else if (key == "specular") {
            x.specular = oneOf("specular", it.value(), {"phong"});
        } else if (key == "lights") {
            if (!it.value().is_array() || it.value().empty())
                throw UsageError(path.string() + ": lights: expected an array of {\"kind\": ...}");
            for (std::size_t i = 0; i < it.value().size(); ++i) {
                const nlohmann::json& l = it.value()[i];
                const std::string where = "lights[" + std::to_string(i) + "]";
                if (!l.is_object() || !l.contains("kind"))
                    throw UsageError(path.string() + ": " + where +
                                     ": expected {\"kind\": "
                                     "\"scene\" or \"camera\"}");
                for (auto k = l.begin(); k != l.end(); ++k)
                    if (k.key() != "kind")
                        throw UsageError(path.string() + ": " + where + "." + k.key() +
                                         ": unknown key (kind is the only one)");
                x.lights.push_back(oneOf(where + ".kind", l["kind"], {"scene", "camera"}));
            }
        } else {
            throw UsageError(path.string() + ": " + key +
                             ": unknown key (stage, lights, specular and rubric are known)");
        }
    }
    return x;
}

} // namespace llum::check
