// The batch's folder walker (issue 27): the bytes make a folder of entries (folders, files,
// symbolic links to one another, to themselves, out of the folder or to /dev/zero, FIFOs;
// names of any bytes), walked as `llum check --batch` walks it, with and without
// --follow-symlinks. The walk never throws for an entry, gives each entry that is not a plain
// file one row, names a link that is not followed, and the safe names are unique.
#include "FuzzUtil.h"

#include "check/CheckInternal.h"
#include "check/Submissions.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <set>
#include <string>

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const fs::path dir = llum::fuzz::scratchFolder() / "batch";
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir / "class");
    const fs::path cls = dir / "class";
    // Entries: a kind byte, a name length byte, the name (no '/' or NUL: a name can hold neither).
    std::vector<std::string> names;
    std::size_t i = 0, nonPlain = 0;
    std::set<std::string> flatGroups;
    while (i + 2 <= size && names.size() < 32) {
        const int kind = data[i] % 6;
        std::size_t n = 1 + data[i + 1] % 40; // 40: room for a flat Moodle name
        i += 2;
        std::string name;
        for (; n > 0 && i < size; --n, ++i)
            if (data[i] != '/' && data[i] != 0)
                name += char(data[i]);
        if (name.empty() || name == "." || name == ".." ||
            fs::symlink_status(cls / name, ec).type() != fs::file_type::not_found)
            continue;
        const fs::path p = cls / name;
        const std::string target = names.empty() ? name : names[data[i - 1] % names.size()];
        bool made = true;
        switch (kind) {
        case 0:
            made = fs::create_directory(p, ec);
            break;
        case 1:
            made = ::symlink(name.c_str(), p.c_str()) == 0; // itself: a loop
            break;
        case 2:
            made = ::symlink(target.c_str(), p.c_str()) == 0;
            break;
        case 3:
            made = ::symlink("/dev/zero", p.c_str()) == 0;
            break;
        case 4:
            made = ::mkfifo(p.c_str(), 0600) == 0;
            break;
        default: {
            FILE* f = std::fopen(p.c_str(), "w");
            made = f != nullptr;
            if (f)
                std::fclose(f);
        }
        }
        if (!made)
            continue;
        names.push_back(name);
        nonPlain += kind != 5;
        // A plain file with Moodle's flat prefix is one more submission, one per prefix.
        if (const llum::check::MoodleName m = llum::check::parseMoodleName(name);
            kind == 5 && m.matched && !m.rest.empty())
            flatGroups.insert(m.name + "_" + m.id);
    }
    for (const bool follow : {false, true}) {
        std::vector<llum::check::BatchFound> found;
        try {
            found = llum::check::walkBatchFolder(cls, follow, dir / "out");
        } catch (...) {
            std::abort(); // the folder itself opens: nothing may throw
        }
        std::set<std::string> seen, taken, safe;
        for (const llum::check::BatchFound& f : found) {
            if (!seen.insert(f.name).second)
                std::abort(); // one row each
            if (!follow && fs::is_symlink(fs::symlink_status(f.path, ec)) &&
                f.error.find("symbolic link") == std::string::npos)
                std::abort(); // a link not followed says so
            if (!safe.insert(llum::check::safeName(f.name, taken)).second)
                std::abort();
        }
        if (!follow && found.size() != nonPlain + flatGroups.size())
            std::abort(); // every entry but the plain files is a row, and each flat prefix
    }
    return 0;
}
