#pragma once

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

} // namespace llum::test
