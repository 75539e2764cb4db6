#include "llum/check/BackgroundCheck.h"

#include "llum/check/Check.h"
#include "llum/io/AtomicFile.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace llum::check {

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
    io::Subprocess::Spec spec;
    spec.argv = std::move(argv);
    spec.out = io::Subprocess::Stream::File;
    spec.outFile = out_;
    spec.errFile = err_;
    spec.niceness = CHECK_NICENESS;
    process_ = std::make_unique<io::Subprocess>(spec);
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
    stage_.clear();
    findings_.clear();
    failed_.clear();
    fixedLight_.reset();
    try {
        const std::string text = readWholeFile(out_);
        const check::CheckReport r = check::readJsonReport(text, out_.string());
        json_ = nlohmann::json::parse(text).dump(); // one line
        verdict_ = check::verdict(r);
        stage_ = r.program.stage;
        for (const check::Diagnosis& d : r.diagnoses)
            findings_.push_back({d.id, d.text, d.confidence});
        if (const check::FixedLight& f = r.fixedLight; f.fitted) {
            Light l;
            l.directional = f.directional;
            (l.directional ? l.direction : l.position) = {f.position[0], f.position[1],
                                                          f.position[2]};
            l.space = f.world ? Space::World : Space::Eye;
            fixedColour_ = f.colorFitted;
            if (fixedColour_)
                l.color = {f.color[0], f.color[1], f.color[2]};
            fixedLight_ = l;
        }
        for (const check::ProbeResult& p : r.probes)
            if (p.status == check::ProbeStatus::Fail || p.status == check::ProbeStatus::Timeout ||
                p.status == check::ProbeStatus::Crashed)
                failed_.push_back(p.probe);
    } catch (const std::exception&) {
        std::string e = readWholeFile(err_);
        while (!e.empty() && e.back() == '\n')
            e.pop_back();
        error_ = e.empty() ? "llum check printed no report" : e;
        verdict_ = "error";
    }
    return true;
}

} // namespace llum::check
