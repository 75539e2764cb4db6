// A batch entry's grade under the exercise's rubric (or the default one), and the line that
// says which exercise and rubric a grade file comes from.
#include "BatchHtml.h"
#include "CheckInternal.h"

#include "llum/core/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>

namespace llum::check {

namespace {

std::string points(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

} // namespace

double rubricGrade(const BatchEntry& b, const Rubric& rubric) {
    if (!b.error.empty())
        return -1.0; // no report: no usable pair, a link, its budget, llum's own error
    const std::string v = verdict(b.report);
    if (v == "pass")
        return rubric.max;
    if (v == "inconclusive")
        return -1.0;
    if (v == "error")
        return rubric.errorBlank ? -1.0 : 0.0;
    int ran = 0, passed = 0;
    double probePoints = 0.0;
    for (const ProbeResult& p : b.report.probes) {
        ran += p.status != ProbeStatus::Skipped;
        passed += p.status == ProbeStatus::Pass;
        if (p.status == ProbeStatus::Pass)
            if (const auto it = rubric.probes.find(p.probe); it != rubric.probes.end())
                probePoints += it->second;
    }
    std::set<std::string> named;
    for (const Diagnosis& d : b.report.diagnoses)
        if (rubric.mistakes.count(d.id))
            named.insert(d.id);
    // Neither probe points nor a mistake the rubric names: the default's share by the probes.
    if (rubric.probes.empty() && named.empty())
        return ran == 0 ? 0.0 : rubric.max * rubric.failFraction * double(passed) / double(ran);
    double g = rubric.probes.empty() ? rubric.max : probePoints;
    for (const std::string& id : named)
        g += rubric.mistakes.at(id);
    return std::clamp(g, 0.0, rubric.max);
}

std::string gradingLine(const Exercise& exercise, const Rubric& r, Language lang) {
    const std::string ex = exercise.given ? message("grading.exercise", lang, {exercise.file})
                                          : message("grading.no-exercise", lang);
    const std::string error = r.errorBlank ? message("page.no-grade", lang) : "0";
    const std::string max = points(r.max), upTo = points(r.max * r.failFraction);
    if (!r.given || (r.probes.empty() && r.mistakes.empty()))
        return message("grading.simple", lang,
                       {ex,
                        message(r.given ? "grading.its-rubric" : "grading.default-rubric", lang),
                        max, upTo, error});
    std::string mistakes;
    for (const auto& [id, p] : r.mistakes)
        mistakes += ", " + id + " " + points(p);
    if (r.mistakes.empty())
        mistakes = message("grading.none", lang);
    if (r.probes.empty())
        return message("grading.by-mistakes", lang, {ex, max, upTo, mistakes, error});
    std::string probes;
    for (const auto& [probe, p] : r.probes)
        probes += ", " + probe + " " + points(p);
    return message("grading.by-probes", lang, {ex, max, probes, mistakes, error});
}

std::string gradingLine(const Exercise& exercise, const Rubric& r) {
    return gradingLine(exercise, r, Language::English);
}

std::string gradescopeJson(const BatchEntry& b, const Rubric& rubric, const std::string& grading) {
    nlohmann::json j;
    const double g = rubricGrade(b, rubric);
    if (g >= 0.0)
        j["score"] = g;
    std::string out = std::string("llum check: ") + verdict(b);
    if (!b.error.empty())
        out += ": " + b.error;
    else if (!b.report.compiled)
        out += ": " + b.report.compileError;
    for (const Diagnosis& d : b.report.diagnoses)
        out += "\n" + d.id + ": " + d.text;
    j["output"] = printable(out + "\ngraded by " + grading, true);
    j["tests"] = nlohmann::json::array();
    for (const ProbeResult& p : b.report.probes) {
        if (p.status == ProbeStatus::Skipped)
            continue;
        const auto it = rubric.probes.find(p.probe);
        const double max = it == rubric.probes.end() ? 0.0 : it->second;
        const bool passed = p.status == ProbeStatus::Pass;
        char diff[96];
        std::snprintf(diff, sizeof diff, ": %.1f%% of the pixels differ from the reference",
                      p.fractionOver * 100.0);
        j["tests"].push_back({{"name", p.probe + " (" + p.purpose + ")"},
                              {"score", passed ? max : 0.0},
                              {"max_score", max},
                              {"status", passed ? "passed" : "failed"},
                              {"output", printable(std::string(toString(p.status)) +
                                                       (p.reason.empty() ? diff : ": " + p.reason),
                                                   true)},
                              {"visibility", "visible"}});
    }
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Rubric readRubric(const std::string& text, const std::string& where) {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object())
        throw UsageError(where + ": expected an object (max, compile_error, fail_fraction, "
                                 "probes, mistakes)");
    Rubric r;
    r.given = true;
    auto number = [&](const nlohmann::json& v, const std::string& key, double lo, double hi) {
        if (!v.is_number() || v.get<double>() < lo || v.get<double>() > hi)
            throw UsageError(where + "." + key + ": expected a number from " + points(lo) + " to " +
                             points(hi));
        return v.get<double>();
    };
    std::set<std::string> probeIds;
    for (const Probe& p : makeProbes(16))
        probeIds.insert(p.id);
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        if (key == "max") {
            r.max = number(it.value(), key, 0.01, 1000.0);
            r.maxGiven = true;
        } else if (key == "fail_fraction") {
            r.failFraction = number(it.value(), key, 0.0, 1.0);
        } else if (key == "compile_error") {
            if (it.value() == "blank")
                r.errorBlank = true;
            else if (!(it.value().is_number() && it.value().get<double>() == 0.0))
                throw UsageError(where + ".compile_error: expected 0 or \"blank\"");
        } else if (key == "probes" || key == "mistakes") {
            if (!it.value().is_object())
                throw UsageError(where + "." + key + ": expected an object of id -> points");
            for (auto p = it.value().begin(); p != it.value().end(); ++p) {
                const std::string& id = p.key();
                if (key == "probes" && !probeIds.count(id)) {
                    std::string known;
                    for (const std::string& k : probeIds)
                        known += (known.empty() ? "" : ", ") + k;
                    throw UsageError(where + ".probes." + id + ": no such probe (" + known + ")");
                }
                if (key == "mistakes" &&
                    (id.empty() || !std::all_of(id.begin(), id.end(), [](char c) {
                         return std::islower(static_cast<unsigned char>(c)) ||
                                std::isdigit(static_cast<unsigned char>(c)) || c == '-';
                     })))
                    throw UsageError(where + ".mistakes." + id +
                                     ": not a mistake's id (docs/check.md lists them)");
                const double v = key == "probes"
                                     ? number(p.value(), key + "." + id, 0.0, 1000.0)
                                     : number(p.value(), key + "." + id, -1000.0, 1000.0);
                (key == "probes" ? r.probes : r.mistakes)[id] = v;
            }
        } else {
            throw UsageError(where + "." + key +
                             ": unknown key (max, compile_error, fail_fraction, probes and "
                             "mistakes are known)");
        }
    }
    return r;
}

} // namespace llum::check
