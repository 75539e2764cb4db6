// What a long command says while it works (io::Progress: one line on stderr, rewritten in
// place) and the bound on work that cannot be interrupted (io::Watchdog: a message, exit 1).
#include "llum/io/Progress.h"
#include "llum/io/Watchdog.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

using namespace llum;

namespace {

// What `write` printed through a Progress on a file.
template <class F> std::string printed(bool on, F write) {
    std::FILE* f = std::tmpfile();
    {
        io::Progress p(f, on);
        write(p);
    } // the destructor clears the line
    std::string out(std::size_t(std::ftell(f)), '\0');
    std::rewind(f);
    out.resize(std::fread(out.data(), 1, out.size(), f));
    std::fclose(f);
    return out;
}

} // namespace

TEST(IoProgress, AStageRewritesTheLineAndAShorterOneBlanksTheRest) {
    const std::string out = printed(true, [](io::Progress& p) {
        p.stage("loading a.obj"); // "llum: loading a.obj..." is 22 characters
        p.stage("drawing");       // 16: 6 blanks, back, the line again
    });
    EXPECT_EQ(out, "\rllum: loading a.obj..."
                   "\rllum: drawing...      \rllum: drawing..."
                   "\r                \r");
}

TEST(IoProgress, ACountIsShownUnderItsStageAndTheLastAlways) {
    const std::string out = printed(true, [](io::Progress& p) {
        p.stage("timing");
        p.count("frame", 1, 3); // shown: the first
        p.count("frame", 2, 3); // within 100 ms of it: left out (unless the machine stalls)
        p.count("frame", 3, 3); // the last: shown
    });
    EXPECT_NE(out.find("\rllum: timing: frame 1/3"), std::string::npos) << out;
    EXPECT_NE(out.find("\rllum: timing: frame 3/3"), std::string::npos) << out;
}

TEST(IoProgress, OffItPrintsNothing) {
    EXPECT_EQ(printed(false,
                      [](io::Progress& p) {
                          p.stage("loading");
                          p.count("frame", 1, 2);
                          p.clear();
                      }),
              "");
}

TEST(IoWatchdog, TheBoundPassingSaysWhatTookTooLongAndExits1) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            const io::Watchdog bound(1.0, "drawing your shaders");
            std::this_thread::sleep_for(std::chrono::seconds(60)); // the work that never ends
            std::exit(0);
        },
        testing::ExitedWithCode(1),
        "^llum: error: drawing your shaders took longer than 1 s \\(--budget; an endless loop in "
        "the shader\\?\\); stopped\n$");
}

TEST(IoWatchdog, WorkThatEndsInTimeLiftsTheBound) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            { const io::Watchdog bound(0.5, "quick work"); }
            std::this_thread::sleep_for(std::chrono::seconds(2)); // past the bound, lifted
            { const io::Watchdog none(0.0, "unbounded work"); }   // 0: no bound at all
            std::exit(7);
        },
        testing::ExitedWithCode(7), "");
    EXPECT_EQ(io::Watchdog::message(2.6, "the trace"),
              "the trace took longer than 3 s (--budget; an endless loop in the shader?); stopped");
}
