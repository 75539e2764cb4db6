// The trace at each failing probe's worst pixel: made by the batch's worker beside the probe's
// images, shown compactly on the student's page.
#include "BatchTrace.h"

#include "CheckInternal.h"

#include "llum/check/Trace.h"
#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneLoader.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace llum::check {

namespace fs = std::filesystem;
using nlohmann::json;

std::pair<int, int> worstPixel(const Image& student, const Image& reference) {
    if (student.width <= 0 || student.height <= 0 || student.width != reference.width ||
        student.height != reference.height)
        return {-1, -1};
    int best = -1;
    std::pair<int, int> at{-1, -1};
    for (int y = 0; y < student.height; ++y)
        for (int x = 0; x < student.width; ++x) {
            const glm::u8vec4 s = student.at(x, y), r = reference.at(x, y);
            int d = 0;
            for (int c = 0; c < 3; ++c)
                d = std::max(d, std::abs(int(s[c]) - int(r[c])));
            if (d > best) {
                best = d;
                at = {x, y};
            }
        }
    return at;
}

std::string tracePath(const ProbeResult& probe) {
    const std::string suffix = "-diff.png";
    const std::string& d = probe.diffImage;
    if (d.size() < suffix.size() || d.compare(d.size() - suffix.size(), suffix.size(), suffix))
        return "";
    return d.substr(0, d.size() - suffix.size()) + "-trace.json";
}

namespace {

json bytes(glm::u8vec4 c) {
    return {int(c.r), int(c.g), int(c.b), int(c.a)};
}

// The probe's scene as the check drew it: the probe, moved by --view, with the light the
// program fixes where it has no uniform for it (what the check fitted).
std::map<std::string, Scene> probeScenes(const CheckOptions& options, const CheckReport& report) {
    std::map<std::string, Scene> out;
    for (Probe& p : makeProbes(options.size)) {
        if (options.view || options.up != UpAxis::Auto) {
            LoadOptions moved;
            moved.view = options.view;
            moved.up = options.up;
            applyView(p.scene.camera, moved);
        }
        const FixedLight& l = report.fixedLight;
        if (!report.interface.find("posFocus") && l.fitted && !l.directional &&
            !p.scene.lights.empty()) {
            const glm::vec3 at{l.position[0], l.position[1], l.position[2]};
            p.scene.lights[0].position =
                l.world ? at : glm::vec3(glm::inverse(p.scene.camera.view()) * glm::vec4(at, 1));
        }
        out.emplace(p.id, std::move(p.scene));
    }
    return out;
}

void writeJson(const std::string& path, const json& j) {
    try {
        writeFileAtomically(path, j.dump(1) + "\n");
    } catch (const std::exception&) {
        // The page then shows no trace for this probe; the check's own files stand.
    }
}

} // namespace

void traceWorstPixels(const fs::path& vertex, const fs::path& fragment, const CheckOptions& options,
                      const CheckReport& report) {
    struct Job {
        const ProbeResult* probe;
        std::string path;
        std::pair<int, int> pixel;
        glm::u8vec4 student, reference;
        Scene scene;
    };
    std::vector<Job> jobs;
    try {
        if (options.outDir.empty() || !report.compiled)
            return;
        std::map<std::string, Scene> scenes;
        for (const ProbeResult& p : report.probes) {
            const std::string path = tracePath(p);
            if (p.status != ProbeStatus::Fail || path.empty() || p.studentImage.empty() ||
                p.referenceImage.empty())
                continue;
            const Image s = readPng(p.studentImage), r = readPng(p.referenceImage);
            const std::pair<int, int> at = worstPixel(s, r);
            if (at.first < 0)
                continue;
            if (scenes.empty())
                scenes = probeScenes(options, report);
            const auto scene = scenes.find(p.probe);
            if (scene == scenes.end())
                continue;
            jobs.push_back({&p, path, at, s.at(at.first, at.second), r.at(at.first, at.second),
                            scene->second});
        }
        if (jobs.empty())
            return;
        const ShaderPair pair = readShaderPair(vertex, fragment);
        std::unique_ptr<Tracer> tracer;
        ChildJob job;
        job.setup = [&]() -> std::string {
            try {
                tracer = std::make_unique<Tracer>(pair, options);
            } catch (const std::exception& e) {
                return e.what();
            }
            return "";
        };
        job.describe = [&] {
            json all = json::array();
            for (const Job& j : jobs) {
                try {
                    const PixelTrace t = tracer->trace(j.scene, j.pixel.first, j.pixel.second);
                    all.push_back({{"trace", json::parse(traceJson(t, pair))},
                                   {"same_pixel", t.drawnBytes[0] == j.student.r &&
                                                      t.drawnBytes[1] == j.student.g &&
                                                      t.drawnBytes[2] == j.student.b}});
                } catch (const std::exception& e) {
                    all.push_back({{"error", std::string("llum could not trace it: ") + e.what()}});
                }
            }
            return all.dump();
        };
        // llum's own time, as the program's reading is: one --timeout for the copies and all
        // the pixels, outside the submission's budget.
        job.own = true;
        const BudgetPause pause;
        const ChildOutcome o = runInChildren(job, options.timeoutSeconds);
        json all = o.setupError.empty() ? json::parse(o.description, nullptr, false) : json();
        for (std::size_t i = 0; i < jobs.size(); ++i) {
            const Job& j = jobs[i];
            json out{{"probe", j.probe->probe},
                     {"pixel", {j.pixel.first, j.pixel.second}},
                     {"student_pixel", bytes(j.student)},
                     {"reference_pixel", bytes(j.reference)}};
            if (!o.setupError.empty())
                out["error"] = o.setupTimedOut
                                   ? std::string("the trace timed out")
                                   : "the program could not be traced: " +
                                         o.setupError.substr(0, o.setupError.find('\n'));
            else if (!all.is_array() || all.size() != jobs.size())
                out["error"] = "the trace's answer could not be read";
            else if (all[i].contains("error"))
                out["error"] = all[i]["error"];
            else {
                out["trace"] = all[i]["trace"];
                out["same_pixel"] = all[i]["same_pixel"];
            }
            writeJson(j.path, out);
        }
    } catch (const Interrupted&) {
        throw;
    } catch (const std::exception& e) {
        for (const Job& j : jobs)
            writeJson(j.path, {{"probe", j.probe->probe},
                               {"pixel", {j.pixel.first, j.pixel.second}},
                               {"error", std::string("llum could not trace it: ") + e.what()}});
    }
}

namespace {

std::string trimmed(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos)
        return "";
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::string number(const json& v) {
    if (!v.is_number())
        return "?";
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v.get<double>());
    return b;
}

std::string valueText(const json& value) {
    if (!value.is_array())
        return "?";
    if (value.size() == 1)
        return number(value[0]);
    std::string s = "(";
    for (std::size_t i = 0; i < value.size(); ++i)
        s += (i ? ", " : "") + number(value[i]);
    return s + ")";
}

std::string colourText(const json& c, int n) {
    if (!c.is_array())
        return "?";
    std::string s = "(";
    for (int i = 0; i < n && i < int(c.size()); ++i)
        s += (i ? ", " : "") + (c[std::size_t(i)].is_number()
                                    ? std::to_string(c[std::size_t(i)].get<int>())
                                    : std::string("?"));
    return s + ")";
}

// One stage's executed statements: the source line once, then its values; `departure` the
// value to mark (line and name), or none.
void stageHtml(std::ostringstream& h, const json& values, const std::string& file,
               const std::vector<std::string>& src, int departureLine,
               const std::string& departureName, Language language) {
    h << "<pre class=\"trace\">";
    int lastLine = 0;
    bool marked = false;
    for (const json& v : values) {
        if (v.value("input", false))
            continue; // a uniform, a varying: the stage's inputs, shown by the values they give
        const int line = v.value("line", 0);
        if (line != lastLine) {
            const std::string text =
                line > 0 && line <= int(src.size()) ? trimmed(src[std::size_t(line - 1)]) : "";
            h << "<span class=\"st\"><span class=\"n\">" << file << ":" << line << "</span> "
              << htmlText(text) << "</span>\n";
            lastLine = line;
        }
        const std::string name = v.value("name", "");
        const bool dep = !marked && line == departureLine && name == departureName;
        marked = marked || dep;
        h << (dep ? "<span class=\"dep\">" : "<span>") << "    " << htmlText(name);
        if (const int it = v.value("iteration", 0); it > 0)
            h << " [" << it << "]";
        h << " = " << htmlText(valueText(v["value"]));
        if (v.contains("matches"))
            h << " <i>= " << htmlText(v["matches"].get<std::string>()) << "</i>";
        else if (v.contains("mistake") && v["mistake"].contains("id"))
            h << " <i>= " << htmlText(v["mistake"].value("text", "")) << " ["
              << htmlText(v["mistake"]["id"].get<std::string>()) << "]</i>";
        if (dep)
            h << " &larr; " << htmlText(message("trace.departs", language));
        h << "</span>\n";
    }
    h << "</pre>\n";
}

} // namespace

std::string traceHtml(const std::string& traceFile, const std::string& vertexSource,
                      const std::string& fragmentSource, Language language) {
    const json j = json::parse(traceFile, nullptr, false);
    if (!j.is_object() || !j.contains("pixel") || !j["pixel"].is_array() || j["pixel"].size() != 2)
        return "";
    std::ostringstream h;
    const std::string x = std::to_string(j["pixel"][0].get<int>()),
                      y = std::to_string(j["pixel"][1].get<int>());
    h << "<p>" << htmlText(message("trace.at", language, {x, y}));
    if (j.contains("student_pixel"))
        h << " "
          << htmlText(message("trace.colours", language,
                              {colourText(j["student_pixel"], 3),
                               colourText(j.value("reference_pixel", json()), 3)}));
    h << "</p>\n";
    if (j.contains("error")) {
        h << "<p class=\"dim\">" << htmlText(j["error"].get<std::string>()) << "</p>\n";
        return h.str();
    }
    const json& t = j.value("trace", json::object());
    if (!t.value("covered", false)) {
        h << "<p class=\"dim\">" << htmlText(message("trace.background", language)) << "</p>\n";
        return h.str();
    }
    if (!j.value("same_pixel", false)) {
        // The trace drew another pixel than the probe's image has: its values are not the
        // probe's, so they are not shown as if they were.
        h << "<p class=\"dim\">" << htmlText(message("trace.other-pixel", language)) << "</p>\n";
        return h.str();
    }
    std::string depFile;
    int depLine = 0;
    std::string depName;
    if (t.contains("departure")) {
        depFile = t["departure"].value("file", "");
        depLine = t["departure"].value("line", 0);
        depName = t["departure"].value("name", "");
        h << "<p class=\"dep-line\">"
          << htmlText(message(
                 "trace.departure", language,
                 {(depFile == "vertex" ? "vert:" : "frag:") + std::to_string(depLine), depName}))
          << "</p>\n";
    } else {
        h << "<p class=\"dep-line\">" << htmlText(message("trace.no-departure", language))
          << "</p>\n";
    }
    if (t.contains("fragment"))
        stageHtml(h, t["fragment"].value("values", json::array()), "frag",
                  sourceLines(fragmentSource), depFile == "fragment" ? depLine : 0, depName,
                  language);
    if (t.contains("vertex") && t["vertex"].is_array() && !t["vertex"].empty()) {
        h << "<p class=\"dim\">" << htmlText(message("trace.vertex", language)) << "</p>\n";
        stageHtml(h, t["vertex"][0].value("values", json::array()), "vert",
                  sourceLines(vertexSource), depFile == "vertex" ? depLine : 0, depName, language);
    }
    return h.str();
}

} // namespace llum::check
