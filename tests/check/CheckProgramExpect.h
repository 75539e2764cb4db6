#pragma once

// The expectation of a pair of tests/data/check-program: its stage, its verdict, and each
// mistake the program's reading names, at its file and line (found by a text on that line),
// at confidence 0.9 or more and in the report's diagnoses with its line in its text.
#include "llum/check/Check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace llum::check::test {

inline std::filesystem::path dir(const std::string& name) {
    return std::filesystem::path(LLUM_TEST_DATA_DIR) / "check-program" / name;
}

// The 1-based line of the first line of `file` containing `text`.
inline int lineOf(const std::filesystem::path& file, const std::string& text) {
    std::ifstream in(file);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
        if (l.find(text) != std::string::npos)
            return n;
    ADD_FAILURE() << text << " not in " << file;
    return -1;
}

struct Expected {
    std::string id, file, marker; ///< the mistake, "vertex"/"fragment", a text on its line
};

inline void expectProgram(const std::string& name, const std::string& stage,
                          const std::vector<Expected>& mistakes,
                          const CheckOptions& options = CheckOptions{}) {
    SCOPED_TRACE(name);
    const CheckReport r =
        checkShaders(dir(name) / "student.vert", dir(name) / "student.frag", options);
    ASSERT_TRUE(r.compiled) << r.compileError;
    EXPECT_TRUE(r.program.read) << (r.program.notes.empty() ? "" : r.program.notes[0]);
    EXPECT_EQ(r.program.stage, stage);
    EXPECT_EQ(std::string(verdict(r)), mistakes.empty() ? "pass" : "fail") << formatText(r);
    std::vector<std::string> named;
    for (const Diagnosis& d : r.program.diagnoses)
        named.push_back(d.id + "@" + d.file + ":" + std::to_string(d.line));
    std::vector<std::string> want;
    for (const Expected& e : mistakes)
        want.push_back(
            e.id + "@" + e.file + ":" +
            std::to_string(lineOf(
                dir(name) / (e.file == "vertex" ? "student.vert" : "student.frag"), e.marker)));
    std::sort(named.begin(), named.end());
    std::sort(want.begin(), want.end());
    EXPECT_EQ(named, want) << formatText(r);
    for (const Diagnosis& d : r.program.diagnoses) {
        EXPECT_GE(d.confidence, 0.9) << d.id;
        // Each is in the report's diagnoses, its line in its text.
        EXPECT_TRUE(std::any_of(r.diagnoses.begin(), r.diagnoses.end(), [&](const Diagnosis& x) {
            return x.id == d.id && x.line == d.line &&
                   x.text.find(":" + std::to_string(d.line) + ": ") != std::string::npos;
        })) << d.id;
    }
}

} // namespace llum::check::test
