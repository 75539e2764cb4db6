// Batch mode for teachers: one submission per subfolder, report.csv and report.html.
#include "BatchHtml.h"
#include "CheckInternal.h"
#include "CheckWorker.h"
#include "MoodleWorksheet.h"
#include "Similarity.h"
#include "Submissions.h"

#include "llum/check/StudentProgram.h"
#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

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

// The driver's log for a pair that does not compile: each stage's header and its first error
// lines, without the numbered source, on one line.
std::string compileSummary(const std::string& error) {
    std::istringstream in(error);
    std::string line, log;
    for (int n = 0; n < 6 && std::getline(in, line) && line.rfind("---", 0) != 0; ++n)
        if (line.find_first_not_of(" \t") != std::string::npos)
            log += (log.empty() ? "" : " ") + line.substr(0, 500);
    return log;
}

// The folder name's bytes, for matching it whatever they are: printable ASCII as it is,
// backslash and every other byte as \xNN.
std::string nameBytes(const std::string& s) {
    std::string o;
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c >= 0x20 && c < 0x7F && c != '\\') {
            o += ch;
        } else {
            char b[8];
            std::snprintf(b, sizeof b, "\\x%02x", c);
            o += b;
        }
    }
    return o;
}

// The feedback in Catalan or Spanish: the catalogue's words and each mistake's sentence (its
// own detailed text, English, where the catalogue has none); ids as they are.
std::string translatedFeedback(const BatchEntry& b, const std::string& grading, Language lang) {
    std::string f = "llum check: " + message("verdict." + reportCategory(b), lang);
    const std::string by = "; " + message("feedback.graded-by", lang, {grading});
    if (!b.error.empty())
        return f + ": " + localisedReason(b.error, lang) + by;
    if (!b.report.compiled)
        return f + ": " + message("mistake.compile-error", lang) + ": " +
               compileSummary(b.report.compileError) + by;
    for (const Diagnosis& d : b.report.diagnoses) {
        if (d.id == "per-vertex" || d.id == "per-fragment" || d.id == "stage-unknown")
            continue;
        f += "; " + d.id;
        if (const std::string at = diagnosisPlace(d, b.report); !at.empty())
            f += " (" + message("feedback.at", lang, {at}) + ")";
        f += ": " + mistakeSentence(d.id, lang, d.text);
    }
    const std::string failed = failedProbes(b.report);
    if (!failed.empty())
        f += "; " + message("feedback.probes-fail", lang, {failed});
    return f + by;
}

std::string feedback(const BatchEntry& b, const std::string& grading, Language lang) {
    if (lang != Language::English)
        return translatedFeedback(b, grading, lang);
    std::string f = std::string("llum check: ") + verdict(b);
    const std::string by = "; graded by " + grading;
    if (!b.error.empty())
        return f + ": " + b.error + by;
    if (!b.report.compiled)
        return f + ": " + compileSummary(b.report.compileError) + by;
    for (const Diagnosis& d : b.report.diagnoses)
        if (d.id != "per-vertex" && d.id != "per-fragment" && d.id != "stage-unknown")
            f += "; " + d.id + ": " + d.text;
    const std::string failed = failedProbes(b.report);
    if (!failed.empty())
        f += "; probes that fail: " + failed;
    return f + by;
}

// Moodle shows a feedback comment as HTML: the text's < > & as entities, so what a student
// wrote (a `<script>` in a declaration the log quotes) is shown, never run.
std::string moodleText(const std::string& s) {
    std::string o;
    for (char c : printable(s, false))
        o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    return o;
}

std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

const char* fileKind(const fs::file_status& st) {
    switch (st.type()) {
    case fs::file_type::fifo:
        return "a FIFO";
    case fs::file_type::socket:
        return "a socket";
    case fs::file_type::character:
        return "a character device";
    case fs::file_type::block:
        return "a block device";
    case fs::file_type::regular:
        return "a file";
    default:
        return "a special file";
    }
}

std::string linkTarget(const fs::path& p) {
    std::error_code ec;
    const fs::path t = fs::read_symlink(p, ec);
    return ec ? std::string() : " (to " + t.string() + ")";
}

using Found = BatchFound;

// The shaders as checked, kept beside the student's images for their page.
const char* const VERTEX_KEPT = "checked.vert.txt";
const char* const FRAGMENT_KEPT = "checked.frag.txt";

} // namespace

std::vector<BatchFound> walkBatchFolder(const fs::path& dir, bool follow, const fs::path& out) {
    struct stat outStat {};
    const bool outExists = ::stat(out.c_str(), &outStat) == 0;
    std::vector<Found> found, flat;
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec)
        throw IoError("cannot read the folder " + printable(dir.string(), false) + ": " +
                      ec.message());
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
        const fs::path p = it->path();
        Found f{p.filename().string(), p, "", {}};
        std::error_code e;
        const fs::file_status l = fs::symlink_status(p, e);
        if (e) {
            f.error = "cannot read this entry: " + e.message();
            found.push_back(f);
            continue;
        }
        fs::file_status st = l;
        if (fs::is_symlink(l)) {
            if (!follow) {
                f.error = "a symbolic link" + linkTarget(p) +
                          ": not followed (--follow-symlinks to check it)";
                found.push_back(f);
                continue;
            }
            st = fs::status(p, e);
            if (e) {
                f.error =
                    "a symbolic link" + linkTarget(p) + " that cannot be followed: " + e.message();
                found.push_back(f);
                continue;
            }
        }
        struct stat s {};
        if (outExists && ::stat(p.c_str(), &s) == 0 && s.st_dev == outStat.st_dev &&
            s.st_ino == outStat.st_ino)
            continue; // the output folder itself (an --out inside the batch folder)
        if (fs::is_directory(st)) {
            found.push_back(f);
        } else if (fs::is_regular_file(st)) {
            // Moodle's flat download: `<name>_<id>_assignsubmission_file_<file>`, one
            // submission per `<name>_<id>`.
            const MoodleName m = parseMoodleName(f.name);
            if (!m.matched || m.rest.empty())
                continue;
            const std::string key = m.name + "_" + m.id;
            auto same = std::find_if(flat.begin(), flat.end(),
                                     [&](const Found& g) { return g.name == key; });
            if (same == flat.end()) {
                flat.push_back({key, dir, "", {}});
                same = flat.end() - 1;
            }
            same->files.push_back({m.rest, p});
        } else {
            f.error = std::string("not a folder: ") + fileKind(st) + ", not a submission";
            found.push_back(f);
        }
    }
    if (ec)
        found.push_back({"(the rest of the folder)",
                         dir,
                         "the folder could not be read to its end: " + ec.message(),
                         {}});
    for (Found& g : flat) {
        std::sort(g.files.begin(), g.files.end());
        if (std::any_of(found.begin(), found.end(),
                        [&](const Found& o) { return o.name == g.name; }))
            g.name += " (files)"; // a folder of that name too: two rows
        found.push_back(std::move(g));
    }
    std::sort(found.begin(), found.end(),
              [](const Found& a, const Found& b) { return a.name < b.name; });
    return found;
}

namespace {

// Makes `p` a folder of llum's own, empty: whatever is there (a symbolic link someone put
// there included: remove_all removes the link, not what it points to) goes first.
void freshFolder(const fs::path& p) {
    std::error_code ec;
    fs::remove_all(p, ec);
    if (ec)
        throw IoError("cannot clear " + printable(p.string(), false) + ": " + ec.message());
    fs::create_directories(p);
}

// A submission's check; never throws but Interrupted.
constexpr const char* OWN_ERROR = "llum's own error, not the student's (please report it): ";

BatchEntry checkUntimed(const Found& sub, const std::string& folder, const CheckOptions& options,
                        const fs::path& outDir, double budgetSeconds,
                        const std::vector<std::string>& skeleton, Fingerprints& prints,
                        CheckWorker& worker, nlohmann::json& reportJson) {
    BatchEntry b;
    b.student = sub.name;
    b.folder = folder;
    b.error = sub.error;
    std::vector<std::pair<std::string, std::string>> shownAs; // scratch path -> shown name
    if (const MoodleName m =
            parseMoodleName(sub.name + (sub.files.empty() ? "" : "_assignsubmission_file"));
        m.matched) {
        b.fullName = m.name;
        b.participant = m.id;
    }
    if (!b.error.empty()) {
        b.noPair = true;
        return b;
    }
    try {
        // Its archives unpack into a folder of llum's own, gone with the check.
        const TempDir scratch("llum-submission");
        std::vector<std::string> notes;
        std::vector<SubmissionFile> files;
        if (sub.files.empty()) {
            files = submissionFiles(sub.path, options.followSymlinks, scratch.path(), notes);
        } else {
            for (const auto& [shown, path] : sub.files)
                files.push_back({shown, path});
            files = expandArchives(std::move(files), scratch.path(), notes);
        }
        const ChosenPair pair = choosePair(files, skeleton);
        b.pair = pair.note;
        for (const std::string& n : notes)
            b.pair += (b.pair.empty() ? "" : "; ") + n;
        if (!pair.error.empty()) {
            b.noPair = true;
            b.error = pair.error; // and what was left out, which may be why
            for (const std::string& n : notes)
                b.error += "; " + n;
            return b;
        }
        shownAs = {{pair.vertex.string(), pair.vertexShown},
                   {pair.fragment.string(), pair.fragmentShown}};
        // A test hook (tests/cli/CliHostileBatchTest.cpp): a fault of llum's own on one
        // submission is that submission's row.
        if (const char* fault = std::getenv("LLUM_CHECK_TEST_FAULT"); fault && sub.name == fault)
            throw std::logic_error("a fault injected by LLUM_CHECK_TEST_FAULT");
        CheckOptions o = options;
        o.outDir = outDir / "students" / folder;
        freshFolder(o.outDir);
        // A pair named the wrong way round is an error row that says so in one line
        // (PairOrder.cpp), as a single check says it, not the driver's log of the wrong stage.
        refuseSwappedPair(pair.vertex, pair.fragment, o.followSymlinks);
        // In a process of its own, under the budget (CheckWorker.h): what it threw, as
        // checkShaders threw it here.
        using Answer = CheckWorker::Answer;
        const Answer a = worker.check(pair.vertex, pair.fragment, o, budgetSeconds);
        if (a.kind == Answer::Io)
            throw IoError(a.message);
        if (a.kind != Answer::Report) {
            b.error = a.kind == Answer::Budget    ? a.message
                      : a.kind == Answer::Unknown ? std::string(OWN_ERROR) + "an unknown exception"
                                                  : OWN_ERROR + a.message;
            return b;
        }
        b.report = readJsonReport(a.report, "the check's process");
        // The row keeps the report as the worker wrote it: readJsonReport reads back what the
        // class's reports need, not all of it (the interface, the values, the reading).
        reportJson = nlohmann::json::parse(a.report);
        // The texts as checkShaders read them (it refused any it could not read).
        const std::string vertexText = readShaderFile(pair.vertex, o.followSymlinks);
        const std::string fragmentText = readShaderFile(pair.fragment, o.followSymlinks);
        prints = fingerprint(vertexText, fragmentText);
        // The texts as checked, for the student's page (the scratch folder goes).
        writeFileAtomically(o.outDir / VERTEX_KEPT, vertexText);
        writeFileAtomically(o.outDir / FRAGMENT_KEPT, fragmentText);
        // The files as the teacher knows them, not the scratch folder's.
        b.report.vertexFile = pair.vertexShown;
        b.report.fragmentFile = pair.fragmentShown;
        reportJson["vertex_shader"] = b.report.vertexFile;
        reportJson["fragment_shader"] = b.report.fragmentFile;
    } catch (const Interrupted&) {
        throw;
    } catch (const BudgetExceeded& e) {
        b.error = e.what();
    } catch (const IoError& e) {
        b.error = e.what();              // the student's files, by the names the teacher knows
        for (const auto& name : shownAs) // every time it is named (a swapped pair: twice)
            for (std::size_t at = 0; (at = b.error.find(name.first, at)) != std::string::npos;
                 at += name.second.size())
                b.error.replace(at, name.first.size(), name.second);
    } catch (const std::exception& e) {
        b.error = OWN_ERROR + std::string(e.what());
    } catch (...) {
        b.error = std::string(OWN_ERROR) + "an unknown exception";
    }
    return b;
}

BatchEntry checkOne(const Found& sub, const std::string& folder, const CheckOptions& options,
                    const fs::path& outDir, double budgetSeconds,
                    const std::vector<std::string>& skeleton, Fingerprints& prints,
                    CheckWorker& worker, nlohmann::json& reportJson) {
    const auto start = std::chrono::steady_clock::now();
    BatchEntry b = checkUntimed(sub, folder, options, outDir, budgetSeconds, skeleton, prints,
                                worker, reportJson);
    b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return b;
}

// A finished row as a file of its own (OUT/rows/NNNNN.json), written atomically: a batch that
// is killed keeps every row it finished.
// `report`: the entry's report as JSON, when it has one (formatJson's otherwise).
nlohmann::json rowJson(const BatchEntry& b, const nlohmann::json& report = nullptr) {
    nlohmann::json j;
    j["student_bytes"] = nameBytes(b.student);
    j["folder"] = b.folder;
    j["error"] = b.error;
    j["full_name"] = b.fullName;
    j["participant"] = b.participant;
    j["pair"] = b.pair;
    j["no_pair"] = b.noPair;
    j["seconds"] = b.seconds;
    j["report"] = report.is_object() ? report : nlohmann::json::parse(formatJson(b.report));
    return j;
}

std::string fromNameBytes(const std::string& s) {
    std::string o;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '\\' && i + 3 < s.size() && s[i + 1] == 'x') {
            o += char(std::stoi(s.substr(i + 2, 2), nullptr, 16));
            i += 3;
        } else {
            o += s[i];
        }
    }
    return o;
}

BatchEntry rowEntry(const nlohmann::json& j) {
    BatchEntry b;
    b.student = fromNameBytes(j.at("student_bytes").get<std::string>());
    b.folder = j.at("folder").get<std::string>();
    b.error = j.at("error").get<std::string>();
    b.fullName = j.value("full_name", std::string());
    b.participant = j.value("participant", std::string());
    b.pair = j.value("pair", std::string());
    b.noPair = j.value("no_pair", false);
    b.seconds = j.value("seconds", 0.0);
    b.report = readJsonReport(j.at("report").dump(), "a row");
    return b;
}

std::string rowName(std::size_t i) {
    char n[32];
    std::snprintf(n, sizeof n, "%06zu.json", i);
    return n;
}

void writeRow(const fs::path& rows, std::size_t i, const BatchEntry& b,
              const nlohmann::json& report) {
    std::string text;
    try {
        text = rowJson(b, report).dump(1, ' ', false, nlohmann::json::error_handler_t::replace);
    } catch (const std::exception& e) {
        BatchEntry failed = b;
        failed.report = CheckReport{};
        failed.error = std::string("llum's own error, not the student's (please report it): ") +
                       "its row could not be written: " + e.what();
        text = rowJson(failed).dump(1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    writeFileAtomically(rows / rowName(i), text + "\n");
}

void writeReports(const fs::path& dir, const std::vector<BatchEntry>& entries,
                  const fs::path& outDir, const BatchOptions& batch, const MoodleWorksheet* sheet,
                  const std::vector<std::string>& classNotes, const Exercise& exercise,
                  const std::vector<SimilarPair>& similar);

} // namespace

const char* verdict(const BatchEntry& b) {
    return b.error.empty() ? verdict(b.report) : "error";
}

double moodleGrade(const BatchEntry& b, double points) {
    Rubric r;
    r.max = points;
    return rubricGrade(b, r);
}

double submissionBudget(double budgetSeconds) {
    if (budgetSeconds > 0)
        return budgetSeconds;
    if (const char* e = std::getenv("LLUM_CHECK_BUDGET"); e && std::atof(e) > 0)
        return std::atof(e);
    return 15.0;
}

std::vector<BatchEntry> checkBatch(const fs::path& input, const CheckOptions& options,
                                   const fs::path& outDir, const BatchOptions& batch) {
    // Moodle's "Download all submissions" zip itself: unpacked into a folder of llum's own,
    // gone with the batch.
    std::optional<TempDir> unpacked;
    std::vector<std::string> classNotes; // what of the download was left out, and why
    fs::path dir = input;
    std::error_code typeError;
    if (fs::is_regular_file(fs::symlink_status(input, typeError)) &&
        isArchiveName(input.filename().string())) {
        unpacked.emplace("llum-class");
        unpackArchive(input, unpacked->path(), classUnpackLimits(), classNotes);
        dir = unpacked->path();
    } else if (!fs::is_directory(dir)) {
        throw IoError("cannot read the folder " + printable(dir.string(), false));
    }
    const std::vector<std::string> skeleton =
        batch.skeleton.empty() ? std::vector<std::string>{} : readSkeleton(batch.skeleton);
    // The worksheet is read first: one that cannot be read costs no batch.
    std::optional<MoodleWorksheet> sheet;
    if (!batch.moodleWorksheet.empty())
        sheet = readMoodleWorksheet(batch.moodleWorksheet,
                                    batch.moodleColumns.empty()
                                        ? WorksheetColumns{}
                                        : parseWorksheetColumns(batch.moodleColumns));
    fs::create_directories(outDir);
    // OUT/students and OUT/rows are emptied by each batch: only in a folder a batch wrote
    // (its .llum-check), never in a folder of the teacher's that happens to have them.
    {
        const fs::path marker = outDir / ".llum-check";
        std::error_code e;
        const bool ours = fs::is_regular_file(fs::symlink_status(marker, e));
        for (const char* sub : {"students", "rows"})
            if (!ours && fs::symlink_status(outDir / sub, e).type() != fs::file_type::not_found)
                throw IoError(printable((outDir / sub).string(), false) +
                              " is there already and --out is not a folder llum check --batch "
                              "wrote (no .llum-check in it): give another --out");
        writeFileAtomically(marker, "llum check --batch writes here; its students/ and rows/ are "
                                    "emptied by each batch\n");
    }
    const std::vector<Found> subs = walkBatchFolder(dir, batch.followSymlinks, outDir);
    // Each student's own folder under OUT/students, by a name that cannot be a report's or
    // another student's; the rows, one file each, under OUT/rows.
    std::set<std::string> taken;
    std::vector<std::string> folders;
    for (const Found& f : subs)
        folders.push_back(safeName(f.name, taken));
    freshFolder(outDir / "students");
    const fs::path rows = outDir / "rows";
    freshFolder(rows);
    CheckOptions checkOptions = options;
    checkOptions.followSymlinks = batch.followSymlinks;
    const double budget = submissionBudget(batch.budgetSeconds);

    // Several submissions at once: each thread checks its submissions in a `llum-student
    // --check` process of its own (CheckWorker.h), which forks the GL children, so the threads
    // share nothing but the index of the next submission and fork nothing.
    std::vector<BatchEntry> entries(subs.size());
    std::vector<char> finished(subs.size(), 0);
    std::vector<Fingerprints> prints(subs.size());
    // LLUM_CHECK_JOBS: the default instead of one per core.
    unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    if (const char* env = std::getenv("LLUM_CHECK_JOBS"); env && std::atoi(env) > 0)
        cores = unsigned(std::atoi(env));
    const std::size_t jobs = std::max<std::size_t>(
        1, std::min<std::size_t>(subs.size(), batch.jobs > 0 ? std::size_t(batch.jobs) : cores));
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        CheckWorker worker; // started at its first submission
        for (std::size_t i; interruptedBy() == 0 && (i = next++) < subs.size();) {
            try {
                nlohmann::json report;
                entries[i] = checkOne(subs[i], folders[i], checkOptions, outDir, budget, skeleton,
                                      prints[i], worker, report);
                writeRow(rows, i, entries[i], report);
                finished[i] = 1;
            } catch (const Interrupted&) {
                return;
            } catch (const std::exception& e) {
                // writeRow: the output folder itself failed; the row is kept in memory
                entries[i].error = std::string("llum's own error, not the student's: ") + e.what();
                finished[i] = 1;
            }
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < jobs; ++t)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();

    // The reports, from the rows as written (a row that cannot be read back: as it was).
    for (std::size_t i = 0; i < subs.size(); ++i) {
        if (!finished[i]) {
            entries[i] = BatchEntry{};
            entries[i].student = subs[i].name;
            entries[i].folder = folders[i];
            entries[i].error = "not checked: the batch was interrupted";
            continue;
        }
        try {
            entries[i] = rowEntry(nlohmann::json::parse(readWholeFile(rows / rowName(i))));
        } catch (const std::exception&) {
        }
    }
    Fingerprints skeletonPrints;
    for (const std::string& text : skeleton) {
        const Fingerprints f = fingerprint(text, "");
        skeletonPrints.prints.insert(skeletonPrints.prints.end(), f.prints.begin(), f.prints.end());
    }
    const std::vector<SimilarPair> similar = similarPairs(prints, skeletonPrints);
    writeReports(input, entries, outDir, batch, sheet ? &*sheet : nullptr, classNotes,
                 options.exercise, similar);
    throwIfInterrupted();
    return entries;
}

namespace {

void writeReports(const fs::path& dir, const std::vector<BatchEntry>& entries,
                  const fs::path& outDir, const BatchOptions& batch, const MoodleWorksheet* sheet,
                  const std::vector<std::string>& classNotes, const Exercise& exercise,
                  const std::vector<SimilarPair>& similar) {
    Rubric rubric = exercise.rubric;
    if (!rubric.maxGiven)
        rubric.max = batch.points;
    const std::string grading = gradingLine(exercise, rubric);
    // The same in the teacher's language, for the feedback and the pages (report.csv keeps
    // gradingLine's English, as its other columns).
    const std::string gradingWords = gradingLine(exercise, rubric, batch.language);
    auto grade = [&](const BatchEntry& b) {
        const double g = rubricGrade(b, rubric);
        return g < 0.0 ? std::string() : number(g);
    };
    std::ostringstream csv;
    csv << "student,verdict,passed,diagnoses,failed_probes,nearest_variant,error,images,"
           "student_bytes,full_name,participant,grade,pair,grading\n";
    for (const BatchEntry& b : entries)
        csv << csvField(b.student) << "," << verdict(b) << ","
            << (b.error.empty() && b.report.passed ? "yes" : "no") << ","
            << csvField(diagnosisList(b.report, "; ")) << "," << csvField(failedProbes(b.report))
            << "," << csvField(b.report.nearestVariant) << ","
            << csvField(b.error.empty() ? compileSummary(b.report.compileError) : b.error) << ","
            << csvField("students/" + b.folder) << "," << csvField(nameBytes(b.student)) << ","
            << csvField(b.fullName) << "," << csvField(b.participant) << "," << grade(b) << ","
            << csvField(b.pair) << "," << csvField(grading) << "\n";
    writeFileAtomically(outDir / "report.csv", csv.str());
    std::string moodle;
    if (!batch.moodle.empty() && sheet) {
        std::map<std::string, WorksheetGrade> grades;
        for (const BatchEntry& b : entries)
            if (!b.participant.empty())
                grades[b.participant] = {grade(b),
                                         moodleText(feedback(b, gradingWords, batch.language))};
        moodle = writeMoodleWorksheet(*sheet, grades);
    } else if (!batch.moodle.empty()) {
        std::ostringstream m;
        m << "Identifier,Grade,Feedback comments\n";
        // Moodle shows feedback as HTML: the student's text goes in as text, not markup.
        for (const BatchEntry& b : entries)
            m << csvField(b.student) << "," << grade(b) << ","
              << csvField(moodleText(feedback(b, gradingWords, batch.language))) << "\n";
        moodle = m.str();
    }

    std::vector<std::string> names;
    for (const BatchEntry& b : entries)
        names.push_back(b.student);
    std::string sim;
    ClassReport page;
    page.input = dir;
    page.outDir = outDir;
    page.grading = gradingWords;
    page.max = rubric.max;
    for (const BatchEntry& b : entries)
        page.grades.push_back(rubricGrade(b, rubric));
    page.classNotes = classNotes;
    page.language = batch.language;
    // The texts as checked (each student's folder, made here for a row without images): for
    // the student's page and the similar pairs' code side by side.
    std::vector<std::pair<std::string, std::string>> sources(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const fs::path folder = outDir / "students" / entries[i].folder;
        fs::create_directories(folder);
        try {
            if (fs::is_regular_file(folder / VERTEX_KEPT))
                sources[i].first = readWholeFile(folder / VERTEX_KEPT);
            if (fs::is_regular_file(folder / FRAGMENT_KEPT))
                sources[i].second = readWholeFile(folder / FRAGMENT_KEPT);
        } catch (const std::exception&) {
        }
    }
    page.similarHtml = similarSection(similar, names, sources, sim, batch.language);
    // Each student's page in their own folder.
    for (std::size_t i = 0; i < entries.size(); ++i)
        writeFileAtomically(
            outDir / "students" / entries[i].folder / "index.html",
            studentPageHtml(entries[i], page, page.grades[i], sources[i].first, sources[i].second));
    writeFileAtomically(outDir / "similar.csv", sim);
    writeFileAtomically(outDir / "report.html", classReportHtml(entries, page));
    // Last: a --moodle path that cannot be written (a folder of that name) costs no report.
    if (!batch.moodle.empty())
        writeFileAtomically(batch.moodle, moodle);
}

} // namespace

} // namespace llum::check
