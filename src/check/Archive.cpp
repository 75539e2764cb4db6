// Unpacking a student's archive (or the class's download) safely: libarchive reads it, llum
// writes each regular file itself at a path it checked, inside a folder of its own.
#include "Submissions.h"

#include "CheckInternal.h"

#include "llum/core/Error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#ifdef LLUM_HAS_LIBARCHIVE
#include <archive.h>
#include <archive_entry.h>
#endif

namespace llum::check {

namespace fs = std::filesystem;

#ifndef LLUM_HAS_LIBARCHIVE

bool canUnpackArchives() {
    return false;
}

void unpackArchive(const fs::path& archive, const fs::path&, const UnpackLimits&,
                   std::vector<std::string>&) {
    throw IoError(printable(archive.string(), false) +
                  ": an archive; this llum was built without libarchive (LLUM_WITH_LIBARCHIVE): "
                  "unpack it first");
}

#else

bool canUnpackArchives() {
    return true;
}

namespace {

constexpr std::size_t MAX_COMPONENTS = 16;

struct Reader {
    archive* a = archive_read_new();
    ~Reader() { archive_read_free(a); }
};

struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0)
            ::close(fd);
    }
};

// The entry's path as components inside the folder, or empty with `why` set.
std::vector<std::string> components(const std::string& name, std::string& why) {
    std::vector<std::string> parts;
    if (name.empty() || name[0] == '/' || name[0] == '\\') {
        why = "an absolute path: not unpacked";
        return {};
    }
    std::string part;
    for (std::size_t i = 0; i <= name.size(); ++i) {
        // A zip written on Windows may separate with `\`: a separator, never a name's byte.
        if (i == name.size() || name[i] == '/' || name[i] == '\\') {
            if (part == "..") {
                why = "a path out of the archive's folder (..): not unpacked";
                return {};
            }
            if (!part.empty() && part != ".")
                parts.push_back(part);
            part.clear();
        } else {
            part += name[i];
            if (part.size() > 255) {
                why = "a name longer than 255 bytes: not unpacked";
                return {};
            }
        }
    }
    if (parts.size() > MAX_COMPONENTS)
        why = "more than 16 folders deep: not unpacked";
    return parts.size() > MAX_COMPONENTS ? std::vector<std::string>{} : parts;
}

// Makes the folders of `parts` (but the last) under `into`; each must be a folder of llum's
// own making (never a link: none is ever made).
bool makeFolders(const fs::path& into, const std::vector<std::string>& parts, std::size_t n,
                 fs::path& where) {
    where = into;
    for (std::size_t i = 0; i < n; ++i) {
        where /= parts[i];
        if (::mkdir(where.c_str(), 0700) != 0 && errno != EEXIST)
            return false;
        struct stat st {};
        if (::lstat(where.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
            return false;
    }
    return true;
}

} // namespace

void unpackArchive(const fs::path& archive, const fs::path& into, const UnpackLimits& limits,
                   std::vector<std::string>& notes) {
    const std::string name = printable(archive.filename().string(), false);
    Fd in{::open(archive.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (in.fd < 0)
        throw IoError("cannot read the archive " + name + ": " + std::strerror(errno));
    struct stat st {};
    if (::fstat(in.fd, &st) != 0 || !S_ISREG(st.st_mode))
        throw IoError(name + ": not a regular file: not unpacked");
    ::fcntl(in.fd, F_SETFL, 0);
    Reader r;
    archive_read_support_format_zip(r.a);
    archive_read_support_format_tar(r.a);
    archive_read_support_format_gnutar(r.a);
    archive_read_support_filter_gzip(r.a);
    if (archive_read_open_fd(r.a, in.fd, 64 * 1024) != ARCHIVE_OK)
        throw IoError(name + ": not an archive llum reads (zip, tar, tar.gz): " +
                      printable(archive_error_string(r.a) ? archive_error_string(r.a) : "", false));
    std::uint64_t bytes = 0, entries = 0;
    std::vector<char> buffer(64 * 1024);
    for (;;) {
        archive_entry* e = nullptr;
        const int rc = archive_read_next_header(r.a, &e);
        if (rc == ARCHIVE_EOF)
            break;
        if (rc != ARCHIVE_OK && rc != ARCHIVE_WARN)
            throw IoError(
                name + ": cannot be read to its end: " +
                printable(archive_error_string(r.a) ? archive_error_string(r.a) : "", false));
        if (++entries > limits.entries)
            throw IoError(name + ": more than " + std::to_string(limits.entries) +
                          " entries: not unpacked further");
        const char* p = archive_entry_pathname(e);
        const std::string entry = p ? p : "";
        const std::string shown =
            printable(entry.empty() ? "(an entry with no name)" : entry, false);
        std::string why;
        const std::vector<std::string> parts = components(entry, why);
        const mode_t type = archive_entry_filetype(e);
        if (archive_entry_hardlink(e) != nullptr)
            why = "a hard link: not followed";
        else if (type == AE_IFLNK)
            why = "a symbolic link: not followed";
        else if (type != AE_IFREG && type != AE_IFDIR)
            why = "not a regular file or a folder: not unpacked";
        if (why.empty() && parts.empty() && type == AE_IFREG)
            why = "no name: not unpacked";
        if (!why.empty()) {
            notes.push_back(shown + ": " + why);
            continue;
        }
        if (parts.empty())
            continue; // the archive's "./"
        fs::path where;
        const bool dir = type == AE_IFDIR;
        if (!makeFolders(into, parts, dir ? parts.size() : parts.size() - 1, where)) {
            notes.push_back(shown + ": its folder cannot be made (a file of that name): not "
                                    "unpacked");
            continue;
        }
        if (dir)
            continue;
        where /= parts.back();
        Fd out{::open(where.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600)};
        if (out.fd < 0) {
            notes.push_back(shown + (errno == EEXIST ? ": twice in the archive: the first kept"
                                                     : ": cannot be written: not unpacked"));
            continue;
        }
        for (;;) {
            const la_ssize_t n = archive_read_data(r.a, buffer.data(), buffer.size());
            if (n == 0)
                break;
            if (n < 0) {
                notes.push_back(
                    shown + ": cannot be read (encrypted or damaged): " +
                    printable(archive_error_string(r.a) ? archive_error_string(r.a) : "", false));
                ::unlink(where.c_str());
                break;
            }
            bytes += std::uint64_t(n);
            if (bytes > limits.bytes)
                throw IoError(name + ": unpacks to more than " +
                              std::to_string(limits.bytes >> 20) +
                              " MiB (LLUM_CHECK_UNPACK_MB): not unpacked further");
            for (la_ssize_t done = 0; done < n;) {
                const ssize_t w = ::write(out.fd, buffer.data() + done, std::size_t(n - done));
                if (w < 0 && errno == EINTR)
                    continue;
                if (w <= 0)
                    throw IoError(name + ": cannot write what it unpacks: " + std::strerror(errno));
                done += w;
            }
        }
    }
}

#endif

} // namespace llum::check
