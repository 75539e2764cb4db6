#include "StudentHelper.h"

#include "CheckInternal.h"

#include "llum/AtomicFile.h"
#include "llum/Error.h"
#include "llum/Names.h"
#include "llum/StudentProgram.h"
#include "llum/Subprocess.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace llum::check {

namespace fs = std::filesystem;

fs::path studentProgram() {
    const fs::path program = io::helperProgram("llum-student", "LLUM_STUDENT",
                                               LLUM_STUDENT_INSTALLED, LLUM_STUDENT_BUILT);
    if (program.empty())
        throw Error("cannot run the student's program: llum-student is not installed beside "
                    "llum (LLUM_STUDENT names it)");
    return program;
}

StudentFiles writeStudentFiles(const std::string& prefix, const ShaderPair& pair,
                               const CheckOptions& options) {
    const PairCopy copy = copyPair(prefix, pair);
    StudentFiles f{copy.dir, copy.vertex, copy.fragment, copy.dir / "options.json"};
    nlohmann::json j;
    j["lightSpace"] = format(options.lightSpace);
    j["lightSpaceGiven"] = options.lightSpaceGiven;
    j["names"] = options.names;
    j["set"] = options.set; // floats as doubles: exact both ways
    // A plain write, as the pair's copy (no fsync: the viewer writes this at every save).
    std::ofstream out(f.options, std::ios::binary);
    out << j.dump();
    if (!out.flush()) {
        std::error_code ec;
        fs::remove_all(f.dir, ec);
        throw IoError("cannot write " + f.options.string());
    }
    return f;
}

CheckOptions readStudentOptions(const fs::path& file) {
    CheckOptions o;
    try {
        const nlohmann::json j = nlohmann::json::parse(readWholeFile(file));
        o.lightSpace = parse<Space>(j.at("lightSpace").get<std::string>()).value_or(Space::World);
        o.lightSpaceGiven = j.at("lightSpaceGiven").get<bool>();
        o.names = j.at("names").get<std::map<std::string, std::string>>();
        o.set = j.at("set").get<std::map<std::string, std::vector<float>>>();
    } catch (const nlohmann::json::exception& e) {
        throw Error("llum-student: " + file.string() + ": not the options llum wrote (" + e.what() +
                    ")");
    }
    return o;
}

std::vector<std::string> studentArguments(const std::string& mode, const std::string& value,
                                          const StudentFiles& files) {
    std::vector<std::string> argv = {studentProgram().string(), mode};
    if (!value.empty())
        argv.push_back(value);
    argv.insert(argv.end(),
                {files.vertex.string(), files.fragment.string(), files.options.string()});
    return argv;
}

} // namespace llum::check
