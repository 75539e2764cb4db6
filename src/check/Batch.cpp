// Batch mode for teachers: one submission per subfolder, report.csv and report.html.
#include "CheckInternal.h"

#include "llum/AtomicFile.h"
#include "llum/Error.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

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

} // namespace

std::vector<BatchEntry> checkBatch(const fs::path& dir, const CheckOptions& options,
                                   const fs::path& outDir) {
    if (!fs::is_directory(dir))
        throw IoError("cannot read the folder " + dir.string());
    std::vector<fs::path> subs;
    const fs::path out = fs::weakly_canonical(outDir);
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_directory() && fs::weakly_canonical(e.path()) != out)
            subs.push_back(e.path());
    std::sort(subs.begin(), subs.end());
    fs::create_directories(outDir);
    std::vector<BatchEntry> entries;
    for (const fs::path& sub : subs) {
        BatchEntry b;
        b.student = sub.filename().string();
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
        } else {
            CheckOptions o = options;
            o.outDir = outDir / b.student;
            try {
                b.report = checkShaders(verts[0], frags[0], o);
            } catch (const Error& e) {
                b.error = e.what();
            }
        }
        entries.push_back(std::move(b));
    }

    std::ostringstream csv;
    csv << "student,passed,diagnoses,failed_probes,nearest_variant,error\n";
    for (const BatchEntry& b : entries)
        csv << csvField(b.student) << "," << (b.error.empty() && b.report.passed ? "yes" : "no")
            << "," << csvField(diagnosisList(b.report, "; ")) << ","
            << csvField(failedProbes(b.report)) << "," << csvField(b.report.nearestVariant) << ","
            << csvField(b.error.empty() ? shortLine(b.report.compileError) : b.error) << "\n";
    writeFileAtomically(outDir / "report.csv", csv.str());

    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>llum check</title><style>"
         "body{font-family:sans-serif}td,th{border:1px solid #ccc;padding:4px;vertical-align:top}"
         "table{border-collapse:collapse}img{width:64px;height:64px;border:3px solid #888}"
         "img.pass{border-color:#2a2}img.fail{border-color:#d22}.no{color:#d22}.yes{color:#2a2}"
         "</style></head><body>\n<h1>llum check</h1>\n<p>"
      << html(dir.string())
      << ": one row per submission; thumbnails: the student's probe images (green border: "
         "pass, red: fail), then llum's reference</p>\n<table>\n<tr><th>student</th>"
         "<th>passed</th><th>diagnoses</th><th>probes</th></tr>\n";
    for (const BatchEntry& b : entries) {
        const bool pass = b.error.empty() && b.report.passed;
        h << "<tr><td>" << html(b.student) << "</td><td class=\"" << (pass ? "yes" : "no") << "\">"
          << (pass ? "yes" : "no") << "</td><td>";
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
