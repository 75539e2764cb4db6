#pragma once

// Data from Debian packages (glmark2-data's models, assimp-testmodels): a user without the
// package gets a skip that names it; where LLUM_REQUIRE_TEST_DATA=1 (CI: .ci/run sets it)
// the test fails instead, so that CI cannot pass without running it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace llum::test {

/// LLUM_REQUIRE_TEST_DATA is set (and not 0): missing data fails the test.
inline bool testDataRequired() {
    const char* v = std::getenv("LLUM_REQUIRE_TEST_DATA");
    return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
}

/// Whether `path` exists; where it does not and the data is required, a failure that names
/// the file and `package` is added to the test (which goes on without that part).
inline bool haveTestData(const std::filesystem::path& path, const char* package) {
    if (std::filesystem::exists(path))
        return true;
    if (testDataRequired())
        ADD_FAILURE() << path.string() << " is missing (Debian package " << package
                      << "; LLUM_REQUIRE_TEST_DATA is set)";
    return false;
}

} // namespace llum::test

/// In a test's body: skips it when `path` is missing (fails it under LLUM_REQUIRE_TEST_DATA).
#define LLUM_REQUIRE_TEST_DATA(path, package)                                                      \
    do {                                                                                           \
        if (!std::filesystem::exists(path)) {                                                      \
            if (::llum::test::testDataRequired())                                                  \
                FAIL() << (path) << " is missing (Debian package " << (package)                    \
                       << "; LLUM_REQUIRE_TEST_DATA is set)";                                      \
            GTEST_SKIP() << (path) << " is missing (Debian package " << (package) << ")";          \
        }                                                                                          \
    } while (false)
