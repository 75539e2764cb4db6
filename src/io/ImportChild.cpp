// Assimp reads in a child process: the `llum-import` program (ImporterMain.cpp), started
// with posix_spawn, which sends the model back through a pipe.
//
// Why a child: Assimp 5.2 crashes (SIGSEGV in its post-processing) on some malformed files
// and never returns on others (the fuzzer found both). Why a program of its own and not a
// fork(): llum reads models while other threads run (`llum render` starts OpenGL beside the
// read; the viewer reads while Mesa's threads work), and a forked copy of such a process
// inherits whatever lock another thread held at that instant: the sanitizer build's child
// deadlocked in its allocator that way. An exec'd program starts with nothing held.
#include "Readers.h"
#include "llum/core/Error.h"
#include "llum/io/Subprocess.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace llum::io {

namespace fs = std::filesystem;

namespace {

// Changes with the layout below: a `llum-import` of another llum is told apart.
constexpr char ANSWER_TAG[] = "llum-import 2\n";
constexpr std::size_t TAG_SIZE = sizeof ANSWER_TAG - 1;

template <class T> void put(std::string& out, const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    out.append(reinterpret_cast<const char*>(&n), sizeof n);
    if (!v.empty())
        out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <class T> bool take(const std::string& in, std::size_t& at, std::vector<T>& v) {
    std::uint64_t n = 0;
    if (in.size() - at < sizeof n)
        return false;
    std::memcpy(&n, in.data() + at, sizeof n);
    at += sizeof n;
    if (n > (in.size() - at) / sizeof(T))
        return false;
    v.resize(n);
    if (n > 0)
        std::memcpy(v.data(), in.data() + at, n * sizeof(T));
    at += n * sizeof(T);
    return true;
}

int importSeconds() {
    const char* text = std::getenv("LLUM_IMPORT_TIMEOUT");
    return text != nullptr ? std::max(1, std::atoi(text)) : 300;
}

ImportedModel decode(const std::string& name, const std::string& in) {
    if (in.size() >= TAG_SIZE + 1 && in.compare(0, TAG_SIZE, ANSWER_TAG) == 0 &&
        in[TAG_SIZE] == 'E')
        throw ParseError(in.substr(TAG_SIZE + 1));
    const auto truncated = [&name] {
        return ParseError(name + ": cannot import: a truncated answer from the importer");
    };
    if (in.size() < TAG_SIZE + 3 || in.compare(0, TAG_SIZE, ANSWER_TAG) != 0 || in[TAG_SIZE] != 'M')
        throw truncated();
    ImportedModel m;
    m.hasFileNormals = in[TAG_SIZE + 1] != 0;
    m.hasFileMaterials = in[TAG_SIZE + 2] != 0;
    std::size_t at = TAG_SIZE + 3;
    if (!take(in, at, m.mesh.positions) || !take(in, at, m.mesh.normals) ||
        !take(in, at, m.mesh.ambient) || !take(in, at, m.mesh.diffuse) ||
        !take(in, at, m.mesh.specular) || !take(in, at, m.mesh.shininess) ||
        !take(in, at, m.mesh.indices) || !take(in, at, m.mesh.positionIds))
        throw truncated();
    std::vector<char> notes;
    if (!take(in, at, notes) || notes.size() < 1)
        throw truncated();
    m.hasVertexColors = notes[0] != 0;
    for (std::size_t i = 1; i < notes.size();) {
        const auto end = std::find(notes.begin() + std::ptrdiff_t(i), notes.end(), '\n');
        m.notes.emplace_back(notes.begin() + std::ptrdiff_t(i), end);
        i = std::size_t(end - notes.begin()) + 1;
    }
    return m;
}

} // namespace

std::string importAnswer(const fs::path& path) {
    std::string out = ANSWER_TAG;
    try {
        const ImportedModel m = readWithAssimpInProcess(path);
        out += 'M';
        out += char(m.hasFileNormals);
        out += char(m.hasFileMaterials);
        put(out, m.mesh.positions);
        put(out, m.mesh.normals);
        put(out, m.mesh.ambient);
        put(out, m.mesh.diffuse);
        put(out, m.mesh.specular);
        put(out, m.mesh.shininess);
        put(out, m.mesh.indices);
        put(out, m.mesh.positionIds);
        // The colour flag, then the notes, one a line (a note is one line).
        std::vector<char> notes(1, char(m.hasVertexColors));
        for (const std::string& note : m.notes) {
            notes.insert(notes.end(), note.begin(), note.end());
            notes.push_back('\n');
        }
        put(out, notes);
    } catch (const std::exception& e) {
        out.resize(TAG_SIZE);
        out += 'E';
        out += e.what();
    }
    return out;
}

ImportedModel readWithAssimp(const fs::path& path) {
    const std::string name = path.string();
    const fs::path program = importerProgram();
    if (program.empty())
        return readWithAssimpInProcess(path); // no llum-import installed: no isolation
    Subprocess::Spec spec;
    spec.argv = {program.string(), name};
    spec.out = Subprocess::Stream::Pipe;
    spec.ownGroup = false; // Assimp starts no children; the terminal's Ctrl-C ends it with llum
    std::optional<Subprocess> child;
    try {
        child.emplace(spec);
    } catch (const SpawnError& e) {
        throw ParseError(name + ": cannot import: cannot start the importer " + program.string() +
                         " (" + std::strerror(e.error()) + ")");
    } catch (const IoError&) {
        throw ParseError(name + ": cannot import: no pipe to the importer (" +
                         std::strerror(errno) + ")");
    }
    // A file that sends Assimp into an endless loop must not stop llum: the child gets
    // LLUM_IMPORT_TIMEOUT seconds (default 300).
    const int seconds = importSeconds();
    const std::optional<std::string> answer = child->readAll(seconds);
    if (!answer)
        throw ParseError(name + ": cannot import: the importer (Assimp) took more than " +
                         std::to_string(seconds) + " s (LLUM_IMPORT_TIMEOUT)");
    const ExitStatus status = child->wait();
    if (status.signal != 0)
        throw ParseError(name + ": cannot import: the importer (Assimp) crashed on this file (" +
                         strsignal(status.signal) + "); the file is malformed");
    if (answer->empty())
        throw ParseError(name + ": cannot import: the importer " + program.string() +
                         " stopped without an answer (exit status " + std::to_string(status.code) +
                         ")");
    return decode(name, *answer);
}

} // namespace llum::io
