#include "BackgroundCheck.h"

#include "llum/AtomicFile.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace llum::viewer {

namespace fs = std::filesystem;

namespace {

constexpr int CHECK_NICENESS = 10;

} // namespace

BackgroundCheck::BackgroundCheck(fs::path llum, std::vector<std::string> arguments)
    : llum_(std::move(llum)), arguments_(std::move(arguments)) {
    const std::string base = "llum-view-check-" + std::to_string(getpid());
    out_ = fs::temp_directory_path() / (base + ".json");
    err_ = fs::temp_directory_path() / (base + ".err");
}

BackgroundCheck::~BackgroundCheck() {
    process_.reset();
    std::error_code ec;
    fs::remove(out_, ec);
    fs::remove(err_, ec);
}

void BackgroundCheck::start(const fs::path& vertex, const fs::path& fragment, int generation) {
    process_.reset(); // a check of an older version is of no use
    std::vector<std::string> argv = {llum_.string(), "check", "--json", vertex.string(),
                                     fragment.string()};
    argv.insert(argv.end(), arguments_.begin(), arguments_.end());
    // Below the window's priority: on a machine of few cores the frame rate stays.
    process_ = std::make_unique<check::Spawned>(argv, out_, err_, CHECK_NICENESS);
    generation_ = generation;
}

bool BackgroundCheck::poll() {
    if (!process_ || !process_->poll())
        return false;
    seconds_ = process_->seconds();
    process_.reset();
    doneGeneration_ = generation_;
    json_.clear();
    verdict_.clear();
    error_.clear();
    findings_.clear();
    failed_.clear();
    fixedLight_.reset();
    try {
        const nlohmann::json j = nlohmann::json::parse(readWholeFile(out_));
        json_ = j.dump();
        verdict_ = j.value("verdict", "");
        for (const nlohmann::json& d : j.at("diagnoses"))
            findings_.push_back(
                {d.value("id", ""), d.value("text", ""), d.value("confidence", 0.0)});
        if (j.contains("fixed_light")) {
            const nlohmann::json& f = j["fixed_light"];
            Light l;
            l.directional = f.value("kind", "") == "directional";
            const nlohmann::json& at = f.at(l.directional ? "direction" : "position");
            const glm::vec3 v(at[0].get<float>(), at[1].get<float>(), at[2].get<float>());
            (l.directional ? l.direction : l.position) = v;
            l.space = f.value("space", "") == "SCA" ? Space::World : Space::Eye;
            fixedColour_ = f.contains("color");
            if (fixedColour_)
                l.color = {f["color"][0].get<float>(), f["color"][1].get<float>(),
                           f["color"][2].get<float>()};
            fixedLight_ = l;
        }
        for (const nlohmann::json& p : j.at("probes")) {
            const std::string status = p.value("status", "");
            if (status == "fail" || status == "timeout" || status == "crashed")
                failed_.push_back(p.value("probe", ""));
        }
    } catch (const std::exception&) {
        std::string e = readWholeFile(err_);
        while (!e.empty() && e.back() == '\n')
            e.pop_back();
        error_ = e.empty() ? "llum check printed no report" : e;
        verdict_ = "error";
    }
    return true;
}

} // namespace llum::viewer
