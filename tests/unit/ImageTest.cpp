#include "llum/core/Image.h"
#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"
#include "llum/io/Png.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>

namespace fs = std::filesystem;
using namespace llum;

namespace {

fs::path scratch() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(LLUM_TEST_OUT_DIR) / "ImageTest" /
                         (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

/// Names in `dir` other than `keep` (a temporary file left behind would show here).
std::vector<std::string> othersIn(const fs::path& dir, const std::set<std::string>& keep) {
    std::vector<std::string> out;
    for (const auto& entry : fs::directory_iterator(dir))
        if (!keep.count(entry.path().filename().string()))
            out.push_back(entry.path().filename().string());
    return out;
}

/// Runs writeFileAtomically and returns the IoError's message ("" if it did not throw).
std::string writeError(const fs::path& path, std::string_view bytes) {
    try {
        writeFileAtomically(path, bytes);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Image, AtAndSetAddressRgbaPixelsRowMajor) {
    Image image(3, 2);
    ASSERT_EQ(image.pixels.size(), 24u);
    image.set(2, 1, {10, 20, 30, 40});
    EXPECT_EQ(image.at(2, 1), glm::u8vec4(10, 20, 30, 40));
    EXPECT_EQ(image.pixels[(1 * 3 + 2) * 4 + 1], 20);
    EXPECT_EQ(image.at(0, 0), glm::u8vec4(0, 0, 0, 0));
}

TEST(Png, WriteReadRoundTripIsPixelExact) {
    std::mt19937 rng(3);
    Image image(37, 19); // odd sizes: no row padding assumptions
    for (auto& byte : image.pixels)
        byte = static_cast<std::uint8_t>(rng());
    image.set(0, 0, {255, 0, 0, 255});
    const fs::path path = scratch() / "round.png";
    writePng(image, path);
    const Image back = readPng(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 19);
    EXPECT_EQ(back.pixels, image.pixels);
    EXPECT_EQ(back.at(0, 0), glm::u8vec4(255, 0, 0, 255)); // row 0 stays the top row
    EXPECT_EQ(readText(path).substr(1, 3), "PNG");
    EXPECT_TRUE(othersIn(path.parent_path(), {"round.png"}).empty());
}

TEST(Png, ReadErrorsNameTheFile) {
    const fs::path dir = scratch();
    try {
        readPng(dir / "absent.png");
        FAIL() << "no exception";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("absent.png: cannot open: No such file"),
                  std::string::npos)
            << e.what();
    }
    writeText(dir / "garbage.png", "not a png at all");
    try {
        readPng(dir / "garbage.png");
        FAIL() << "no exception";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("garbage.png: cannot read image: "), std::string::npos)
            << e.what();
    }
}

TEST(Png, FailedWriteKeepsTheOldFile) {
    const fs::path dir = scratch();
    writeText(dir / "file", "old");
    EXPECT_THROW(writePng(Image(2, 2), dir / "file" / "x.png"), IoError);
    EXPECT_EQ(readText(dir / "file"), "old");
}

TEST(AtomicFile, WritesAndReplacesWhole) {
    const fs::path dir = scratch();
    writeFileAtomically(dir / "a.txt", "first");
    EXPECT_EQ(readText(dir / "a.txt"), "first");
    writeFileAtomically(dir / "a.txt", std::string(100000, 'x'));
    EXPECT_EQ(readText(dir / "a.txt"), std::string(100000, 'x'));
    writeFileAtomically(dir / "a.txt", "");
    EXPECT_EQ(readText(dir / "a.txt"), "");
    EXPECT_TRUE(othersIn(dir, {"a.txt"}).empty());
}

TEST(AtomicFile, KeepsTheModeOfTheFileItReplaces) {
    const fs::path dir = scratch();
    writeText(dir / "m.txt", "old");
    fs::permissions(dir / "m.txt", fs::perms::owner_read | fs::perms::owner_write);
    writeFileAtomically(dir / "m.txt", "new");
    EXPECT_EQ(fs::status(dir / "m.txt").permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write);
}

TEST(AtomicFile, MissingFolderIsAnErrorNamingThePath) {
    const fs::path path = scratch() / "absent" / "out.txt";
    const std::string e = writeError(path, "x");
    EXPECT_NE(e.find(path.string()), std::string::npos) << e;
    EXPECT_NE(e.find("No such file or directory"), std::string::npos) << e;
    EXPECT_FALSE(fs::exists(path.parent_path()));
}

TEST(AtomicFile, ParentThatIsAFileIsAnErrorAndTheFileStays) {
    const fs::path dir = scratch();
    writeText(dir / "plain", "old");
    const std::string e = writeError(dir / "plain" / "out.txt", "x");
    EXPECT_NE(e.find("Not a directory"), std::string::npos) << e;
    EXPECT_EQ(readText(dir / "plain"), "old");
    EXPECT_TRUE(othersIn(dir, {"plain"}).empty());
}

TEST(AtomicFile, TargetThatIsAFolderIsAnErrorAndNoTemporaryStays) {
    // The temporary file is written, the rename fails: it must be removed again.
    const fs::path dir = scratch();
    fs::create_directory(dir / "target");
    writeText(dir / "target" / "inside", "old");
    const std::string e = writeError(dir / "target", "new");
    EXPECT_NE(e.find("target"), std::string::npos) << e;
    EXPECT_TRUE(fs::is_directory(dir / "target"));
    EXPECT_EQ(readText(dir / "target" / "inside"), "old");
    EXPECT_TRUE(othersIn(dir, {"target"}).empty());
}

TEST(AtomicFile, FullDiskKeepsTheOldFileAndNoTemporary) {
    // A file size limit makes write() fail with EFBIG as a full disk fails with ENOSPC, even
    // as root; in a child process, so the limit cannot touch the test's own output.
    const fs::path dir = scratch();
    writeText(dir / "big.txt", "old");
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{4096, 4096};
        setrlimit(RLIMIT_FSIZE, &limit);
        const std::string e = writeError(dir / "big.txt", std::string(1 << 20, 'y'));
        _exit(e.find("big.txt: cannot write: File too large") != std::string::npos ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "the write did not fail with the expected message";
    EXPECT_EQ(readText(dir / "big.txt"), "old");
    EXPECT_TRUE(othersIn(dir, {"big.txt"}).empty());
}

TEST(ReadWholeFile, ReadsEveryByteAndNothingForAMissingFile) {
    const fs::path dir = scratch();
    std::string bytes(3 << 20, '\0');
    std::mt19937 random(7);
    for (char& c : bytes)
        c = char(random());
    writeText(dir / "bytes.bin", bytes);
    EXPECT_EQ(readWholeFile(dir / "bytes.bin"), bytes);
    writeText(dir / "empty.bin", "");
    EXPECT_EQ(readWholeFile(dir / "empty.bin"), "");
    EXPECT_EQ(readWholeFile(dir / "missing.bin"), "");
}

TEST(AtomicFile, ReadOnlyFolderIsAnErrorAndTheFileStays) {
    const fs::path dir = scratch() / "ro";
    fs::create_directory(dir);
    writeText(dir / "keep.txt", "old");
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::others_read |
                             fs::perms::others_exec);
    // Root writes into read-only folders: the write is tried by a child that gives root up.
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0))
            _exit(3);
        const std::string e = writeError(dir / "keep.txt", "new");
        _exit(e.find("Permission denied") != std::string::npos ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    fs::permissions(dir, fs::perms::owner_all);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "the write did not fail with Permission denied";
    EXPECT_EQ(readText(dir / "keep.txt"), "old");
    EXPECT_TRUE(othersIn(dir, {"keep.txt"}).empty());
}

TEST(AtomicFile, KilledWhileWritingLeavesTheOldFileAndNothingElse) {
    const fs::path dir = scratch();
    writeText(dir / "out.bin", "old");
    // A child writes 128 MiB (long enough to be caught in the middle) and is killed.
    int ready[2];
    ASSERT_EQ(pipe(ready), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        close(ready[0]);
        const std::string big(std::size_t(128) << 20, 'z');
        if (write(ready[1], "x", 1) != 1)
            _exit(2);
        writeError(dir / "out.bin", big);
        _exit(0);
    }
    close(ready[1]);
    char c = 0;
    ASSERT_EQ(read(ready[0], &c, 1), 1);
    close(ready[0]);
    usleep(30 * 1000);
    kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the write finished before the kill: make it bigger";
    EXPECT_EQ(readText(dir / "out.bin"), "old");
    EXPECT_TRUE(othersIn(dir, {"out.bin"}).empty()) << "a partial file was left behind";
}
