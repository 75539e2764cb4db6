// What keeps one hostile submission from costing a batch more than its own row
// (docs/robustness.md, "A class's submissions"): the student's text made harmless where it
// lands (terminal, CSV, HTML, URLs, file names), temporary folders that are llum's own and go
// away, resource limits on the child processes, an interruption that unwinds, and a budget of
// time per submission.
#include "CheckInternal.h"

#include "llum/core/Error.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>

#if defined(__SANITIZE_ADDRESS__)
#define LLUM_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LLUM_UNDER_ASAN 1
#endif
#endif

namespace llum::check {

namespace fs = std::filesystem;

// ---- text -----------------------------------------------------------------------------------

namespace {

// The length of the valid UTF-8 sequence at s[i] (1 to 4), or 0: no overlong forms, no
// surrogates, nothing above U+10FFFF.
std::size_t utf8Length(const std::string& s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    const unsigned char c = b(0);
    if (c < 0x80)
        return 1;
    std::size_t n = 0;
    unsigned min = 0, cp = 0;
    if ((c >> 5) == 6) {
        n = 2, min = 0x80, cp = c & 0x1F;
    } else if ((c >> 4) == 14) {
        n = 3, min = 0x800, cp = c & 0x0F;
    } else if ((c >> 3) == 30) {
        n = 4, min = 0x10000, cp = c & 0x07;
    } else {
        return 0;
    }
    if (i + n > s.size())
        return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((b(k) >> 6) != 2)
            return 0;
        cp = (cp << 6) | (b(k) & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return n;
}

std::string hexByte(unsigned char c) {
    char b[8];
    std::snprintf(b, sizeof b, "\\x%02x", c);
    return b;
}

} // namespace

std::string validUtf8(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = utf8Length(s, i);
        if (n == 0) {
            out += "\xEF\xBF\xBD"; // U+FFFD
            ++i;
        } else {
            out.append(s, i, n);
            i += n;
        }
    }
    return out;
}

std::string printable(const std::string& s, bool keepNewlines) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = utf8Length(s, i);
        const auto c = static_cast<unsigned char>(s[i]);
        if (n == 0) {
            out += "\xEF\xBF\xBD";
            ++i;
            continue;
        }
        if (n == 1 && (c < 0x20 || c == 0x7F)) {
            const bool keep = c == '\t' || (keepNewlines && (c == '\n' || c == '\r'));
            out += keep ? std::string(1, char(c)) : hexByte(c);
        } else if (n == 2 && c == 0xC2 && static_cast<unsigned char>(s[i + 1]) < 0xA0) {
            // A C1 control (U+0080..U+009F): U+009B is a terminal's CSI as ESC [ is.
            char b[12];
            std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned char>(s[i + 1]));
            out += b;
        } else {
            out.append(s, i, n);
        }
        i += n;
    }
    return out;
}

std::string csvField(const std::string& raw) {
    std::string s = printable(raw, true); // CR and LF stay, inside the quotes
    // OWASP's CSV injection: a cell a spreadsheet would read as a formula starts with '.
    if (!s.empty() && std::strchr("=+-@\t\r", s[0]) != nullptr)
        s = "'" + s;
    if (s.find_first_of(",\"\r\n") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string htmlText(const std::string& s) {
    std::string o;
    for (char c : printable(s, true))
        o += c == '<'    ? "&lt;"
             : c == '>'  ? "&gt;"
             : c == '&'  ? "&amp;"
             : c == '"'  ? "&quot;"
             : c == '\'' ? "&#39;"
                         : std::string(1, c);
    return o;
}

std::string urlPath(const std::string& s) {
    std::string o;
    for (char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (std::isalnum(c) || std::strchr("-._~/", c) != nullptr) {
            o += ch;
        } else {
            char b[4];
            std::snprintf(b, sizeof b, "%%%02X", c);
            o += b;
        }
    }
    return o;
}

std::string safeName(const std::string& name, std::set<std::string>& taken) {
    std::string s;
    for (char ch : name.substr(0, 64)) {
        const auto c = static_cast<unsigned char>(ch);
        s += std::isalnum(c) || c == '-' || c == '_' || c == '.' ? ch : '_';
    }
    if (s.empty() || s[0] == '.' || s[0] == '-')
        s = "_" + s;
    std::string lower = s, unique = s;
    for (int k = 2;; ++k) {
        lower = unique;
        for (char& c : lower)
            c = char(std::tolower(static_cast<unsigned char>(c)));
        if (taken.insert(lower).second)
            return unique;
        unique = s + "-" + std::to_string(k);
    }
}

// ---- temporary folders -----------------------------------------------------------------------

fs::path makeTempDir(const std::string& prefix) {
    std::string pattern = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr)
        throw IoError("cannot make a temporary folder " + pattern + ": " + std::strerror(errno));
    return pattern;
}

TempDir::TempDir(const std::string& prefix) : path_(makeTempDir(prefix)) {}

TempDir::~TempDir() {
    std::error_code ec;
    if (!path_.empty())
        fs::remove_all(path_, ec);
}

// ---- interruption ----------------------------------------------------------------------------

namespace {
std::atomic<int> caught{0};
extern "C" void onInterrupt(int sig) {
    caught.store(sig);
}
} // namespace

void catchInterrupts() {
    struct sigaction a {};
    a.sa_handler = onInterrupt;
    sigemptyset(&a.sa_mask);
    sigaction(SIGINT, &a, nullptr);
    sigaction(SIGTERM, &a, nullptr);
}

int interruptedBy() {
    return caught.load();
}

void throwIfInterrupted() {
    if (const int sig = caught.load())
        throw Interrupted(sig);
}

Interrupted::Interrupted(int signal)
    : Error(std::string("interrupted (") + (signal == SIGINT ? "SIGINT" : "SIGTERM") +
            "): stopped"),
      signal_(signal) {}

// ---- resource limits -------------------------------------------------------------------------

namespace {
void cap(int resource, rlim_t value) {
    struct rlimit r {};
    if (getrlimit(resource, &r) != 0)
        return;
    if (r.rlim_max != RLIM_INFINITY && r.rlim_max < value)
        value = r.rlim_max;
    if (r.rlim_cur != RLIM_INFINITY && r.rlim_cur < value)
        return; // already lower
    r.rlim_cur = value;
    setrlimit(resource, &r);
}
} // namespace

std::uint64_t childMemoryLimit() {
#ifdef LLUM_UNDER_ASAN
    return 0; // ASan reserves terabytes of address space: no RLIMIT_AS under it
#else
    if (const char* e = std::getenv("LLUM_CHECK_MEMORY_MB"); e && std::atoll(e) > 0)
        return std::uint64_t(std::atoll(e)) << 20;
    return std::uint64_t{2} << 30;
#endif
}

std::string memoryText() {
    const std::uint64_t m = childMemoryLimit();
    char b[48];
    if (m % (std::uint64_t{1} << 30) == 0)
        std::snprintf(b, sizeof b, "%llu GiB", static_cast<unsigned long long>(m >> 30));
    else
        std::snprintf(b, sizeof b, "%llu MiB", static_cast<unsigned long long>(m >> 20));
    return b;
}

void limitThisProcess(int cpuSeconds) {
    if (const std::uint64_t m = childMemoryLimit())
        cap(RLIMIT_AS, rlim_t(m));
    if (cpuSeconds > 0)
        cap(RLIMIT_CPU, rlim_t(cpuSeconds));
    cap(RLIMIT_FSIZE, rlim_t{256} << 20); // probe images are kilobytes
    cap(RLIMIT_NOFILE, 1024);
    cap(RLIMIT_CORE, 0);
}

// ---- the submission's budget -----------------------------------------------------------------

namespace {
thread_local Budget* current = nullptr;
}

Budget::Budget(double seconds)
    : seconds_(seconds), deadline_(std::chrono::steady_clock::now() +
                                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double>(seconds))),
      outer_(current) {
    if (seconds > 0)
        current = this;
}

Budget::~Budget() {
    if (current == this)
        current = outer_;
}

Budget* Budget::active() {
    return current;
}

double Budget::left() const {
    return std::chrono::duration<double>(deadline_ - std::chrono::steady_clock::now()).count();
}

void Budget::extend(std::chrono::steady_clock::duration d) {
    deadline_ += d;
}

BudgetPause::BudgetPause() : start_(std::chrono::steady_clock::now()) {}

BudgetPause::~BudgetPause() {
    if (Budget* b = Budget::active())
        b->extend(std::chrono::steady_clock::now() - start_);
}

BudgetExceeded::BudgetExceeded(double seconds)
    : Error("took longer than " + std::to_string(int(seconds + 0.5)) +
            " s in all (the submission's budget: --budget, LLUM_CHECK_BUDGET; an endless "
            "loop?); stopped") {}

} // namespace llum::check
