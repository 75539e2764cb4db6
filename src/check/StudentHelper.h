#pragma once

// The caller's side of `llum-student` (StudentMain.cpp), the helper program the student's
// program runs in outside llum check's probes: where it is, and the files a run of it reads.
#include "llum/check/Check.h"

#include <filesystem>
#include <string>
#include <vector>

namespace llum::check {

struct ShaderPair;

/// The `llum-student` program: LLUM_STUDENT if set; else beside the running program, or in
/// libexec/llum/ beside an installed bin/ (as `llum-import`); else where `cmake --install` puts
/// it; else this build's own. Throws Error when there is none.
std::filesystem::path studentProgram();

/// What one run of `llum-student` reads, in a makeTempDir folder of its own (the caller removes
/// it): the pair's two texts (copyPair: a file saved again meanwhile does not mix in) and the
/// options it is drawn with (studentOptionsJson).
struct StudentFiles {
    std::filesystem::path dir, vertex, fragment, options;
};
StudentFiles writeStudentFiles(const std::string& prefix, const ShaderPair& pair,
                               const CheckOptions& options);
/// The options writeStudentFiles wrote; throws Error.
CheckOptions readStudentOptions(const std::filesystem::path& file);
/// CheckOptions as JSON, all but its paths (outDir, the exercise's file): what a process of
/// llum's own is given (writeStudentFiles, CheckWorker); read back, on an error naming `where`.
std::string studentOptionsJson(const CheckOptions& options);
CheckOptions studentOptionsFromJson(const std::string& text, const std::string& where);

/// `llum-student MODE [VALUE] VERT FRAG OPTIONS`: MODE is --trial (VALUE the size) or --serve.
std::vector<std::string> studentArguments(const std::string& mode, const std::string& value,
                                          const StudentFiles& files);

} // namespace llum::check
