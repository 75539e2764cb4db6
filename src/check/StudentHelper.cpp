#include "StudentHelper.h"

#include "CheckInternal.h"

#include "llum/check/StudentProgram.h"
#include "llum/core/Error.h"
#include "llum/core/Names.h"
#include "llum/io/AtomicFile.h"
#include "llum/io/Subprocess.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace llum::check {

namespace fs = std::filesystem;

StudentFiles writeStudentFiles(const std::string& prefix, const ShaderPair& pair,
                               const CheckOptions& options) {
    const PairCopy copy = copyPair(prefix, pair);
    StudentFiles f{copy.dir, copy.vertex, copy.fragment, copy.dir / "options.json"};
    // A plain write, as the pair's copy (no fsync: the viewer writes this at every save).
    std::ofstream out(f.options, std::ios::binary);
    out << studentOptionsJson(options);
    if (!out.flush()) {
        std::error_code ec;
        fs::remove_all(f.dir, ec);
        throw IoError("cannot write " + f.options.string());
    }
    return f;
}

std::string studentOptionsJson(const CheckOptions& options) {
    nlohmann::json j;
    j["lightSpace"] = format(options.lightSpace);
    j["lightSpaceGiven"] = options.lightSpaceGiven;
    j["names"] = options.names;
    j["set"] = options.set; // floats as doubles: exact both ways
    j["timeoutSeconds"] = options.timeoutSeconds;
    j["size"] = options.size;
    j["maxDiff"] = options.maxDiff;
    j["maxFraction"] = options.maxFraction;
    j["followSymlinks"] = options.followSymlinks;
    const Exercise& e = options.exercise;
    const Rubric& r = e.rubric;
    j["exercise"] = {{"given", e.given},
                     {"stage", e.stage},
                     {"lights", e.lights},
                     {"specular", e.specular},
                     {"rubric",
                      {{"given", r.given},
                       {"max", r.max},
                       {"maxGiven", r.maxGiven},
                       {"failFraction", r.failFraction},
                       {"errorBlank", r.errorBlank},
                       {"probes", r.probes},
                       {"mistakes", r.mistakes}}}};
    return j.dump();
}

CheckOptions studentOptionsFromJson(const std::string& text, const std::string& where) {
    CheckOptions o;
    try {
        const nlohmann::json j = nlohmann::json::parse(text);
        o.lightSpace = parse<Space>(j.at("lightSpace").get<std::string>()).value_or(Space::World);
        o.lightSpaceGiven = j.at("lightSpaceGiven").get<bool>();
        o.names = j.at("names").get<std::map<std::string, std::string>>();
        o.set = j.at("set").get<std::map<std::string, std::vector<float>>>();
        o.timeoutSeconds = j.at("timeoutSeconds").get<double>();
        o.size = j.at("size").get<int>();
        o.maxDiff = j.at("maxDiff").get<int>();
        o.maxFraction = j.at("maxFraction").get<double>();
        o.followSymlinks = j.at("followSymlinks").get<bool>();
        const nlohmann::json& e = j.at("exercise");
        o.exercise.given = e.at("given").get<bool>();
        o.exercise.stage = e.at("stage").get<std::string>();
        o.exercise.lights = e.at("lights").get<std::vector<std::string>>();
        o.exercise.specular = e.at("specular").get<std::string>();
        const nlohmann::json& r = e.at("rubric");
        Rubric& rubric = o.exercise.rubric;
        rubric.given = r.at("given").get<bool>();
        rubric.max = r.at("max").get<double>();
        rubric.maxGiven = r.at("maxGiven").get<bool>();
        rubric.failFraction = r.at("failFraction").get<double>();
        rubric.errorBlank = r.at("errorBlank").get<bool>();
        rubric.probes = r.at("probes").get<std::map<std::string, double>>();
        rubric.mistakes = r.at("mistakes").get<std::map<std::string, double>>();
    } catch (const nlohmann::json::exception& e) {
        throw Error("llum-student: " + where + ": not the options llum wrote (" + e.what() + ")");
    }
    return o;
}

CheckOptions readStudentOptions(const fs::path& file) {
    return studentOptionsFromJson(readWholeFile(file), file.string());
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
