// llum's own mutated programs: the reference and one variant per known mistake, each per
// vertex and per fragment, from shaders/check/ with a #define prelude.
#include "CheckInternal.h"

#include "llum/gl/ShaderSources.h"

#include "llum/core/Error.h"

#include <algorithm>
#include <sstream>
#include <string_view>

namespace llum::check {

namespace {

struct Mutation {
    const char* id;
    const char* define;
    bool perFragmentOnly;
    bool needsLights; // only where the interface takes several lights
    const char* text;
};

const Mutation MUTATIONS[] = {
    {"light-not-in-eye-space", "MUT_LIGHT_EYE", false, false,
     "the light position is not transformed to eye space (SCO): posFocus must be multiplied "
     "by view (--light-space eye if the exercise gives it in SCO)"},
    {"normal-matrix", "MUT_NORMAL_MAT3", false, false,
     "normals are transformed by mat3(view * TG), not by the NormalMatrix "
     "inverse(transpose(mat3(view * TG))): wrong under a non-uniform scale"},
    {"normal-not-renormalized", "MUT_NO_RENORMALIZE", true, false,
     "the interpolated normal is not normalised again in the fragment shader"},
    {"specular-without-gate", "MUT_NO_GATE", false, false,
     "the specular term is not gated by N.L > 0: a highlight shows where the light is behind "
     "the surface"},
    {"ambient-per-light", "MUT_AMBIENT_PER_LIGHT", false, true,
     "the ambient term Ia * ka is added once per light instead of once"},
    {"wrong-formula", "MUT_BLINN", false, false,
     "the specular term uses N.H (Blinn-Phong), not the lecture's R.v"},
    {"wrong-formula", "MUT_POW_ZERO", false, false,
     "shininess 0 gives pow(x, 0) = 1, a constant highlight, instead of no specular term"},
    {"wrong-formula", "MUT_NO_AMBIENT", false, false, "the ambient term Ia * ka is missing"},
    {"normal-not-renormalized", "MUT_VS_NORMALIZE_ONLY", true, false,
     "the normal is normalised in the vertex shader but not again in the fragment shader: "
     "interpolated, it is shorter than 1 between the vertices"},
    {"light-times-model", "MUT_LIGHT_TG", false, false,
     "the light position is multiplied by view * TG: TG moves the object, not the light "
     "(posFocus in SCA needs view only)"},
    {"specular-other-colour", "MUT_SPEC_WHITE", false, false,
     "the specular term is not lit by the light's colour (If) as the diffuse term is"},
    {"light-interpolated", "MUT_L_INTERPOLATED", true, false,
     "L is computed per vertex and interpolated into the fragment shader: for a close light it "
     "must be computed per fragment from the interpolated position"},
    {"ambient-diffuse-twice", "MUT_TWICE", false, false,
     "ambient and diffuse are counted twice (Lambert() + Phong(), where Phong already has the "
     "ambient and diffuse terms)"},
    {"view-from-model-vertex", "MUT_V_MODEL", false, false,
     "v is computed from the vertex in model space (normalize(-vertex)), not from its position "
     "in SCO (view * TG * vertex): the highlight is in the wrong place"},
    {"light-times-model-only", "MUT_LIGHT_TG_ONLY", false, false,
     "the light position is multiplied by TG alone: TG moves the object, and the light in SCA "
     "needs view to reach SCO"},
};

// Mistakes seen together in real pairs, by their defines (each one of MUTATIONS).
struct Combination {
    std::vector<const char*> defines;
    bool perFragmentOnly;
};
const Combination COMBINATIONS[] = {
    {{"MUT_LIGHT_EYE", "MUT_VS_NORMALIZE_ONLY"}, true},
    {{"MUT_NO_GATE", "MUT_POW_ZERO"}, false},
    {{"MUT_NO_GATE", "MUT_POW_ZERO", "MUT_VS_NORMALIZE_ONLY"}, true},
};

const Mutation& byDefine(std::string_view define) {
    for (const Mutation& m : MUTATIONS)
        if (define == m.define)
            return m;
    throw GlError("llum check: no mutation " + std::string(define));
}

// Mutations that are two ways of one thing (check_lighting.glsl picks one of each set with
// #if/#elif): never made together.
const std::vector<std::vector<std::string_view>> EXCLUSIVE = {
    {"MUT_LIGHT_EYE", "MUT_LIGHT_TG", "MUT_LIGHT_TG_ONLY"},
    {"MUT_NO_RENORMALIZE", "MUT_VS_NORMALIZE_ONLY"},
    {"MUT_AMBIENT_PER_LIGHT", "MUT_NO_AMBIENT", "MUT_TWICE"},
    {"MUT_SPEC_WHITE", "MUT_TWICE"},
    {"MUT_BLINN", "MUT_POW_ZERO"},
};

bool exclusive(std::string_view a, std::string_view b) {
    for (const auto& set : EXCLUSIVE)
        if (std::find(set.begin(), set.end(), a) != set.end() &&
            std::find(set.begin(), set.end(), b) != set.end())
            return true;
    return false;
}

std::vector<std::string> definesOf(const Variant& v) {
    std::vector<std::string> out;
    std::istringstream in(v.define);
    for (std::string d; in >> d;)
        out.push_back(d);
    return out;
}

// `v` with `m` added: its name, define, texts and ids.
void addMutation(Variant& v, const Mutation& m) {
    const bool first = v.ids.empty();
    if (!first) // the name's define list is rewritten below
        v.name.erase(v.name.rfind(" ("));
    v.name += std::string(" + ") + m.id;
    v.mutation += (first ? "" : " + ") + std::string(m.id);
    v.define += (first ? "" : " ") + std::string(m.define);
    v.text += (first ? "" : "; ") + std::string(m.text);
    v.ids.push_back(m.id);
    v.texts.push_back(m.text);
    v.name += " (" + v.define + ")";
}

} // namespace

std::vector<Variant> makeVariants(int lightSlots) {
    std::vector<Variant> out;
    for (bool perVertex : {false, true}) {
        const char* where = perVertex ? "per-vertex" : "per-fragment";
        out.push_back({where,
                       perVertex,
                       "",
                       "",
                       perVertex ? "per-vertex lighting (Gouraud), as the lecture's VS version"
                                 : "per-fragment lighting (Phong shading), as the lecture's FS "
                                   "version",
                       {},
                       {}});
        for (const Mutation& m : MUTATIONS) {
            if ((m.perFragmentOnly && perVertex) || (m.needsLights && lightSlots < 2))
                continue;
            out.push_back({std::string(where) + " + " + m.id + " (" + m.define + ")",
                           perVertex,
                           m.id,
                           m.define,
                           m.text,
                           {m.id},
                           {m.text}});
        }
        for (const Combination& c : COMBINATIONS) {
            if (c.perFragmentOnly && perVertex)
                continue;
            Variant v{where, perVertex, "", "", "", {}, {}};
            for (const char* d : c.defines)
                addMutation(v, byDefine(d));
            out.push_back(std::move(v));
        }
    }
    return out;
}

std::vector<Variant> extendVariant(const Variant& base, int lightSlots) {
    std::vector<Variant> out;
    const std::vector<std::string> has = definesOf(base);
    if (has.empty())
        return out;
    for (const Mutation& m : MUTATIONS) {
        if ((m.perFragmentOnly && base.perVertex) || (m.needsLights && lightSlots < 2))
            continue;
        if (std::find(base.ids.begin(), base.ids.end(), m.id) != base.ids.end() ||
            std::any_of(has.begin(), has.end(), [&](const std::string& d) {
                return d == m.define || exclusive(d, m.define);
            }))
            continue;
        Variant v = base;
        addMutation(v, m);
        out.push_back(std::move(v));
    }
    return out;
}

ProgramSource variantSource(const Variant& v, LightSpace space) {
    std::string prelude =
        "#version 330 core\n#define MAX_FOCUS 4\nuniform mat4 view;\nuniform mat4 TG;\n";
    if (v.perVertex)
        prelude += "#define PER_VERTEX\n";
    if (space == LightSpace::Eye)
        prelude += "#define LIGHT_SPACE_EYE\n";
    std::istringstream defines(v.define);
    for (std::string d; defines >> d;)
        prelude += "#define " + d + "\n";
    ProgramSource s;
    s.vertex.push_back({"prelude", prelude});
    s.fragment.push_back({"prelude", prelude});
    auto& lit = v.perVertex ? s.vertex : s.fragment;
    lit.push_back({"check_lighting.glsl", std::string(shaders::file("check_lighting.glsl"))});
    s.vertex.push_back({"check.vert", std::string(shaders::file("check.vert"))});
    s.fragment.push_back({"check.frag", std::string(shaders::file("check.frag"))});
    return s;
}

} // namespace llum::check
