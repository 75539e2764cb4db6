// Batch mode for teachers: one submission per subfolder, report.csv and report.html.
#include "CheckInternal.h"

#include "llum/AtomicFile.h"
#include "llum/Error.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <thread>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    return q + "\"";
}

std::string html(const std::string& s) {
    std::string o;
    for (char c : s)
        o += c == '<'   ? "&lt;"
             : c == '>' ? "&gt;"
             : c == '&' ? "&amp;"
             : c == '"' ? "&quot;"
                        : std::string(1, c);
    return o;
}

std::string diagnosisList(const CheckReport& r, const char* sep) {
    std::string s;
    for (const Diagnosis& d : r.diagnoses) {
        char conf[16];
        std::snprintf(conf, sizeof conf, "%.2f", d.confidence);
        s += (s.empty() ? "" : sep) + d.id + " (" + conf + ")";
    }
    return s;
}

std::string failedProbes(const CheckReport& r) {
    std::string s;
    for (const ProbeResult& p : r.probes)
        if (p.status == ProbeStatus::Fail || p.status == ProbeStatus::Timeout ||
            p.status == ProbeStatus::Crashed)
            s += (s.empty() ? "" : " ") + p.probe;
    return s;
}

std::string shortLine(const std::string& s) {
    return s.substr(0, s.find('\n'));
}

std::string relative(const std::string& path, const fs::path& base) {
    return fs::relative(path, base).generic_string();
}

std::string feedback(const BatchEntry& b) {
    std::string f = std::string("llum check: ") + verdict(b);
    if (!b.error.empty())
        return f + ": " + b.error;
    if (!b.report.compiled) {
        // The stage's header and its first error lines, without the numbered source.
        std::istringstream in(b.report.compileError);
        std::string line, log;
        for (int n = 0; n < 4 && std::getline(in, line) && line.rfind("---", 0) != 0; ++n)
            log += (log.empty() ? "" : " ") + line;
        return f + ": " + log;
    }
    for (const Diagnosis& d : b.report.diagnoses)
        if (d.id != "per-vertex" && d.id != "per-fragment" && d.id != "stage-unknown")
            f += "; " + d.id + ": " + d.text;
    const std::string failed = failedProbes(b.report);
    if (!failed.empty())
        f += "; probes that fail: " + failed;
    return f;
}

std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

// Checks one subfolder; never throws.
BatchEntry checkOne(const fs::path& sub, const CheckOptions& options, const fs::path& outDir) {
    BatchEntry b;
    b.student = sub.filename().string();
    try {
        std::vector<fs::path> verts, frags;
        for (const fs::directory_entry& e : fs::directory_iterator(sub)) {
            if (e.path().extension() == ".vert")
                verts.push_back(e.path());
            if (e.path().extension() == ".frag")
                frags.push_back(e.path());
        }
        if (verts.size() != 1 || frags.size() != 1) {
            b.error = "expected one .vert and one .frag, found " + std::to_string(verts.size()) +
                      " and " + std::to_string(frags.size());
            return b;
        }
        CheckOptions o = options;
        o.outDir = outDir / b.student;
        b.report = checkShaders(verts[0], frags[0], o);
    } catch (const std::exception& e) {
        b.error = e.what();
    }
    return b;
}

} // namespace

const char* verdict(const BatchEntry& b) {
    return b.error.empty() ? verdict(b.report) : "error";
}

double moodleGrade(const BatchEntry& b, double points) {
    const std::string v = verdict(b);
    if (v == "pass")
        return points;
    if (v == "inconclusive")
        return -1.0;
    if (v == "error")
        return 0.0;
    int ran = 0, passed = 0;
    for (const ProbeResult& p : b.report.probes) {
        ran += p.status != ProbeStatus::Skipped;
        passed += p.status == ProbeStatus::Pass;
    }
    return ran == 0 ? 0.0 : points * 0.5 * double(passed) / double(ran);
}

std::vector<BatchEntry> checkBatch(const fs::path& dir, const CheckOptions& options,
                                   const fs::path& outDir, const BatchOptions& batch) {
    if (!fs::is_directory(dir))
        throw IoError("cannot read the folder " + dir.string());
    std::vector<fs::path> subs;
    const fs::path out = fs::weakly_canonical(outDir);
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_directory() && fs::weakly_canonical(e.path()) != out)
            subs.push_back(e.path());
    std::sort(subs.begin(), subs.end());
    fs::create_directories(outDir);
    // Several submissions at once: each check forks its own GL children, so the threads
    // share nothing but the index of the next submission.
    std::vector<BatchEntry> entries(subs.size());
    // LLUM_CHECK_JOBS: the default instead of one per core (scripts/sanitize.sh sets 1: under
    // ASan a child forked while another thread allocates has hung, 2026-12-17).
    unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    if (const char* env = std::getenv("LLUM_CHECK_JOBS"); env && std::atoi(env) > 0)
        cores = unsigned(std::atoi(env));
    const std::size_t jobs =
        std::min<std::size_t>(subs.size(), batch.jobs > 0 ? std::size_t(batch.jobs) : cores);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next++) < subs.size();)
            entries[i] = checkOne(subs[i], options, outDir);
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < jobs; ++t)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();

    std::ostringstream csv;
    csv << "student,verdict,passed,diagnoses,failed_probes,nearest_variant,error\n";
    for (const BatchEntry& b : entries)
        csv << csvField(b.student) << "," << verdict(b) << ","
            << (b.error.empty() && b.report.passed ? "yes" : "no") << ","
            << csvField(diagnosisList(b.report, "; ")) << "," << csvField(failedProbes(b.report))
            << "," << csvField(b.report.nearestVariant) << ","
            << csvField(b.error.empty() ? shortLine(b.report.compileError) : b.error) << "\n";
    writeFileAtomically(outDir / "report.csv", csv.str());
    if (!batch.moodle.empty()) {
        std::ostringstream m;
        m << "Identifier,Grade,Feedback comments\n";
        for (const BatchEntry& b : entries) {
            const double g = moodleGrade(b, batch.points);
            m << csvField(b.student) << "," << (g < 0.0 ? "" : number(g)) << ","
              << csvField(feedback(b)) << "\n";
        }
        writeFileAtomically(batch.moodle, m.str());
    }

    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>llum check</title><style>"
         "body{font-family:sans-serif}td,th{border:1px solid #ccc;padding:4px;vertical-align:top}"
         "table{border-collapse:collapse}img{width:64px;height:64px;border:3px solid #888}"
         "img.pass{border-color:#2a2}img.fail{border-color:#d22}.no{color:#d22}.yes{color:#2a2}"
         "</style></head><body>\n<h1>llum check</h1>\n<p>"
      << html(dir.string())
      << ": one row per submission; thumbnails: the student's probe images (green border: "
         "pass, red: fail), then llum's reference</p>\n<table>\n<tr><th>student</th>"
         "<th>verdict</th><th>diagnoses</th><th>probes</th></tr>\n";
    for (const BatchEntry& b : entries) {
        const bool pass = b.error.empty() && b.report.passed;
        h << "<tr><td>" << html(b.student) << "</td><td class=\"" << (pass ? "yes" : "no") << "\">"
          << verdict(b) << "</td><td>";
        if (!b.error.empty())
            h << html(b.error);
        else if (!b.report.compiled)
            h << "<pre>" << html(b.report.compileError) << "</pre>";
        for (const Diagnosis& d : b.report.diagnoses) {
            char conf[16];
            std::snprintf(conf, sizeof conf, "%.2f", d.confidence);
            h << "<b>" << html(d.id) << "</b> " << conf << ": " << html(d.text) << "<br>";
        }
        h << "</td><td>";
        for (const ProbeResult& p : b.report.probes) {
            if (!p.studentImage.empty())
                h << "<img class=\"" << (p.status == ProbeStatus::Pass ? "pass" : "fail")
                  << "\" src=\"" << html(relative(p.studentImage, outDir)) << "\" title=\""
                  << html(p.probe + ": " + toString(p.status)) << "\">";
            else if (p.status != ProbeStatus::Skipped)
                h << "[" << html(p.probe) << ": " << toString(p.status) << "] ";
        }
        h << "<br>";
        for (const ProbeResult& p : b.report.probes)
            if (!p.referenceImage.empty())
                h << "<img src=\"" << html(relative(p.referenceImage, outDir)) << "\" title=\""
                  << html(p.probe + ": reference") << "\">";
        h << "</td></tr>\n";
    }
    h << "</table>\n</body></html>\n";
    writeFileAtomically(outDir / "report.html", h.str());
    return entries;
}

} // namespace llum::check
