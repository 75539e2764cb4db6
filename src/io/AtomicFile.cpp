#include "llum/io/AtomicFile.h"

#include "llum/core/Error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace llum {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int err) {
    throw IoError(path.string() + ": " + what + ": " + std::strerror(err));
}

std::filesystem::path tempPathBeside(const std::filesystem::path& path) {
    // pid + random: unique among concurrent writers of the same target; O_EXCL catches the rest.
    static thread_local std::mt19937_64 rng{std::random_device{}()};
    char suffix[40];
    std::snprintf(suffix, sizeof suffix, ".tmp-%ld-%016llx", static_cast<long>(::getpid()),
                  static_cast<unsigned long long>(rng()));
    std::string name = ".";
    name += path.filename().string();
    name += suffix;
    return path.parent_path() / name;
}

} // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
    if (path.filename().empty())
        throw IoError(path.string() + ": cannot write: the path names no file");

    // An unnamed file in the target's folder (O_TMPFILE) vanishes by itself if the process is
    // killed while writing; it gets a name only once it is complete. Where the file system
    // has no O_TMPFILE, a named temporary file does the same but for the kill.
    const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
    std::filesystem::path temp;
    int fd = -1;
#ifdef O_TMPFILE
    fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)
        fail(path,
             errno == ENOENT ? "cannot write: no such folder" : "cannot create a file beside it",
             errno);
#endif
    const bool unnamed = fd >= 0;
    for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
        temp = tempPathBeside(path);
        fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST)
            fail(path, "cannot create a temporary file beside it", errno);
    }
    if (fd < 0)
        fail(path, "cannot create a temporary file beside it", EEXIST);

    // From here on every failure removes the temporary file; the target is never touched.
    auto abandon = [&](const std::string& what, int err) {
        if (fd >= 0)
            ::close(fd);
        if (!temp.empty())
            ::unlink(temp.c_str());
        fail(path, what, err);
    };

    // Keep the mode of a file being replaced (open() applied the umask to 0666 otherwise).
    struct stat existing {};
    if (::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode))
        ::fchmod(fd, existing.st_mode & 07777);

    if (const int err = writeAll(fd, bytes))
        abandon("cannot write", err); // ENOSPC, EFBIG, EIO...
    // A full disk or a failing device may only show here (delayed allocation, NFS).
    if (::fsync(fd) != 0)
        abandon("cannot write (fsync)", errno);
    if (unnamed) {
        // linkat cannot replace a file: name it beside the target, then rename over it.
        const std::string self = "/proc/self/fd/" + std::to_string(fd);
        for (int attempt = 0; attempt < 16; ++attempt) {
            temp = tempPathBeside(path);
            if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, temp.c_str(), AT_SYMLINK_FOLLOW) == 0)
                break;
            const int err = errno;
            temp.clear();
            if (err != EEXIST)
                abandon("cannot name the new file", err);
        }
        if (temp.empty())
            abandon("cannot name the new file", EEXIST);
    }
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0)
        abandon("cannot write (close)", errno);
    if (::rename(temp.c_str(), path.c_str()) != 0)
        abandon("cannot replace it", errno);

    // Make the rename itself durable; the file is already complete, so this is best effort.
    const int dirFd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
        ::fsync(dirFd);
        ::close(dirFd);
    }
}

std::string readWholeFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (in && !ec) {
        // A string of the file's size at once: past the memory there is, that throws
        // std::bad_alloc. Under libc++ `<< rdbuf()` catches its buffer's failure to grow and stops,
        // so a 600 MB model on the page (1 GiB) was read as its first 256 MiB and called truncated.
        std::string bytes(std::size_t(size), '\0');
        in.read(bytes.data(), std::streamsize(size));
        bytes.resize(std::size_t(in.gcount()));                 // it shrank meanwhile
        if (in && in.peek() != std::char_traits<char>::eof()) { // it grew meanwhile
            std::ostringstream rest;
            rest << in.rdbuf();
            bytes += rest.str();
        }
        return bytes;
    }
    std::ostringstream bytes; // not a regular file, or none
    bytes << in.rdbuf();
    return bytes.str();
}

int writeAll(int fd, const void* data, std::size_t size) {
    const char* at = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, at, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            return errno;
        if (n == 0)
            return EIO;
        at += n;
        size -= std::size_t(n);
    }
    return 0;
}

} // namespace llum
