#pragma once
// A class's submissions as Moodle hands them over (docs/teachers.md): the names it gives
// folders and files, the files inside a submission (subfolders, archives), and the one pair
// of shaders among them that is checked.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace llum::check {

/// A name as Moodle's "Download all submissions" writes it,
/// `^(.+)_(\d+)_assignsubmission_(file|onlinetext)_?(/.*|_.*)?$`: `<Full name>_<id>_...` (4.1+),
/// with a trailing `_` (3.1-4.0), `Participant_<id>_...` (blind marking), `<group>_<id>_...`
/// (team submissions), and flat, `<prefix>_assignsubmission_file_<filename>`.
struct MoodleName {
    bool matched = false;
    std::string name;   ///< the full name, "Participant" or the group's name
    std::string id;     ///< the participant (or group) id: digits
    std::string plugin; ///< "file" or "onlinetext"
    std::string rest;   ///< what follows the prefix, without its first `_` or `/`: a file's name
};
/// Parses `s`; `matched` false when it is no Moodle name. Linear in the name's length.
MoodleName parseMoodleName(const std::string& s);

/// One file of a submission: as the teacher should read its name, and where it is.
struct SubmissionFile {
    std::string shown; ///< relative to the submission, an archive's files as `a.zip:x/y.frag`
    std::filesystem::path path;
};

/// The limits on what one archive may unpack to.
struct UnpackLimits {
    std::uint64_t bytes = 0;   ///< all files together
    std::uint64_t entries = 0; ///< entries of any kind
};
/// A submission's archive: 64 MiB and 2,000 entries (LLUM_CHECK_UNPACK_MB sets the bytes).
UnpackLimits submissionUnpackLimits();
/// The class's own download: 4 GiB and 100,000 entries (LLUM_CHECK_UNPACK_MB too).
UnpackLimits classUnpackLimits();

/// Whether this llum was built with libarchive (LLUM_WITH_LIBARCHIVE) and can unpack archives.
bool canUnpackArchives();
/// .zip, .tar, .tar.gz, .tgz (case-insensitive).
bool isArchiveName(const std::string& name);
/// Unpacks `archive` (a regular file, opened without following a symbolic link) into `into`,
/// a new empty folder of llum's own: regular files and folders only, each at a path inside
/// `into` (an entry with `..`, an absolute path or a name too long is left out and named in
/// `notes`, as are links, devices, an entry twice and one that cannot be read). Throws
/// IoError naming the archive when it cannot be read or passes `limits` (what it unpacked
/// until then stays: the caller removes `into`).
void unpackArchive(const std::filesystem::path& archive, const std::filesystem::path& into,
                   const UnpackLimits& limits, std::vector<std::string>& notes);

/// The files of a submission folder, its subfolders' too (8 deep, 4,000 entries at most),
/// following no symbolic link unless `follow` (a link left out is named in `notes`); each
/// archive in it unpacked under `scratch` (when not empty and canUnpackArchives) and its files
/// added. Never throws for the submission's content: what cannot be read is a note.
std::vector<SubmissionFile> submissionFiles(const std::filesystem::path& dir, bool follow,
                                            const std::filesystem::path& scratch,
                                            std::vector<std::string>& notes);
/// A flat download's files of one submission (already known), each archive among them
/// unpacked as submissionFiles does.
std::vector<SubmissionFile> expandArchives(std::vector<SubmissionFile> files,
                                           const std::filesystem::path& scratch,
                                           std::vector<std::string>& notes);

/// The pair chosen among a submission's files.
struct ChosenPair {
    std::filesystem::path vertex, fragment;
    std::string vertexShown, fragmentShown;
    /// Why no pair could be chosen (empty when one was), for the row: "no .frag", "two pairs
    /// that cannot be told apart: ...", "both shaders are the skeleton's, unchanged".
    std::string error;
    /// Which pair was taken and why, when there was a choice; empty for the plain case.
    std::string note;
};
/// Chooses the pair: .vert and .frag files that are not hidden or an editor's (`.x.vert`,
/// `__MACOSX/`), preferring files whose name does not say they are a copy (old, copia, copy,
/// backup, bak, orig, `(1)`) and that are not a file of the skeleton unchanged
/// (`skeletonTexts`: the skeleton's files' bytes), then a pair with one name (phong.vert and
/// phong.frag), then one in one folder. Never throws.
ChosenPair choosePair(const std::vector<SubmissionFile>& files,
                      const std::vector<std::string>& skeletonTexts);

/// The bytes of each regular file under `dir` (--skeleton), 8 deep, 1 MiB each at most.
/// Throws IoError when `dir` cannot be read.
std::vector<std::string> readSkeleton(const std::filesystem::path& dir);

} // namespace llum::check
