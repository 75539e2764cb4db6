// io::Subprocess (llum/io/Subprocess.h): posix_spawn, pipes, a deadline, the group killed, how
// the process ended; writeAll. Run on /bin/sh, whose behaviour is POSIX's.
#include "llum/io/Subprocess.h"
#include "llum/io/AtomicFile.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

using namespace llum;
using io::Subprocess;

namespace {

Subprocess::Spec shell(const std::string& script) {
    Subprocess::Spec spec;
    spec.argv = {"/bin/sh", "-c", script};
    spec.out = Subprocess::Stream::Pipe;
    return spec;
}

bool alive(int pid) {
    return ::kill(pid, 0) == 0 || errno != ESRCH;
}

} // namespace

TEST(Subprocess, ReadsAllItWritesAndItsExitStatus) {
    Subprocess p(shell("printf 'one\\ntwo'; exit 3"));
    const std::optional<std::string> out = p.readAll(30.0);
    ASSERT_TRUE(out.has_value());
    EXPECT_EQ(*out, "one\ntwo");
    const io::ExitStatus e = p.wait();
    EXPECT_EQ(e.code, 3);
    EXPECT_EQ(e.signal, 0);
    EXPECT_FALSE(e.killed);
    EXPECT_EQ(e.status(), 3);
}

TEST(Subprocess, ASignalIsToldFromAnExitStatus) {
    Subprocess p(shell("kill -SEGV $$"));
    ASSERT_TRUE(p.readAll(30.0).has_value());
    const io::ExitStatus e = p.wait();
    EXPECT_EQ(e.signal, SIGSEGV);
    EXPECT_EQ(e.code, -1);
    EXPECT_EQ(e.status(), 128 + SIGSEGV);
}

TEST(Subprocess, ADeadlinePassedKillsItAndItsChildren) {
    // The shell starts a child of its own that would outlive it without the group kill.
    Subprocess p(shell("sleep 60 & echo $!; wait"));
    char buf[32] = {};
    // Its child's pid, the first line (read before the deadline).
    std::string line;
    for (int i = 0; i < 3000 && line.find('\n') == std::string::npos; ++i) {
        const ssize_t n = ::read(p.out(), buf, sizeof buf);
        if (n > 0)
            line.append(buf, std::size_t(n));
    }
    const int child = std::stoi(line);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_FALSE(p.readAll(0.5).has_value());
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(took, 10.0);
    ASSERT_TRUE(p.poll().has_value());
    EXPECT_TRUE(p.poll()->killed);
    EXPECT_EQ(p.poll()->signal, SIGKILL);
    // The grandchild was in its group: killed too (a zombie until init reaps it at most).
    bool gone = false;
    for (int i = 0; i < 200 && !gone; ++i) {
        std::ifstream stat("/proc/" + std::to_string(child) + "/stat");
        std::string s;
        std::getline(stat, s);
        gone = !stat || s.find(") Z") != std::string::npos;
        if (!gone)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(gone) << "pid " << child << " outlived its group's kill";
}

TEST(Subprocess, ItsStdinIsAPipeAndClosingItEndsTheReader) {
    Subprocess::Spec spec = shell("cat");
    spec.in = Subprocess::Stream::Pipe;
    Subprocess p(spec);
    EXPECT_EQ(writeAll(p.in(), std::string_view("echoed back")), 0);
    p.closeIn();
    EXPECT_EQ(p.readAll(30.0).value_or("?"), "echoed back");
    EXPECT_EQ(p.wait().code, 0);
}

TEST(Subprocess, FilesTakeStdoutAndStderr) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("llum-subprocess-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    Subprocess::Spec spec = shell("echo out; echo err >&2");
    spec.out = Subprocess::Stream::File;
    spec.outFile = dir / "out.txt";
    spec.errFile = dir / "err.txt";
    Subprocess p(spec);
    EXPECT_EQ(p.out(), -1);
    EXPECT_EQ(p.wait().code, 0);
    EXPECT_EQ(readWholeFile(dir / "out.txt"), "out\n");
    EXPECT_EQ(readWholeFile(dir / "err.txt"), "err\n");
    std::filesystem::remove_all(dir);
}

TEST(Subprocess, AProgramThatCannotStartIsASpawnErrorNamingIt) {
    Subprocess::Spec spec;
    spec.argv = {"/nonexistent/llum-helper"};
    try {
        Subprocess p(spec);
        FAIL() << "started";
    } catch (const io::SpawnError& e) {
        EXPECT_EQ(e.error(), ENOENT);
        EXPECT_NE(std::string(e.what()).find("cannot run /nonexistent/llum-helper: "),
                  std::string::npos)
            << e.what();
    }
}

TEST(Subprocess, KilledWhenItGoesWhileItRuns) {
    int pid = -1;
    {
        Subprocess p(shell("sleep 60"));
        pid = p.pid();
        EXPECT_FALSE(p.poll().has_value());
    }
    EXPECT_FALSE(alive(pid)); // reaped by the destructor, not a zombie of this test
}

TEST(Subprocess, HelperProgramTakesTheEnvironmentFirstThenTheBuilt) {
    setenv("LLUM_TEST_HELPER", "/given/path", 1);
    EXPECT_EQ(io::helperProgram("no-such-helper", "LLUM_TEST_HELPER", "/x", "/bin/sh"),
              "/given/path");
    unsetenv("LLUM_TEST_HELPER");
    // Not beside this test nor installed at /x: the built one, when it is there.
    EXPECT_EQ(io::helperProgram("no-such-helper", "LLUM_TEST_HELPER", "/x", "/bin/sh"), "/bin/sh");
    EXPECT_EQ(io::helperProgram("no-such-helper", "LLUM_TEST_HELPER", "/x", "/nonexistent"), "");
}

TEST(WriteAll, WritesEverythingThroughAPipeAndSaysWhenTheReaderHasGone) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const std::string big(1 << 20, 'x'); // more than a pipe holds: short writes
    std::string got;
    std::thread reader([&] {
        char buf[4096];
        for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
            got.append(buf, std::size_t(n));
    });
    EXPECT_EQ(writeAll(fds[1], big), 0);
    ::close(fds[1]);
    reader.join();
    ::close(fds[0]);
    EXPECT_EQ(got, big);
    ASSERT_EQ(::pipe(fds), 0);
    ::close(fds[0]);
    ::signal(SIGPIPE, SIG_IGN);
    EXPECT_EQ(writeAll(fds[1], std::string_view("x")), EPIPE);
    ::close(fds[1]);
}
