#pragma once

// Helpers of the llum check tests: run a pair of tests/data/check/, look at its report.
#include "llum/check/Check.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace llum::check::test {

inline std::filesystem::path caseDir(const std::string& name) {
    return std::filesystem::path(LLUM_TEST_DATA_DIR) / "check" / name;
}

inline CheckReport checkCase(const std::string& name, CheckOptions options = {}) {
    options.outDir = std::filesystem::path(LLUM_TEST_OUT_DIR) / "check" / name;
    return checkShaders(caseDir(name) / "student.vert", caseDir(name) / "student.frag", options);
}

inline std::vector<std::string> ids(const CheckReport& r) {
    std::vector<std::string> out;
    for (const Diagnosis& d : r.diagnoses)
        out.push_back(d.id);
    return out;
}

inline const Diagnosis* diagnosis(const CheckReport& r, const std::string& id) {
    for (const Diagnosis& d : r.diagnoses)
        if (d.id == id)
            return &d;
    return nullptr;
}

inline const ProbeResult& probe(const CheckReport& r, const std::string& id) {
    for (const ProbeResult& p : r.probes)
        if (p.probe == id)
            return p;
    throw std::runtime_error("no probe " + id);
}

} // namespace llum::check::test
