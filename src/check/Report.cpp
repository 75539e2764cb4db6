// The check's report as text (for the student) and JSON (for tools).
#include "CheckInternal.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cctype>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace llum::check {

namespace {

std::string fmt(const char* f, double v) {
    char b[32];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

std::string pad(std::string s, std::size_t n) {
    if (s.size() < n)
        s.append(n - s.size(), ' ');
    return s;
}

const char* ROLE_ORDER[] = {"vertex",   "normal", "matamb", "matdiff",  "matspec",
                            "matshin",  "proj",   "view",   "TG",       "NormalMatrix",
                            "posFocus", "If",     "Ia",     "numLights"};

std::string roleNote(const std::string& role, const CheckReport& r) {
    if (role == "posFocus")
        return r.lightSpace == LightSpace::World
                   ? "in SCA: the shader is expected to multiply it by view (--light-space world)"
                   : "in SCO: given multiplied by view (--light-space eye)";
    return "";
}

std::string missingNote(const std::string& role) {
    if (role == "NormalMatrix")
        return "none: computed in the shader";
    if (role == "numLights")
        return "none";
    if (role == "Ia" || role == "If" || role == "posFocus")
        return "MISSING: no active uniform (a const in the shader, or unused)";
    return "MISSING: not used by the program";
}

} // namespace

const char* verdict(const CheckReport& r) {
    if (!r.compiled)
        return "error";
    bool mistake = false, ran = false, failed = false;
    for (const Diagnosis& d : r.diagnoses) {
        if (d.id == "timeout")
            return "error";
        mistake |= d.id != "per-vertex" && d.id != "per-fragment" && d.id != "stage-unknown";
    }
    for (const ProbeResult& p : r.probes) {
        if (p.status == ProbeStatus::Crashed || p.status == ProbeStatus::Timeout)
            return "error";
        ran |= p.status == ProbeStatus::Pass || p.status == ProbeStatus::Fail;
        failed |= p.status == ProbeStatus::Fail;
    }
    if (r.passed)
        return "pass";
    return mistake || failed ? "fail" : ran ? "fail" : "inconclusive";
}

std::string formatText(const CheckReport& r) {
    std::ostringstream out;
    out << "llum check: " << r.vertexFile << " + " << r.fragmentFile << "\n";
    if (!r.compiled) {
        out << "\n"
            << r.compileError << "\n\nresult: ERROR ("
            << (r.diagnoses.empty() ? "compile-error" : r.diagnoses.front().id) << ")\n";
        return out.str();
    }
    out << "\ninterface (the program's active attributes and uniforms):\n";
    for (const char* role : ROLE_ORDER) {
        const RoleBinding* b = r.interface.find(role);
        out << "  " << pad(role, 13);
        if (b) {
            out << "<- " << b->variable.name << " (" << glslTypeName(b->variable.type);
            if (b->variable.size > 1)
                out << "[" << b->variable.size << "]";
            out << (b->fromNames ? ", from --names" : b->fromUse ? ", by its use" : "") << ")";
            for (std::size_t i = 0; i < b->numbered.size(); ++i)
                out << (i ? ", " : ", numbered lights as an array: ") << b->numbered[i];
            if (const std::string n = roleNote(role, r); !n.empty())
                out << ", " << n;
        } else {
            out << "-- " << missingNote(role);
            if (std::string(role) == "posFocus" || std::string(role) == "If" ||
                std::string(role) == "Ia")
                for (std::size_t i = 0; i < r.interface.leftover.size(); ++i)
                    out << (i ? ", " : "; uniforms left over: ") << r.interface.leftover[i].name;
        }
        out << "\n";
    }
    for (const std::string& u : r.interface.unmapped)
        out << "  unknown      " << u << ": not a role (map it with --names)\n";
    for (const UniformValue& v : r.interface.values) {
        out << "  value        " << v.name << " = ";
        if (v.scenePosition)
            out << "the scene's light position, as posFocus";
        if (v.sceneEye)
            out << "the camera's position (the observer), in the light's space";
        for (std::size_t i = 0; i < v.value.size() && !v.scenePosition && !v.sceneEye; ++i)
            out << (i ? "," : "") << fmt("%g", v.value[i]);
        out << (v.fromSet ? " (--set)" : " (neutral: --set " + v.name + "=... to change)") << "\n";
    }
    for (const std::string& e : r.interface.errors)
        out << "  error        " << e << "\n";
    for (const std::string& n : r.notes)
        out << "note: " << n << "\n";

    out << "\nprobes (against llum's reference; mean and max channel difference, pixels over "
           "the threshold):\n";
    int failed = 0, ran = 0;
    for (const ProbeResult& p : r.probes) {
        out << "  " << pad(p.probe, 18) << pad(toString(p.status), 13);
        if (p.status == ProbeStatus::Pass || p.status == ProbeStatus::Fail) {
            ++ran;
            out << "mean " << pad(fmt("%.2f", p.meanDiff), 7) << "max "
                << pad(std::to_string(p.maxDiff), 4) << "over "
                << fmt("%.1f%%", 100.0 * p.fractionOver);
            if (!p.reason.empty())
                out << "  " << p.reason;
            if (!p.diffImage.empty())
                out << "  diff " << p.diffImage;
        } else {
            out << p.reason;
        }
        if (p.status == ProbeStatus::Fail || p.status == ProbeStatus::Timeout ||
            p.status == ProbeStatus::Crashed)
            ++failed;
        out << "\n";
    }
    if (r.program.read)
        out << "\nthe program, read and traced at " << r.program.pixels
            << " pixels: the lighting is computed " << r.program.stage << "\n";
    for (const std::string& n : r.program.notes)
        out << "  note: " << n << "\n";
    out << "\ndiagnosis";
    if (!r.nearestVariant.empty())
        out << " (nearest of llum's variants: " << r.nearestVariant << ")";
    out << ":\n";
    for (const Diagnosis& d : r.diagnoses)
        out << "  " << pad(d.id, 24) << fmt("%.2f", d.confidence) << "  " << d.text << "\n";
    const std::string v = verdict(r);
    out << "\nresult: " << (v == "fail" ? "FAIL" : v == "error" ? "ERROR" : v);
    if (v != "pass" && v != "inconclusive") {
        std::string named;
        for (const Diagnosis& d : r.diagnoses)
            if (d.id != "per-vertex" && d.id != "per-fragment" && d.id != "stage-unknown")
                named += ", " + d.id;
        // Every probe's image within tolerance and still a fail: what fails is what the
        // program shows, not the images.
        if (failed == 0 && !named.empty())
            out << " (no probe's image fails; the mistakes: " << named.substr(2) << ")";
        else
            out << " (" << failed << " of " << r.probes.size() << " probes fail" << named << ")";
    } else if (v == "inconclusive") {
        out << " (no probe could run: see the reasons above)";
    }
    out << "\n";
    return out.str();
}

std::string formatJson(const CheckReport& r) {
    nlohmann::json j;
    j["passed"] = r.passed;
    j["verdict"] = verdict(r);
    j["vertex_shader"] = r.vertexFile;
    j["fragment_shader"] = r.fragmentFile;
    j["compiled"] = r.compiled;
    if (!r.compiled)
        j["compile_error"] = r.compileError;
    j["light_space"] = format(r.lightSpace);
    nlohmann::json iface = nlohmann::json::object();
    for (const RoleBinding& b : r.interface.bound)
        iface[b.role] = {{"name", b.variable.name},
                         {"type", glslTypeName(b.variable.type)},
                         {"size", b.variable.size},
                         {"from_names", b.fromNames},
                         {"from_use", b.fromUse}};
    j["interface"] = iface;
    j["missing"] = r.interface.missing;
    j["unmapped"] = r.interface.unmapped;
    j["names_errors"] = r.interface.errors;
    j["values"] = nlohmann::json::object();
    for (const UniformValue& v : r.interface.values)
        j["values"][v.name] = {{"value", v.sceneEye        ? nlohmann::json("camera position")
                                         : v.scenePosition ? nlohmann::json("scene light position")
                                                           : nlohmann::json(v.value)},
                               {"from_set", v.fromSet}};
    j["notes"] = r.notes;
    if (const FixedLight& f = r.fixedLight; f.fitted) {
        j["fixed_light"] = {{"kind", f.directional ? "directional" : "point"},
                            {"space", f.world ? "SCA" : "SCO"},
                            {"at_eye", f.atEye},
                            {f.directional ? "direction" : "position", f.position},
                            {"fit_error", f.fitError}};
        if (f.colorFitted)
            j["fixed_light"]["color"] = f.color;
    }
    j["probes"] = nlohmann::json::array();
    for (const ProbeResult& p : r.probes) {
        nlohmann::json o = {
            {"probe", p.probe},        {"purpose", p.purpose},  {"status", toString(p.status)},
            {"mean_diff", p.meanDiff}, {"max_diff", p.maxDiff}, {"fraction_over", p.fractionOver}};
        for (char& c : o["status"].get_ref<std::string&>())
            c = char(std::tolower(static_cast<unsigned char>(c)));
        if (!p.reason.empty())
            o["reason"] = p.reason;
        if (!p.diffImage.empty()) {
            o["student_image"] = p.studentImage;
            o["reference_image"] = p.referenceImage;
            o["diff_image"] = p.diffImage;
        }
        j["probes"].push_back(o);
    }
    j["nearest_variant"] = r.nearestVariant;
    j["diagnoses"] = nlohmann::json::array();
    for (const Diagnosis& d : r.diagnoses) {
        nlohmann::json x{{"id", d.id}, {"confidence", d.confidence}, {"text", d.text}};
        if (d.line > 0) {
            x["file"] = d.file;
            x["line"] = d.line;
        }
        j["diagnoses"].push_back(x);
    }
    j["program"] = {{"read", r.program.read},
                    {"stage", r.program.stage},
                    {"pixels", r.program.pixels},
                    {"notes", r.program.notes}};
    // A path or a log that is not UTF-8 (a folder's name can be any bytes): U+FFFD, not a throw.
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

namespace {

ProbeStatus probeStatusNamed(const std::string& name) {
    for (ProbeStatus s : {ProbeStatus::Pass, ProbeStatus::Fail, ProbeStatus::Skipped,
                          ProbeStatus::Inconclusive, ProbeStatus::Timeout, ProbeStatus::Crashed}) {
        std::string n = toString(s);
        for (char& c : n)
            c = char(std::tolower(static_cast<unsigned char>(c)));
        if (n == name)
            return s;
    }
    throw std::invalid_argument("no probe status \"" + name + "\"");
}

std::array<float, 3> triple(const nlohmann::json& j) {
    return {j.at(0).get<float>(), j.at(1).get<float>(), j.at(2).get<float>()};
}

} // namespace

CheckReport readJsonReport(const std::string& text, const std::string& where) {
    CheckReport r;
    try {
        const nlohmann::json j = nlohmann::json::parse(text);
        r.vertexFile = j.at("vertex_shader").get<std::string>();
        r.fragmentFile = j.at("fragment_shader").get<std::string>();
        r.compiled = j.at("compiled").get<bool>();
        r.compileError = j.value("compile_error", "");
        r.lightSpace =
            parse<LightSpace>(j.at("light_space").get<std::string>()).value_or(LightSpace::World);
        r.notes = j.at("notes").get<std::vector<std::string>>();
        if (j.contains("fixed_light")) {
            const nlohmann::json& f = j["fixed_light"];
            FixedLight& l = r.fixedLight;
            l.fitted = true;
            l.directional = f.at("kind").get<std::string>() == "directional";
            l.world = f.at("space").get<std::string>() == "SCA";
            l.atEye = f.at("at_eye").get<bool>();
            l.position = triple(f.at(l.directional ? "direction" : "position"));
            l.fitError = f.at("fit_error").get<double>();
            l.colorFitted = f.contains("color");
            if (l.colorFitted)
                l.color = triple(f["color"]);
        }
        for (const nlohmann::json& p : j.at("probes")) {
            ProbeResult o;
            o.probe = p.at("probe").get<std::string>();
            o.purpose = p.at("purpose").get<std::string>();
            o.status = probeStatusNamed(p.at("status").get<std::string>());
            o.reason = p.value("reason", "");
            o.meanDiff = p.at("mean_diff").get<double>();
            o.maxDiff = p.at("max_diff").get<int>();
            o.fractionOver = p.at("fraction_over").get<double>();
            o.studentImage = p.value("student_image", "");
            o.referenceImage = p.value("reference_image", "");
            o.diffImage = p.value("diff_image", "");
            r.probes.push_back(std::move(o));
        }
        r.nearestVariant = j.at("nearest_variant").get<std::string>();
        for (const nlohmann::json& d : j.at("diagnoses"))
            r.diagnoses.push_back({d.at("id").get<std::string>(), d.at("confidence").get<double>(),
                                   d.at("text").get<std::string>(), d.value("file", ""),
                                   d.value("line", 0)});
        if (j.contains("program")) {
            const nlohmann::json& p = j.at("program");
            r.program.read = p.value("read", false);
            r.program.stage = p.value("stage", "");
            r.program.pixels = p.value("pixels", 0);
            for (const nlohmann::json& n : p.value("notes", nlohmann::json::array()))
                r.program.notes.push_back(n.get<std::string>());
        }
        r.passed = j.at("passed").get<bool>();
        if (j.at("verdict").get<std::string>() != verdict(r))
            throw std::invalid_argument("its verdict \"" + j["verdict"].get<std::string>() +
                                        "\" is not what its probes and diagnoses give (\"" +
                                        verdict(r) + "\")");
    } catch (const std::exception& e) {
        throw ParseError(where + ": not a report of llum check --json: " + e.what());
    }
    return r;
}

} // namespace llum::check
