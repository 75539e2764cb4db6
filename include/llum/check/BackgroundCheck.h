#pragma once

#include "llum/check/StudentProgram.h"
#include "llum/core/Scene.h"
#include "llum/io/Subprocess.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace llum::check {

/// One finding of llum check, as its JSON gives it.
struct CheckFinding {
    std::string id, text;
    double confidence = 0.0;
};

/// `llum check --json` on the student's pair in a process of its own (io::Subprocess, of
/// llum itself), so the window never waits for it; polled once a frame.
class BackgroundCheck {
  public:
    /// `llum` is the binary to run (the viewer's own, /proc/self/exe); `arguments` go after
    /// the pair (--names, --set as given to `llum view`).
    BackgroundCheck(std::filesystem::path llum, std::vector<std::string> arguments);
    ~BackgroundCheck();
    BackgroundCheck(const BackgroundCheck&) = delete;
    BackgroundCheck& operator=(const BackgroundCheck&) = delete;

    /// Starts a check of this pair for program generation `generation`, stopping one that runs.
    void start(const std::filesystem::path& vertex, const std::filesystem::path& fragment,
               int generation);
    /// Never blocks: true once the check that was started has finished.
    bool poll();
    bool running() const { return process_ != nullptr; }
    /// The generation the last finished check is of (-1: none yet).
    int generation() const { return doneGeneration_; }
    /// The finished check's JSON object on one line (as `llum check --json` prints it).
    const std::string& json() const { return json_; }
    const std::string& verdict() const { return verdict_; }
    const std::vector<CheckFinding>& findings() const { return findings_; }
    /// The light the shader fixes (no uniform for its position), as llum check read it back:
    /// what the reference must be lit by to be compared with the shader.
    /// Its colour is read back too only with fixedLightColour(); otherwise the shader takes If.
    const std::optional<Light>& fixedLight() const { return fixedLight_; }
    bool fixedLightColour() const { return fixedColour_; }
    /// Where the program evaluates the lighting, as llum check read it in the program
    /// ("per-vertex", "per-fragment"; empty when it could not read it).
    const std::string& stage() const { return stage_; }
    /// The probes that did not pass (fail, timeout, crashed), by id.
    const std::vector<std::string>& failedProbes() const { return failed_; }
    /// The error line of a check that printed no JSON.
    const std::string& error() const { return error_; }
    double seconds() const { return seconds_; } ///< how long the last one took

  private:
    std::filesystem::path llum_;
    std::vector<std::string> arguments_;
    std::filesystem::path out_, err_;
    std::unique_ptr<io::Subprocess> process_;
    int generation_ = -1, doneGeneration_ = -1;
    std::string json_, verdict_, error_, stage_;
    std::vector<CheckFinding> findings_;
    std::vector<std::string> failed_;
    std::optional<Light> fixedLight_;
    bool fixedColour_ = false;
    double seconds_ = 0.0;
};

} // namespace llum::check
