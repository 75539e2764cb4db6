// A class's submissions as Moodle hands them over: its names, a submission's files (its
// subfolders and archives) and the pair among them that is checked.
#include "Submissions.h"

#include "CheckInternal.h"

#include "llum/check/StudentProgram.h"
#include "llum/core/Error.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <tuple>

namespace llum::check {

namespace fs = std::filesystem;

MoodleName parseMoodleName(const std::string& s) {
    static const std::string KEY = "_assignsubmission_";
    MoodleName m;
    // A Moodle full name has no `_`, so the first `_<digits>_assignsubmission_` that fits is it.
    for (std::size_t at = s.find(KEY); at != std::string::npos; at = s.find(KEY, at + 1)) {
        std::size_t d = at;
        while (d > 0 && std::isdigit(static_cast<unsigned char>(s[d - 1])))
            --d;
        if (d == at || d < 2 || s[d - 1] != '_')
            continue;
        std::string rest = s.substr(at + KEY.size());
        std::string plugin;
        for (const char* p : {"onlinetext", "file"})
            if (rest.rfind(p, 0) == 0) {
                plugin = p;
                break;
            }
        if (plugin.empty())
            continue;
        rest = rest.substr(plugin.size());
        if (!rest.empty() && rest[0] != '_' && rest[0] != '/')
            continue;
        if (!rest.empty())
            rest = rest.substr(1);
        m.matched = true;
        m.name = s.substr(0, d - 1);
        m.id = s.substr(d, at - d);
        m.plugin = plugin;
        m.rest = rest;
        return m;
    }
    return m;
}

namespace {

std::uint64_t unpackBytes(std::uint64_t fallback) {
    if (const char* e = std::getenv("LLUM_CHECK_UNPACK_MB"); e && std::atoll(e) > 0)
        return std::uint64_t(std::atoll(e)) << 20;
    return fallback;
}

std::string lower(std::string s) {
    for (char& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool endsWith(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

constexpr int MAX_DEPTH = 8;
constexpr std::size_t MAX_ENTRIES = 4000;

struct Walk {
    bool follow;
    fs::path scratch;
    std::vector<std::string>& notes;
    std::vector<SubmissionFile> files;
    std::size_t entries = 0;
    int archives = 0;
};

void unpackInto(Walk& w, const SubmissionFile& archive) {
    if (w.scratch.empty())
        return;
    if (!canUnpackArchives()) {
        w.notes.push_back(printable(archive.shown, false) +
                          ": an archive; this llum was built without libarchive: not unpacked");
        return;
    }
    if (++w.archives > 8) {
        w.notes.push_back(printable(archive.shown, false) +
                          ": more than 8 archives in one submission: not unpacked");
        return;
    }
    const fs::path into = w.scratch / ("archive-" + std::to_string(w.archives));
    std::error_code ec;
    fs::create_directories(into, ec);
    std::vector<std::string> inner;
    try {
        unpackArchive(archive.path, into, submissionUnpackLimits(), inner);
    } catch (const IoError& e) {
        w.notes.push_back(e.what()); // it names the archive
        fs::remove_all(into, ec);
        return;
    }
    for (const std::string& n : inner)
        w.notes.push_back(printable(archive.shown, false) + ": " + n);
    // An archive's files: walked as a folder of llum's own (no link is in it), archives in
    // it not unpacked again.
    const std::size_t first = w.files.size();
    std::vector<std::pair<fs::path, std::string>> stack{{into, ""}};
    while (!stack.empty()) {
        auto [dir, shown] = stack.back();
        stack.pop_back();
        std::error_code e;
        for (fs::directory_iterator it(dir, e); !e && it != fs::directory_iterator();
             it.increment(e)) {
            const std::string s = shown + it->path().filename().string();
            if (fs::is_directory(it->symlink_status()))
                stack.push_back({it->path(), s + "/"});
            else if (fs::is_regular_file(it->symlink_status()))
                w.files.push_back({archive.shown + ":" + s, it->path()});
        }
    }
    std::sort(w.files.begin() + long(first), w.files.end(),
              [](const SubmissionFile& a, const SubmissionFile& b) { return a.shown < b.shown; });
}

const char* kindOf(const fs::file_status& st) {
    switch (st.type()) {
    case fs::file_type::fifo:
        return "a FIFO";
    case fs::file_type::socket:
        return "a socket";
    case fs::file_type::character:
        return "a character device";
    case fs::file_type::block:
        return "a block device";
    default:
        return "a special file";
    }
}

void walk(Walk& w, const fs::path& dir, const std::string& shown, int depth) {
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec) {
        w.notes.push_back("cannot read " + printable(shown.empty() ? "the folder" : shown, false) +
                          ": " + ec.message());
        return;
    }
    std::vector<fs::path> subs;
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
        if (++w.entries > MAX_ENTRIES) {
            w.notes.push_back("more than " + std::to_string(MAX_ENTRIES) +
                              " entries: the rest not read");
            return;
        }
        const fs::path p = it->path();
        const std::string s = shown + p.filename().string();
        std::error_code e;
        fs::file_status st = fs::symlink_status(p, e);
        if (fs::is_symlink(st)) {
            if (!w.follow) {
                w.notes.push_back(printable(s, false) + ": a symbolic link: not followed");
                continue;
            }
            st = fs::status(p, e);
        }
        if (fs::is_directory(st)) {
            if (depth + 1 >= MAX_DEPTH)
                w.notes.push_back(printable(s, false) + ": more than " + std::to_string(MAX_DEPTH) +
                                  " folders deep: not read");
            else
                subs.push_back(p);
        } else if (fs::is_regular_file(st)) {
            w.files.push_back({s, p});
        } else if (e) {
            w.notes.push_back(printable(s, false) + ": cannot be read: " + e.message());
        } else {
            w.notes.push_back(printable(s, false) + ": not a regular file (" + kindOf(st) +
                              "): not read");
        }
    }
    std::sort(subs.begin(), subs.end());
    for (const fs::path& p : subs)
        walk(w, p, shown + p.filename().string() + "/", depth + 1);
}

} // namespace

UnpackLimits submissionUnpackLimits() {
    return {unpackBytes(std::uint64_t{64} << 20), 2000};
}

UnpackLimits classUnpackLimits() {
    return {unpackBytes(std::uint64_t{4} << 30), 100000};
}

bool isArchiveName(const std::string& name) {
    const std::string n = lower(name);
    return endsWith(n, ".zip") || endsWith(n, ".tar") || endsWith(n, ".tar.gz") ||
           endsWith(n, ".tgz");
}

std::vector<SubmissionFile> submissionFiles(const fs::path& dir, bool follow,
                                            const fs::path& scratch,
                                            std::vector<std::string>& notes) {
    Walk w{follow, scratch, notes, {}};
    walk(w, dir, "", 0);
    std::sort(w.files.begin(), w.files.end(),
              [](const SubmissionFile& a, const SubmissionFile& b) { return a.shown < b.shown; });
    return expandArchives(std::move(w.files), scratch, notes);
}

std::vector<SubmissionFile> expandArchives(std::vector<SubmissionFile> files,
                                           const fs::path& scratch,
                                           std::vector<std::string>& notes) {
    Walk w{false, scratch, notes, {}};
    for (const SubmissionFile& f : files) {
        if (isArchiveName(f.shown))
            unpackInto(w, f);
        else
            w.files.push_back(f);
    }
    return w.files;
}

namespace {

enum class Stage { None, Vertex, Fragment };

Stage stageOf(const std::string& shown) {
    const std::string n = lower(shown);
    if (endsWith(n, ".vert"))
        return Stage::Vertex;
    if (endsWith(n, ".frag"))
        return Stage::Fragment;
    return Stage::None;
}

std::string baseName(const std::string& shown) {
    const std::size_t slash = shown.find_last_of("/:");
    return slash == std::string::npos ? shown : shown.substr(slash + 1);
}

std::string folderOf(const std::string& shown) {
    const std::size_t slash = shown.find_last_of("/:");
    return slash == std::string::npos ? "" : shown.substr(0, slash);
}

std::string stemOf(const std::string& shown) {
    const std::string b = baseName(shown);
    return b.substr(0, b.rfind('.'));
}

// Why a file is no candidate at all (hidden, an editor's, macOS's resource fork), or empty.
std::string junk(const std::string& shown) {
    if (("/" + shown).find("/__MACOSX/") != std::string::npos ||
        shown.find(":__MACOSX/") != std::string::npos)
        return "macOS's copy of the file's metadata";
    const std::string b = baseName(shown);
    if (!b.empty() && (b[0] == '.' || b[0] == '#'))
        return "a hidden or an editor's file";
    return "";
}

// Why a name says it is a copy, or empty.
std::string copyName(const std::string& shown) {
    const std::string s = lower(stemOf(shown));
    for (const char* w : {"old", "copia", "copy", "backup", "bak", "orig", "antic", "vell"})
        if (s.find(w) != std::string::npos)
            return std::string("its name says it is a copy (") + w + ")";
    const std::size_t open = s.rfind('(');
    if (open != std::string::npos && endsWith(s, ")") && open + 2 < s.size() &&
        std::all_of(s.begin() + long(open) + 1, s.end() - 1,
                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }))
        return "its name says it is a copy " + s.substr(open);
    return "";
}

struct Candidate {
    const SubmissionFile* file;
    int rank = 0; ///< 0: the student's; 1: a copy by its name; 2: the skeleton's, unchanged
    std::string why;
};

} // namespace

ChosenPair choosePair(const std::vector<SubmissionFile>& files,
                      const std::vector<std::string>& skeletonTexts) {
    ChosenPair c;
    std::vector<Candidate> verts, frags;
    std::vector<std::string> aside;
    for (const SubmissionFile& f : files) {
        const Stage st = stageOf(f.shown);
        if (st == Stage::None)
            continue;
        if (const std::string j = junk(f.shown); !j.empty()) {
            aside.push_back(f.shown + ": " + j);
            continue;
        }
        Candidate k{&f, 0, copyName(f.shown)};
        if (!k.why.empty())
            k.rank = 1;
        if (!skeletonTexts.empty()) {
            try {
                const std::string text = readShaderFile(f.path, false);
                if (std::find(skeletonTexts.begin(), skeletonTexts.end(), text) !=
                    skeletonTexts.end())
                    k = {&f, 2, "the skeleton's, unchanged"};
            } catch (const IoError&) {
            }
        }
        (st == Stage::Vertex ? verts : frags).push_back(k);
    }
    auto count = [](const std::vector<Candidate>& v, const char* what) {
        return std::to_string(v.size()) + " " + what;
    };
    if (verts.empty() || frags.empty() || verts.size() * frags.size() > 400) {
        c.error = "expected one .vert and one .frag, found " + std::to_string(verts.size()) +
                  " and " + std::to_string(frags.size());
        if (!aside.empty())
            c.error += " (left aside: " + aside.front() + (aside.size() > 1 ? ", ..." : "") + ")";
        return c;
    }
    // The best pair: the student's own files first, then one name, then one folder.
    using Score = std::tuple<int, int, int>;
    std::map<Score, std::vector<std::pair<const Candidate*, const Candidate*>>> byScore;
    for (const Candidate& v : verts)
        for (const Candidate& f : frags)
            byScore[{v.rank + f.rank, stemOf(v.file->shown) == stemOf(f.file->shown) ? 0 : 1,
                     folderOf(v.file->shown) == folderOf(f.file->shown) ? 0 : 1}]
                .push_back({&v, &f});
    const auto& [score, best] = *byScore.begin();
    if (std::get<0>(score) == 4) {
        c.error = "both shaders are the skeleton's, unchanged: nothing of the student's to check";
        return c;
    }
    if (best.size() > 1) {
        c.error = "expected one .vert and one .frag, found " + std::to_string(verts.size()) +
                  " and " + std::to_string(frags.size()) + " that cannot be told apart: ";
        for (std::size_t i = 0; i < best.size() && i < 3; ++i)
            c.error +=
                (i ? "; " : "") + best[i].first->file->shown + " + " + best[i].second->file->shown;
        return c;
    }
    const Candidate& v = *best.front().first;
    const Candidate& f = *best.front().second;
    c.vertex = v.file->path;
    c.fragment = f.file->path;
    c.vertexShown = v.file->shown;
    c.fragmentShown = f.file->shown;
    std::vector<std::string> why;
    for (const Candidate* k : {&v, &f})
        if (k->rank == 2)
            why.push_back(k->file->shown + " is the skeleton's, unchanged (the only one)");
    for (const auto* list : {&verts, &frags})
        for (const Candidate& k : *list)
            if (&k != &v && &k != &f)
                why.push_back(k.file->shown + " left aside: " +
                              (k.why.empty() ? std::string("the other pair has one name") : k.why));
    for (const std::string& a : aside)
        why.push_back(a + " left aside");
    const bool plain = verts.size() == 1 && frags.size() == 1 && aside.empty() && v.rank == 0 &&
                       f.rank == 0 && folderOf(v.file->shown).empty();
    if (!plain) {
        c.note = "took " + c.vertexShown + " and " + c.fragmentShown + " (of " +
                 count(verts, ".vert") + " and " + count(frags, ".frag") + ")";
        for (const std::string& w : why)
            c.note += "; " + w;
    }
    return c;
}

std::vector<std::string> readSkeleton(const fs::path& dir) {
    std::vector<std::string> notes;
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw IoError("--skeleton " + printable(dir.string(), false) + ": not a folder");
    const std::vector<SubmissionFile> files = submissionFiles(dir, false, {}, notes);
    std::vector<std::string> texts;
    for (const SubmissionFile& f : files) {
        try {
            texts.push_back(readShaderFile(f.path, false));
        } catch (const IoError&) {
        }
    }
    return texts;
}

} // namespace llum::check
