// The interface as bound, in words (llum/check/BindingNotes.h).
#include "llum/check/BindingNotes.h"

namespace llum::check {

std::vector<std::string> bindingNotes(const Interface& roles, LightSpace space) {
    std::vector<std::string> notes;
    std::string bound;
    for (const RoleBinding& b : roles.bound)
        bound += (bound.empty() ? "" : ", ") + b.role +
                 (b.variable.name == b.role ? "" : " = " + b.variable.name);
    if (!bound.empty())
        notes.push_back("bound: " + bound);
    if (roles.find("posFocus"))
        notes.push_back(std::string("the light's position is given in ") +
                        (space == LightSpace::Eye ? "SCO (eye space)" : "SCA (world space)"));
    std::string missing;
    for (const std::string& m : roles.missing)
        missing += (missing.empty() ? "" : ", ") + m;
    if (!missing.empty())
        notes.push_back("no uniform or attribute for: " + missing);
    for (const UniformValue& u : roles.values)
        if (!u.fromSet)
            notes.push_back(u.name + ": no role, " +
                            (u.scenePosition ? "given the light's position"
                             : u.sceneEye    ? "given the camera's position"
                                             : "given a neutral value"));
    for (const std::string& e : roles.errors)
        notes.push_back(e);
    return notes;
}

} // namespace llum::check
