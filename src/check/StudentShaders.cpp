#include "llum/check/StudentShaders.h"

#include "llum/core/Error.h"

#include <algorithm>
#include <cstdio>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

// The trial draws llum check's first probe at this size: every fragment runs the program's
// paths, in a few milliseconds for a good one.
constexpr int TRIAL_SIZE = 64;

std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f s", s);
    return text;
}

} // namespace

StudentShaders::StudentShaders(CheckOptions options, fs::path llum,
                               std::vector<std::string> arguments)
    : options_(std::move(options)), llum_(std::move(llum)), arguments_(std::move(arguments)) {}

StudentShaders::~StudentShaders() = default;

StudentShaders::Stamp StudentShaders::stamp(const fs::path& p) {
    std::error_code ec;
    Stamp s;
    s.time = fs::last_write_time(p, ec);
    s.exists = !ec;
    if (s.exists)
        s.size = fs::file_size(p, ec);
    return s;
}

void StudentShaders::open(const fs::path& vertex, const fs::path& fragment) {
    vertex_ = vertex;
    fragment_ = fragment;
    vertexStamp_ = stamp(vertex);
    fragmentStamp_ = stamp(fragment);
    trial_.reset();
    reload();
}

void StudentShaders::reload() {
    pending_ = active();
    settling_ = false;
    fromChange_ = false;
}

void StudentShaders::fail(const std::string& error, const std::string& line) {
    error_ = error;
    status_ = "yours: " + line + (server_ ? " (the last good program keeps drawing)" : "");
}

void StudentShaders::update() {
    if (!active())
        return;
    if (server_ && server_->failed()) {
        const std::string why = server_->error();
        server_.reset();
        fail("yours: " + why, why + " (its last image stays: save or reload to try again)");
    }
    const Stamp v = stamp(vertex_), f = stamp(fragment_);
    const auto now = std::chrono::steady_clock::now();
    if (v != vertexStamp_ || f != fragmentStamp_) {
        vertexStamp_ = v;
        fragmentStamp_ = f;
        ++changes_;
        fromChange_ = true;
        changedAt_ = std::max(v.time, f.time);
        settling_ = true;
        lastChange_ = now;
    }
    if (settling_) {
        // Judged only once the files have kept still: a half-saved file is no version.
        const bool empty = (v.exists && v.size == 0) || (f.exists && f.size == 0);
        const double still = std::chrono::duration<double>(now - lastChange_).count();
        if (still < (empty ? EMPTY_SAVE_SETTLE_SECONDS : SAVE_SETTLE_SECONDS))
            return;
        settling_ = false;
        pending_ = true;
    }
    if (pending_) {
        pending_ = false;
        trial_.reset(); // a newer version: the one being tried is stale
        candidate_.reset();
        try {
            const ShaderPair pair = check::readShaderPair(vertex_, fragment_);
            try {
                candidate_ = std::make_unique<StudentProgram>(pair, options_);
            } catch (const GlError& e) {
                fail(check::compileErrorSummary(e.what(), pair),
                     "does not compile or link: see the error below");
                return;
            }
            trial_ = std::make_unique<TrialRender>(pair, options_, TRIAL_SIZE);
            candidatePair_ = pair;
        } catch (const Error& e) {
            candidate_.reset();
            fail(e.what(), e.what());
            return;
        }
        error_.clear();
        status_ = "yours: trying " + vertex_.string() + " + " + fragment_.string();
    }
    if (!trial_)
        return;
    switch (trial_->poll(TRIAL_SECONDS)) {
    case TrialRender::State::Running:
        return;
    case TrialRender::State::TimedOut:
    case TrialRender::State::Failed:
        fail("yours: " + trial_->error(), trial_->error());
        candidate_.reset();
        break;
    case TrialRender::State::Rendered:
        candidate_.reset(); // compiled here for its errors only: its own process draws it
        try {
            server_ = std::make_unique<StudentServer>(candidatePair_, options_);
        } catch (const Error& e) {
            fail(e.what(), e.what());
            break;
        }
        ++generation_;
        drawnPair_ = candidatePair_;
        drawnNames_ = vertex_.filename().string() + " + " + fragment_.filename().string();
        error_.clear();
        status_ = "yours: " + vertex_.string() + " + " + fragment_.string() + " compiled";
        if (fromChange_) {
            latency_ = std::chrono::duration<double>(fs::file_time_type::clock::now() - changedAt_)
                           .count();
            status_ += ", " + seconds(*latency_) + " after the change on disk";
        }
        break;
    }
    trial_.reset();
}

} // namespace llum::check
