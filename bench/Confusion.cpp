// The confusion matrix of `llum check` over the labelled pairs of tests/data (labels.json: each
// pair's verdict and mistakes as its test expects them): each pair checked as `llum check VS
// FS` does (with `--exercise exercise.json` where the pair's folder has one), its ids (besides the
// stage, confidence >= 0.5) against the expected ones, written as docs/check-confusion.md. Exit 1
// when a pair's verdict or ids differ from its labels.
//   llum_confusion [OUT.md]
#include "llum/check/Check.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string DATA = LLUM_TEST_DATA_DIR;
const char* const NONE = "(none)";

std::string joined(const std::set<std::string>& s) {
    std::string out;
    for (const std::string& x : s)
        out += (out.empty() ? "" : ", ") + ("`" + x + "`");
    return out.empty() ? "—" : out;
}

} // namespace

int main(int argc, char** argv) {
    const std::string outPath = argc > 1 ? argv[1] : DATA + "/../../docs/check-confusion.md";
    std::ifstream in(DATA + "/labels.json");
    const nlohmann::json labels = nlohmann::json::parse(in);
    struct Row {
        std::string pair, verdict, expectedVerdict;
        std::set<std::string> expected, predicted;
        double seconds = 0.0;
    };
    std::vector<Row> rows;
    std::map<std::string, std::map<std::string, int>> matrix; // expected -> predicted -> n
    std::set<std::string> columns;
    // Each diagnosis besides the stage, by its confidence (to 2 decimals): right (an expected
    // id) or not.
    std::map<std::string, std::pair<int, int>> byConfidence;
    std::vector<std::string> wrongConfident; // named at 0.9 or more, not expected
    bool allRight = true;
    for (const auto& p : labels.at("pairs")) {
        Row r;
        r.pair = p.at("pair").get<std::string>();
        r.expectedVerdict = p.at("verdict").get<std::string>();
        for (const auto& id : p.at("ids"))
            r.expected.insert(id.get<std::string>());
        const std::string dir = DATA + "/" + r.pair;
        // A pair with an exercise.json is checked against that exercise (--exercise).
        llum::check::CheckOptions options;
        if (std::ifstream(dir + "/exercise.json"))
            options.exercise = llum::check::readExerciseFile(dir + "/exercise.json");
        const auto start = std::chrono::steady_clock::now();
        const llum::check::CheckReport report =
            llum::check::checkShaders(dir + "/student.vert", dir + "/student.frag", options);
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        r.verdict = llum::check::verdict(report);
        for (const llum::check::Diagnosis& d : report.diagnoses) {
            if (d.id == "per-vertex" || d.id == "per-fragment" || d.id == "stage-unknown")
                continue;
            if (d.confidence >= 0.5)
                r.predicted.insert(d.id);
            char c[16];
            std::snprintf(c, sizeof c, "%.2f", d.confidence);
            const bool expected = r.expected.count(d.id) > 0;
            ++(expected ? byConfidence[c].first : byConfidence[c].second);
            if (!expected && d.confidence >= 0.9)
                wrongConfident.push_back(r.pair + ": " + d.id);
        }
        for (const std::string& id : r.expected) {
            const std::string got = r.predicted.count(id) ? id : NONE;
            ++matrix[id][got];
            columns.insert(got);
        }
        for (const std::string& id : r.predicted)
            if (!r.expected.count(id)) {
                ++matrix[NONE][id];
                columns.insert(id);
            }
        if (r.expected.empty() && r.predicted.empty()) {
            ++matrix[NONE][NONE];
            columns.insert(NONE);
        }
        const bool right = r.verdict == r.expectedVerdict && r.expected == r.predicted;
        allRight = allRight && right;
        std::fprintf(stderr, "%-40s %-5s %s %.2f s\n", r.pair.c_str(), r.verdict.c_str(),
                     right ? "ok" : "DIFFERS", r.seconds);
        rows.push_back(std::move(r));
    }
    std::ostringstream o;
    const std::time_t now = std::time(nullptr);
    char when[64];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    double load = 0.0;
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf", &load) != 1)
            load = 0.0;
        std::fclose(f);
    }
    o << "# `llum check`: the confusion matrix of its labelled pairs\n\n"
      << "Written by `build/bench/llum_confusion` (bench/Confusion.cpp) from "
         "tests/data/labels.json:\n"
      << "each labelled pair of the tests (a verdict and the mistakes its test expects) checked "
         "as\n"
      << "`llum check VS FS` does (with `--exercise` the pair's exercise.json where its folder\n"
      << "has one); its ids are the diagnoses besides the stage, at confidence 0.5\n"
      << "or more. Run " << when << " on llvmpipe, load average " << load << ".\n\n"
      << "## Each pair\n\n| pair | verdict (expected) | expected ids | llum's ids | s | |\n"
      << "| --- | --- | --- | --- | --- | --- |\n";
    for (const Row& r : rows) {
        char s[32];
        std::snprintf(s, sizeof s, "%.2f", r.seconds);
        const bool right = r.verdict == r.expectedVerdict && r.expected == r.predicted;
        o << "| `" << r.pair << "` | " << r.verdict << " (" << r.expectedVerdict << ") | "
          << joined(r.expected) << " | " << joined(r.predicted) << " | " << s << " | "
          << (right ? "ok" : "**differs**") << " |\n";
    }
    o << "\n## Ids: expected (rows) against named (columns)\n\n"
      << "`(none)` as a row: named where no mistake was expected; as a column: expected and not\n"
      << "named. Off the diagonal is a mistake of llum's.\n\n| expected \\ named |";
    for (const std::string& c : columns)
        o << " `" << c << "` |";
    o << "\n| --- |";
    for (std::size_t i = 0; i < columns.size(); ++i)
        o << " --- |";
    o << "\n";
    for (const auto& [expected, got] : matrix) {
        o << "| `" << expected << "` |";
        for (const std::string& c : columns) {
            const auto it = got.find(c);
            o << " " << (it == got.end() ? std::string() : std::to_string(it->second)) << " |";
        }
        o << "\n";
    }
    o << "\n## Confidence\n\n"
      << "Every diagnosis of the pairs besides the stage, by its confidence: right when its id is\n"
      << "one the pair's labels expect. Under 0.5 a diagnosis is not counted as named above (it\n"
      << "says \"not sure\").\n\n| confidence | right | not expected |\n| --- | --- | --- |\n";
    for (auto c = byConfidence.rbegin(); c != byConfidence.rend(); ++c)
        o << "| " << c->first << " | " << c->second.first << " | " << c->second.second << " |\n";
    o << "\n"
      << (wrongConfident.empty() ? std::string("Every diagnosis at 0.9 or more is right.")
                                 : "Named at 0.9 or more and not expected: " +
                                       [&] {
                                           std::string w;
                                           for (const std::string& x : wrongConfident)
                                               w += (w.empty() ? "" : "; ") + x;
                                           return w;
                                       }() +
                                       ".")
      << "\n\n"
      << (allRight ? "Every pair as its labels say." : "Some pairs differ from their labels.")
      << "\n";
    allRight = allRight && wrongConfident.empty();
    std::ofstream(outPath) << o.str();
    std::cout << o.str();
    return allRight ? 0 : 1;
}
