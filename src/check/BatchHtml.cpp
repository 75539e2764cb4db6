// report.html and each student's page, for a teacher who skims: the class first, then one
// table, then a page per student.
#include "BatchHtml.h"

#include "BatchTrace.h"
#include "CheckInternal.h"

#include "llum/core/Messages.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

bool isStage(const std::string& id) {
    return id == "per-vertex" || id == "per-fragment" || id == "stage-unknown";
}

std::string fixed(const char* f, double v) {
    char b[32];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

std::string gradeText(double g) {
    return g < 0.0 ? std::string() : fixed("%.2f", g);
}

std::string stageOf(const CheckReport& r) {
    if (!r.program.stage.empty() && r.program.stage != "unknown")
        return r.program.stage;
    for (const Diagnosis& d : r.diagnoses)
        if (isStage(d.id))
            return d.id;
    return "";
}

} // namespace

std::string diagnosisPlace(const Diagnosis& d, const CheckReport& r) {
    if (d.line <= 0)
        return "";
    const std::string file = d.file == "vertex"     ? r.vertexFile
                             : d.file == "fragment" ? r.fragmentFile
                                                    : d.file;
    return fs::path(file).filename().string() + ":" + std::to_string(d.line);
}

namespace {

std::vector<const Diagnosis*> mistakesOf(const BatchEntry& b) {
    std::vector<const Diagnosis*> m;
    if (b.error.empty())
        for (const Diagnosis& d : b.report.diagnoses)
            if (!isStage(d.id))
                m.push_back(&d);
    return m;
}

// The driver's first error line: what the table shows of a compile error.
std::string firstError(const std::string& log) {
    std::istringstream in(log);
    std::string line, first;
    while (std::getline(in, line))
        if (line.find("error") != std::string::npos && line.find(':') != std::string::npos) {
            first = line;
            if (line.find("does not compile") == std::string::npos &&
                line.find("does not link") == std::string::npos)
                break;
        }
    return first.size() > 160 ? first.substr(0, 157) + "..." : first;
}

std::string href(const std::string& path) {
    return htmlText(urlPath(path));
}

std::string relativeTo(const std::string& path, const fs::path& base) {
    return fs::relative(path, base).generic_string();
}

const char* STYLE =
    "body{font:14px/1.35 sans-serif;margin:12px 16px;color:#222;max-width:1320px}"
    "h1{font-size:20px;margin:0 0 4px}h2{font-size:16px;margin:14px 0 6px}"
    "small,.dim{color:#666}a{color:#15c}"
    ".glance{display:flex;gap:18px;flex-wrap:wrap;align-items:flex-start}"
    ".glance>div{border:1px solid #ddd;border-radius:6px;padding:6px 10px}"
    ".count{display:inline-block;margin-right:12px}.count b{font-size:20px;display:block}"
    ".v-pass{color:#1a7f1a}.v-fail{color:#c62020}.v-error{color:#a0522d}"
    ".v-inconclusive,.v-no-pair{color:#777}"
    ".hist{display:flex;align-items:flex-end;gap:3px;height:90px}"
    ".hist div{display:flex;flex-direction:column;justify-content:flex-end;align-items:center;"
    "width:30px;height:100%;font-size:11px}.hist i{display:block;width:100%;background:#6a8fd0}"
    ".hist .none i{background:#bbb}.mist li{margin:1px 0}"
    "table{border-collapse:collapse;width:100%}"
    "th,td{border-bottom:1px solid #e4e4e4;padding:3px 6px;vertical-align:top;text-align:left}"
    "th{background:#f3f3f3;position:sticky;top:0;cursor:pointer;user-select:none;"
    "white-space:nowrap}"
    "th[aria-sort=ascending]::after{content:' \\25b2'}"
    "th[aria-sort=descending]::after{content:' \\25bc'}"
    "td.num{text-align:right;white-space:nowrap}.m{display:inline-block;margin:0 6px 1px 0}"
    ".m code{color:#666;font-size:12px}"
    "td.probes,td.stage{white-space:nowrap}"
    "img.t{width:20px;height:20px;border:2px solid #999;margin:0 1px 0 0;"
    "image-rendering:pixelated}"
    "img.pass{border-color:#2a2}img.fail{border-color:#d22}"
    ".tools{margin:8px 0;display:flex;gap:14px;align-items:center;flex-wrap:wrap}"
    ".tools input[type=search]{width:260px}"
    ".cards{display:flex;flex-wrap:wrap;gap:10px}"
    "figure{display:inline-block;margin:0 4px 0 0;text-align:center;font-size:12px}"
    "figure img{width:96px;height:96px;image-rendering:pixelated;border:1px solid #999}"
    ".probe{border:1px solid #ddd;border-radius:6px;padding:6px;width:310px}"
    ".probe h3{font-size:14px;margin:0 0 2px}.probe div{font-size:12px;min-height:3em}"
    "pre{background:#f6f6f6;padding:6px;overflow-x:auto;white-space:pre-wrap}"
    "pre.src span{display:block}pre.src .hit{background:#ffe1e1}"
    "pre.src .n{color:#999;display:inline-block;width:3.5em;user-select:none}"
    "section.trace{margin:0 0 10px}section.trace h3{font-size:14px;margin:8px 0 2px}"
    "section.trace p{margin:2px 0}pre.trace{font-size:12px;margin:2px 0}"
    "pre.trace .st{color:#555}pre.trace .n{color:#999;display:inline-block;width:5.5em}"
    "pre.trace i{color:#1a7f1a;font-style:normal}pre.trace .dep{background:#ffe1e1;"
    "font-weight:bold}.dep-line{font-weight:bold}p.tr{margin:2px 0;font-size:12px}"
    "table.side{table-layout:fixed;margin:4px 0}table.side th,table.side td{width:50%;"
    "position:static;cursor:auto}pre.code{font-size:12px;margin:0}"
    "pre.code .n{color:#999;display:inline-block;width:3em;user-select:none}";

// The table's sort and filter: plain JavaScript, in the page, nothing online.
const char* SCRIPT = R"JS(
(function () {
  const table = document.getElementById('students');
  const body = table.tBodies[0];
  const rows = Array.from(body.rows);
  const text = rows.map((r) => r.textContent.toLowerCase());
  const filter = document.getElementById('filter');
  const boxes = Array.from(document.querySelectorAll('input[name=category]'));
  const shown = document.getElementById('shown');
  function apply() {
    const q = filter.value.trim().toLowerCase();
    const on = new Set(boxes.filter((b) => b.checked).map((b) => b.value));
    let n = 0;
    rows.forEach((r, i) => {
      const show = on.has(r.dataset.category) && (q === '' || text[i].includes(q));
      r.hidden = !show;
      n += show ? 1 : 0;
    });
    shown.textContent = shown.dataset.template.replace('{1}', n).replace('{2}', rows.length);
  }
  filter.addEventListener('input', apply);
  boxes.forEach((b) => b.addEventListener('change', apply));
  const heads = Array.from(table.tHead.rows[0].cells);
  heads.forEach((th, col) => th.addEventListener('click', () => {
    const dir = th.getAttribute('aria-sort') === 'ascending' ? -1 : 1;
    heads.forEach((h) => h.removeAttribute('aria-sort'));
    th.setAttribute('aria-sort', dir > 0 ? 'ascending' : 'descending');
    const numeric = th.dataset.type === 'number';
    const key = (r) => { const c = r.cells[col]; return c.dataset.v ?? c.textContent.trim(); };
    const order = rows.map((r, i) => [r, key(r), i]);
    order.sort((a, b) => {
      if (numeric) {
        const x = a[1] === '' ? NaN : Number(a[1]), y = b[1] === '' ? NaN : Number(b[1]);
        if (isNaN(x) || isNaN(y)) return isNaN(x) === isNaN(y) ? a[2] - b[2] : isNaN(x) ? 1 : -1;
        return dir * (x - y) || a[2] - b[2];
      }
      return dir * a[1].localeCompare(b[1]) || a[2] - b[2];
    });
    order.forEach((o) => body.appendChild(o[0]));
  }));
  document.querySelectorAll('a[data-mistake]').forEach((a) => a.addEventListener('click', (e) => {
    e.preventDefault();
    filter.value = a.dataset.mistake;
    boxes.forEach((b) => { b.checked = true; });
    apply();
    table.scrollIntoView();
  }));
  apply();
})();
)JS";

const char* CATEGORIES[] = {"pass", "fail", "error", "no-pair", "inconclusive"};

std::string categoryLabel(const std::string& c, Language language) {
    return message("verdict." + c, language);
}

std::string say(const ClassReport& c, const char* id, const std::vector<std::string>& args = {}) {
    return htmlText(message(id, c.language, args));
}

// What llum writes in English only (a probe's reason, the pair taken and why): marked so
// under another language.
std::string english(const ClassReport& c) {
    return c.language == Language::English ? "" : " lang=\"en\"";
}

// A probe's status as the catalogue names it: "probe.fail", ...
std::string statusId(ProbeStatus status) {
    std::string id = toString(status);
    for (char& ch : id)
        ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return "probe." + id;
}

// A diagnosis in a sentence: its own detailed text in English, the catalogue's otherwise.
std::string sentenceOf(const Diagnosis& d, Language language) {
    return language == Language::English ? d.text : mistakeSentence(d.id, language, d.text);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

// The rows a teacher should look at first, each with why.
std::vector<std::pair<std::size_t, std::string>> lookFirst(const std::vector<BatchEntry>& entries,
                                                           const ClassReport& c) {
    // The usual grade of each set of mistakes (three rows or more with it).
    std::map<std::string, std::vector<double>> bySet;
    std::vector<std::string> setOf(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
        std::set<std::string> ids;
        for (const Diagnosis* d : mistakesOf(entries[i]))
            ids.insert(d->id);
        for (const std::string& id : ids)
            setOf[i] += id + " ";
        if (c.grades[i] >= 0.0 && !setOf[i].empty())
            bySet[setOf[i]].push_back(c.grades[i]);
    }
    std::vector<std::pair<std::size_t, std::string>> out;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const BatchEntry& b = entries[i];
        std::string why;
        const Language lang = c.language;
        if (b.error.find("llum's own error") != std::string::npos)
            why = message("report.look-own-error", lang);
        else if (reportCategory(b) == "inconclusive")
            why = message("report.look-inconclusive", lang);
        else if (b.error.empty()) {
            for (const Diagnosis& d : b.report.diagnoses)
                if (d.id == "stage-unknown")
                    why = message("report.look-stage", lang);
                else if (d.confidence < 0.6 && why.empty())
                    why = message("report.look-unsure", lang, {d.id, fixed("%.2f", d.confidence)});
            const auto set = bySet.find(setOf[i]);
            if (why.empty() && set != bySet.end() && set->second.size() >= 3 && c.grades[i] >= 0) {
                const double usual = median(set->second);
                if (std::fabs(c.grades[i] - usual) > c.max / 5.0)
                    why = message("report.look-grade", lang,
                                  {gradeText(c.grades[i]), gradeText(usual)});
            }
        }
        if (!why.empty())
            out.push_back({i, why});
    }
    return out;
}

void glance(std::ostringstream& h, const std::vector<BatchEntry>& entries, const ClassReport& c) {
    std::map<std::string, int> counts;
    for (const BatchEntry& b : entries)
        ++counts[reportCategory(b)];
    h << "<div class=\"glance\">\n<div id=\"counts\"><b>"
      << say(c, "report.submissions", {std::to_string(entries.size())}) << "</b><br>";
    for (const char* k : CATEGORIES)
        if (counts[k] > 0 || std::string(k) != "inconclusive")
            h << "<span class=\"count v-" << k << "\" data-category=\"" << k << "\"><b>"
              << counts[k] << "</b>" << categoryLabel(k, c.language) << "</span>";
    h << "</div>\n";

    // Ten bins over [0, max] (max in the last) and one for no grade.
    int bins[10] = {}, none = 0, most = 1;
    for (double g : c.grades) {
        if (g < 0.0) {
            ++none;
            continue;
        }
        const int at = c.max > 0.0 ? std::clamp(int(std::floor(g / c.max * 10.0)), 0, 9) : 0;
        most = std::max(most, ++bins[at]);
    }
    most = std::max(most, none);
    h << "<div><b>" << say(c, "report.grades") << "</b> ("
      << say(c, "report.out-of", {fixed("%g", c.max)}) << ")<div class=\"hist\" id=\"hist\">";
    for (int i = 0; i < 10; ++i) {
        const std::string range =
            fixed("%g", c.max * i / 10.0) + "-" + fixed("%g", c.max * (i + 1) / 10.0);
        h << "<div data-range=\"" << range << "\" data-count=\"" << bins[i] << "\" title=\""
          << say(c, "report.bin-title",
                 {std::to_string(bins[i]), "[" + range + (i == 9 ? "]" : ")")})
          << "\">" << (bins[i] ? std::to_string(bins[i]) : "")
          << "<i style=\"height:" << 70 * bins[i] / most << "px\"></i>"
          << fixed("%g", c.max * i / 10.0) << "</div>";
    }
    h << "<div class=\"none\" data-range=\"none\" data-count=\"" << none << "\" title=\""
      << say(c, "report.bin-none-title", {std::to_string(none)}) << "\">"
      << (none ? std::to_string(none) : "") << "<i style=\"height:" << 70 * none / most
      << "px\"></i>" << say(c, "report.no-grade-bin") << "</div></div></div>\n";

    // The mistakes, by how many students made each.
    std::map<std::string, int> made;
    for (const BatchEntry& b : entries) {
        std::set<std::string> ids;
        for (const Diagnosis* d : mistakesOf(b))
            ids.insert(d->id);
        for (const std::string& id : ids)
            ++made[id];
    }
    std::vector<std::pair<int, std::string>> byCount;
    for (const auto& m : made)
        byCount.push_back({-m.second, m.first});
    std::sort(byCount.begin(), byCount.end());
    h << "<div><b>" << say(c, "report.frequent") << "</b> (" << say(c, "report.frequent-hint")
      << ")<ol class=\"mist\" id=\"mistakes\">";
    for (std::size_t i = 0; i < byCount.size() && i < 8; ++i)
        h << "<li><a href=\"#students\" data-mistake=\"" << htmlText(byCount[i].second) << "\">"
          << htmlText(byCount[i].second) << "</a>: " << -byCount[i].first << "</li>";
    if (byCount.empty())
        h << "<li>" << say(c, "report.none") << "</li>";
    h << "</ol></div>\n";

    const auto first = lookFirst(entries, c);
    h << "<div><b>" << say(c, "report.look-first") << "</b><ul class=\"mist\" id=\"first\">";
    for (const auto& [i, why] : first)
        h << "<li><a href=\"" << href(studentPagePath(entries[i])) << "\">"
          << htmlText(entries[i].fullName.empty() ? entries[i].student : entries[i].fullName)
          << "</a>: " << htmlText(why) << "</li>";
    if (first.empty())
        h << "<li>" << say(c, "report.none") << "</li>";
    h << "</ul></div>\n</div>\n";
}

void tableRow(std::ostringstream& h, const BatchEntry& b, double grade, const ClassReport& c) {
    const fs::path& outDir = c.outDir;
    const std::string cat = reportCategory(b);
    h << "<tr data-category=\"" << cat << "\"><td><a href=\"" << href(studentPagePath(b)) << "\">"
      << htmlText(b.fullName.empty() ? b.student : b.fullName) << "</a>";
    if (!b.participant.empty())
        h << " <small>" << htmlText(b.participant) << "</small>";
    h << "</td><td class=\"num\" data-v=\"" << gradeText(grade) << "\">" << gradeText(grade)
      << "</td><td class=\"v-" << cat << "\">" << categoryLabel(cat, c.language)
      << "</td><td class=\"stage\">" << htmlText(b.error.empty() ? stageOf(b.report) : "")
      << "</td><td>";
    if (!b.error.empty()) {
        const std::string r = localisedReason(b.error, c.language);
        const std::string e = r.size() > 160 ? r.substr(0, 157) + "..." : r;
        h << htmlText(e);
    } else if (!b.report.compiled) {
        h << "<span class=\"m\">" << say(c, "report.compile-error") << " <code>"
          << htmlText(firstError(b.report.compileError)) << "</code></span>";
    } else {
        for (const Diagnosis* d : mistakesOf(b)) {
            const std::string at = diagnosisPlace(*d, b.report);
            h << "<span class=\"m\" title=\"" << htmlText(sentenceOf(*d, c.language)) << "\">"
              << htmlText(d->id);
            if (!at.empty())
                h << " <code>" << htmlText(at) << "</code>";
            h << "</span>";
        }
    }
    h << "</td><td class=\"probes\">";
    for (const ProbeResult& p : b.report.probes)
        if (!p.studentImage.empty())
            h << "<img class=\"t " << (p.status == ProbeStatus::Pass ? "pass" : "fail")
              << "\" loading=\"lazy\" src=\"" << href(relativeTo(p.studentImage, outDir))
              << "\" alt=\"" << htmlText(p.probe) << "\" title=\""
              << htmlText(p.probe + ": " + toString(p.status)) << "\">";
    h << "</td><td class=\"num\" data-v=\"" << fixed("%.2f", b.seconds) << "\">"
      << fixed("%.1f s", b.seconds) << "</td></tr>\n";
}

} // namespace

std::string reportCategory(const BatchEntry& b) {
    return b.noPair ? "no-pair" : std::string(verdict(b));
}

std::string studentPagePath(const BatchEntry& b) {
    return "students/" + b.folder + "/index.html";
}

std::string classReportHtml(const std::vector<BatchEntry>& entries, const ClassReport& c) {
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"" << languageCode(c.language)
      << "\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width\"><title>llum check: "
      << htmlText(c.input.filename().string()) << "</title><style>" << STYLE
      << "</style></head><body>\n<h1>llum check</h1>\n<p class=\"dim\">"
      << htmlText(c.input.string()) << ". " << say(c, "grading.grades", {c.grading}) << "</p>\n";
    glance(h, entries, c);
    if (!c.classNotes.empty()) {
        h << "<p>" << say(c, "report.left-out");
        for (const std::string& n : c.classNotes)
            h << "<br>" << htmlText(n);
        h << "</p>\n";
    }
    h << "<h2>" << say(c, "report.students")
      << "</h2>\n<div class=\"tools\"><input type=\"search\" id=\"filter\" placeholder=\""
      << say(c, "report.filter") << "\" aria-label=\"filter\">";
    for (const char* k : CATEGORIES)
        h << "<label><input type=\"checkbox\" name=\"category\" value=\"" << k << "\" checked> "
          << categoryLabel(k, c.language) << "</label>";
    h << "<span id=\"shown\" class=\"dim\" data-template=\"" << say(c, "report.shown")
      << "\"></span></div>\n<table id=\"students\"><thead><tr>";
    for (const std::string column :
         {"student", "grade", "verdict", "stage", "mistakes", "probes", "time"})
        h << "<th data-type=\"" << (column == "grade" || column == "time" ? "number" : "text")
          << "\">" << say(c, ("column." + column).c_str()) << "</th>";
    h << "</tr></thead><tbody>\n";
    for (std::size_t i = 0; i < entries.size(); ++i)
        tableRow(h, entries[i], c.grades[i], c);
    h << "</tbody></table>\n" << c.similarHtml << "<script>" << SCRIPT << "</script>\n";
    h << "</body></html>\n";
    return h.str();
}

namespace {

void sourceBlock(std::ostringstream& h, const std::string& name, const std::string& title,
                 const std::string& text, const std::map<int, std::string>& marks) {
    if (text.empty())
        return;
    h << "<h3>" << htmlText(title) << "</h3><pre class=\"src\">";
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        const auto m = marks.find(n);
        h << "<span id=\"" << htmlText(name) << "-" << n << "\""
          << (m != marks.end() ? " class=\"hit\" title=\"" + htmlText(m->second) + "\"" : "")
          << "><span class=\"n\">" << n << "</span>" << htmlText(line) << "</span>";
    }
    h << "</pre>\n";
}

// The probe's trace file (the worker's, beside its images) as the page shows it; empty
// without one.
std::string traceOf(const ProbeResult& p, const std::string& vertexSource,
                    const std::string& fragmentSource, Language language) {
    const std::string path = tracePath(p);
    if (path.empty())
        return "";
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return "";
    std::ostringstream text;
    text << in.rdbuf();
    return traceHtml(text.str(), vertexSource, fragmentSource, language);
}

} // namespace

std::string studentPageHtml(const BatchEntry& b, const ClassReport& c, double grade,
                            const std::string& vertexSource, const std::string& fragmentSource) {
    const fs::path here = c.outDir / "students" / b.folder;
    const std::string name = b.fullName.empty() ? b.student : b.fullName;
    const std::string cat = reportCategory(b);
    const CheckReport& r = b.report;
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"" << languageCode(c.language)
      << "\"><head><meta charset=\"utf-8\"><title>" << htmlText(name)
      << ": llum check</title><style>" << STYLE
      << "</style></head><body>\n<p><a id=\"back\" href=\"../../report.html\">&larr; "
      << say(c, "page.back") << "</a></p>\n<h1>" << htmlText(name) << "</h1>\n<p>";
    if (!b.participant.empty())
        h << say(c, "page.participant", {b.participant}) << " &middot; ";
    h << "<b class=\"v-" << cat << "\" id=\"verdict\">" << categoryLabel(cat, c.language) << "</b>";
    if (grade >= 0.0)
        h << " &middot; " << say(c, "column.grade") << " <b id=\"grade\">" << gradeText(grade)
          << "</b> / " << fixed("%g", c.max);
    else
        h << " &middot; <span id=\"grade\">" << say(c, "page.no-grade") << "</span> ("
          << say(c, "page.by-hand") << ")";
    if (const std::string s = stageOf(r); b.error.empty() && !s.empty())
        h << " &middot; " << htmlText(s);
    h << " &middot; " << fixed("%.1f s", b.seconds) << "</p>\n";
    if (b.error.empty())
        h << "<p class=\"dim\">" << htmlText(r.vertexFile) << " + " << htmlText(r.fragmentFile)
          << "</p>\n";
    if (!b.pair.empty())
        h << "<p class=\"dim\"" << english(c) << ">" << htmlText(b.pair) << "</p>\n";
    if (!b.error.empty())
        h << "<p id=\"error\">" << htmlText(localisedReason(b.error, c.language)) << "</p>\n";
    else if (!r.compiled)
        h << "<h2>" << say(c, "page.compile-error") << "</h2><pre id=\"compile\">"
          << htmlText(r.compileError) << "</pre>\n";

    std::map<int, std::string> vertexMarks, fragmentMarks;
    const std::vector<const Diagnosis*> mistakes = mistakesOf(b);
    if (b.error.empty() && r.compiled) {
        h << "<h2>" << say(c, "page.mistakes") << "</h2>\n<ul id=\"mistakes\">";
        for (const Diagnosis* d : mistakes) {
            const std::string at = diagnosisPlace(*d, r);
            h << "<li><b>" << htmlText(d->id) << "</b>";
            if (!at.empty()) {
                const std::string file = d->file == "vertex" ? "vertex" : "fragment";
                h << " <a href=\"#" << file << "-" << d->line << "\"><code>" << htmlText(at)
                  << "</code></a>";
                (d->file == "vertex" ? vertexMarks : fragmentMarks)[d->line] = d->id;
            }
            h << " <small>(" << fixed("%.2f", d->confidence)
              << ")</small>: " << htmlText(sentenceOf(*d, c.language));
            if (c.language != Language::English && !d->text.empty())
                h << " <details lang=\"en\"><summary>" << say(c, "page.details") << "</summary>"
                  << htmlText(d->text) << "</details>";
            h << "</li>";
        }
        if (mistakes.empty())
            h << "<li>" << say(c, "report.none") << "</li>";
        h << "</ul>\n";
        if (!r.nearestVariant.empty())
            h << "<p class=\"dim\">" << say(c, "page.nearest", {r.nearestVariant}) << "</p>\n";
        if (c.language != Language::English && !r.notes.empty()) {
            h << "<details class=\"dim\" lang=\"en\"><summary>" << say(c, "page.details")
              << "</summary>";
            for (const std::string& n : r.notes)
                h << "<p>note: " << htmlText(n) << "</p>";
            h << "</details>\n";
        } else {
            for (const std::string& n : r.notes)
                h << "<p class=\"dim\">note: " << htmlText(n) << "</p>\n";
        }
    }

    if (!r.probes.empty()) {
        h << "<h2>" << say(c, "page.probes") << "</h2>\n<p class=\"dim\">"
          << say(c, "page.probes-hint") << "</p>\n<div class=\"cards\">";
        std::string notRun, notRunNames, traces;
        for (const ProbeResult& p : r.probes) {
            if (p.status == ProbeStatus::Skipped) {
                notRunNames += (notRunNames.empty() ? "" : ", ") + p.probe;
                notRun += (notRun.empty() ? "" : "; ") + p.probe +
                          (p.reason.empty() ? "" : " (" + p.reason + ")");
                continue;
            }
            h << "<section class=\"probe\" id=\"probe-" << htmlText(p.probe) << "\"><h3>"
              << htmlText(p.probe) << ": <span class=\"v-"
              << (p.status == ProbeStatus::Pass ? "pass" : "fail") << "\">"
              << say(c, statusId(p.status).c_str()) << "</span></h3><div class=\"dim\">"
              << htmlText(hasMessage("purpose." + p.probe)
                              ? message("purpose." + p.probe, c.language)
                              : p.purpose);
            if (p.status == ProbeStatus::Pass || p.status == ProbeStatus::Fail)
                h << "; "
                  << say(c, "page.probe-numbers",
                         {fixed("%.2f", p.meanDiff), std::to_string(p.maxDiff),
                          fixed("%.1f%%", 100.0 * p.fractionOver)});
            if (!p.reason.empty())
                h << "; <span" << english(c) << ">" << htmlText(p.reason) << "</span>";
            h << "</div>";
            const std::pair<const std::string*, std::string> images[] = {
                {&p.studentImage, say(c, "page.student")},
                {&p.referenceImage, say(c, "page.reference")},
                {&p.diffImage, say(c, "page.difference")}};
            for (const auto& image : images)
                if (!image.first->empty())
                    h << "<figure><img loading=\"lazy\" src=\""
                      << href(relativeTo(*image.first, here)) << "\" alt=\"" << htmlText(p.probe)
                      << " " << image.second << "\"><figcaption>" << image.second
                      << "</figcaption></figure>";
            if (std::string t = traceOf(p, vertexSource, fragmentSource, c.language); !t.empty()) {
                h << "<p class=\"tr\"><a href=\"#trace-" << htmlText(p.probe) << "\">"
                  << say(c, "trace.link") << "</a></p>";
                traces += "<section class=\"trace\" id=\"trace-" + htmlText(p.probe) + "\"><h3>" +
                          htmlText(p.probe) + "</h3>\n" + t + "</section>\n";
            }
            h << "</section>\n";
        }
        h << "</div>\n";
        if (!traces.empty())
            h << "<h2>" << say(c, "trace.title") << "</h2>\n<p class=\"dim\">"
              << say(c, "trace.hint") << "</p>\n"
              << traces;
        // The reasons are llum's English: under another language, the names, and the
        // reasons marked English beside them.
        if (!notRun.empty() && c.language == Language::English)
            h << "<p class=\"dim\">" << say(c, "page.not-run", {notRun}) << "</p>\n";
        else if (!notRun.empty())
            h << "<p class=\"dim\">" << say(c, "page.not-run", {notRunNames})
              << "</p>\n<details class=\"dim\" lang=\"en\"><summary>" << say(c, "page.details")
              << "</summary>" << htmlText(notRun) << "</details>\n";
    }
    if (!vertexSource.empty() || !fragmentSource.empty()) {
        h << "<h2>" << say(c, "page.shaders") << "</h2>\n";
        sourceBlock(h, "vertex", r.vertexFile, vertexSource, vertexMarks);
        sourceBlock(h, "fragment", r.fragmentFile, fragmentSource, fragmentMarks);
    }
    h << "<p class=\"dim\">" << say(c, "grading.grades", {c.grading}) << "</p>\n</body></html>\n";
    return h.str();
}

} // namespace llum::check
