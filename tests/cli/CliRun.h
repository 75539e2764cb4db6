#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace llum::test {

struct RunResult {
    int status = -1;
    std::string out, err;
};

/// Runs the built `llum` binary with `args` (no shell), capturing stdout and stderr; `env`
/// entries ("NAME=value") are added to the environment.
RunResult runLlum(const std::vector<std::string>& args, const std::vector<std::string>& env = {});

/// A fresh, empty folder for one test under the build's test-output folder.
std::filesystem::path freshDir(const std::string& name);

void writeText(const std::filesystem::path& path, const std::string& text);
std::string readText(const std::filesystem::path& path);

/// A small valid scene: a quad under one light, 32x32.
inline constexpr const char* VALID_SCENE = R"({
  "camera": { "eye": [0, 0, 3], "target": [0, 0, 0] },
  "lights": [ { "position": [0, 0, 1] } ],
  "objects": [ { "primitive": "quad" } ],
  "image": { "width": 32, "height": 32 }
})";

/// SPEC §4: one error line on stderr starting with "llum: error: ", exit `status`, and every
/// one of `parts` in the line.
inline void expectError(const RunResult& r, int status, const std::vector<std::string>& parts) {
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_EQ(r.err.rfind("llum: error: ", 0), 0u) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
    for (const std::string& p : parts)
        EXPECT_NE(r.err.find(p), std::string::npos) << "'" << p << "' not in: " << r.err;
}

} // namespace llum::test
