// llum check's jobs in the page (CheckInternal.h's runInChildren): natively each runs in a
// child process with its own EGL context, killed when it outlives its limit; a page has no
// processes, so each job runs here, in order, on the WebGL2 context the caller made current
// (web/src/InPageCheck.cpp). A draw cannot be stopped once it started: the student's loops are
// capped instead (pageSource), and a draw that took longer than the limit is a timeout,
// as natively.

#include "CheckInternal.h"

#include "llum/glsl/GlslEs.h"
#include "llum/glsl/LoopGuard.h"

#include <emscripten/em_asm.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <regex>

namespace llum::check {

namespace {

// The turns of all its loops one vertex or fragment may take (as the page's own pair:
// web/src/StudentPair.cpp).
constexpr int LOOP_LIMIT = 256;

bool lost() {
    const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE c = emscripten_webgl_get_current_context();
    return c != 0 && emscripten_is_webgl_context_lost(c);
}

bool isEs(const std::string& text) {
    const std::size_t v = text.find("#version");
    return v != std::string::npos && text.compare(v, 15, "#version 300 es") == 0;
}

glsl::EsTranslation translated(const std::string& text, bool vertex) {
    return glsl::toGlslEs(text, vertex ? glsl::EsStage::Vertex : glsl::EsStage::Fragment);
}

std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", s);
    return text;
}

// GLSL ES 3.00 wants every colour output located once one is (`layout(location = N)`), where
// GLSL 3.30 puts an unlocated one at 0: the student's own output beside the trace's outputs
// (locations 1 and up) gets its 0 on its own line.
std::string locateOutput(const std::string& text) {
    static const std::regex LOCATED(R"(layout\s*\(\s*location)");
    static const std::regex UNLOCATED(
        R"((^|\n)([ \t]*)(out\s+((highp|mediump|lowp)\s+)?\w+\s+\w+\s*;))");
    if (!std::regex_search(text, LOCATED))
        return text;
    return std::regex_replace(text, UNLOCATED, "$1$2layout(location = 0) $3",
                              std::regex_constants::format_first_only);
}

// A job's times, for measuring the page (docs/web.md): pushed to window.llumJobTimes where
// the page's caller made it an array (nothing otherwise).
void report(const ChildJob& job, double setupMs, double drawMs, double slowestMs) {
    EM_ASM(
        {
            if (Array.isArray(globalThis.llumJobTimes))
                globalThis.llumJobTimes.push(
                    {own : !!$0, images : $1, setupMs : $2, drawMs : $3, slowestMs : $4});
        },
        job.own, job.count, setupMs, drawMs, slowestMs);
}

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

} // namespace

ProgramSource pageSource(const ProgramSource& source) {
    ProgramSource out = source;
    for (bool vertex : {true, false}) {
        auto& pieces = vertex ? out.vertex : out.fragment;
        if (pieces.empty() || isEs(pieces.front().second))
            continue;
        // The student's stage is its first piece (the version line's); the others follow it.
        auto& [name, text] = pieces.front();
        const glsl::EsTranslation t = translated(text, vertex);
        if (!t.ok)
            throw GlError(name + ":" + std::to_string(t.line) +
                          ": cannot be translated to WebGL2's GLSL ES 3.00: " + t.why);
        text = glsl::guardLoops(vertex ? t.text : locateOutput(t.text), LOOP_LIMIT).text;
    }
    return out;
}

std::string pageLog(const std::string& log, const ProgramSource& source) {
    std::string out = log;
    for (bool vertex : {true, false}) {
        const auto& pieces = vertex ? source.vertex : source.fragment;
        if (pieces.empty() || isEs(pieces.front().second))
            continue;
        const glsl::EsTranslation t = translated(pieces.front().second, vertex);
        if (!t.ok)
            continue;
        // gl::Program names each line "piece:N", N the translation's.
        const std::string& name = pieces.front().first;
        const std::regex at(
            "\\b" + std::regex_replace(name, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
            R"(:(\d+))");
        std::string mapped;
        std::size_t cursor = 0;
        for (std::sregex_iterator it(out.begin(), out.end(), at), end; it != end; ++it) {
            const std::smatch& m = *it;
            mapped.append(out, cursor, std::size_t(m.position(0)) - cursor);
            const long line = std::stol(m[1]);
            const long mine = line > 0 && std::size_t(line) < t.lineOf.size()
                                  ? t.lineOf[std::size_t(line)]
                                  : line;
            mapped += name + ":" + std::to_string(mine);
            cursor = std::size_t(m.position(0) + m.length(0));
        }
        mapped.append(out, cursor, std::string::npos);
        out = std::move(mapped);
    }
    return out;
}

ChildOutcome runInChildren(const ChildJob& job, double timeoutSeconds) {
    using Clock = std::chrono::steady_clock;
    ChildOutcome out;
    out.images.resize(std::size_t(job.count));
    const auto stopAll = [&](int from, ProbeStatus status, const std::string& reason) {
        for (int i = from; i < job.count; ++i)
            out.images[std::size_t(i)] = {status, reason, {}};
    };
    const std::string lostText = "the browser lost the WebGL2 context (a draw that ran too long?)";
    const auto setupStart = Clock::now();
    try {
        if (job.setup)
            out.setupError = job.setup();
        if (out.setupError.empty() && lost())
            out.setupError = lostText;
        if (!out.setupError.empty()) {
            stopAll(0, ProbeStatus::Crashed, out.setupError);
            return out;
        }
        if (job.describe)
            out.description = job.describe();
    } catch (const std::exception& e) {
        out.setupError = e.what();
        stopAll(0, ProbeStatus::Crashed, out.setupError);
        return out;
    }
    const double setupMs = msSince(setupStart);
    double drawMs = 0.0, slowestMs = 0.0;
    int timeouts = 0;
    for (int i = 0; i < job.count; ++i) {
        ChildImage& c = out.images[std::size_t(i)];
        const auto start = Clock::now();
        try {
            c.image = job.draw(i);
        } catch (const std::exception& e) {
            c = {ProbeStatus::Crashed, e.what(), {}};
        }
        const double took = std::chrono::duration<double>(Clock::now() - start).count();
        drawMs += 1000.0 * took;
        slowestMs = std::max(slowestMs, 1000.0 * took);
        if (lost()) {
            stopAll(i, ProbeStatus::Timeout, lostText);
            break;
        }
        if (!job.own && took > timeoutSeconds) {
            c = {ProbeStatus::Timeout,
                 "timed out: the image took " + seconds(took) + " s, more than " +
                     seconds(timeoutSeconds) +
                     " s (on the page each vertex and fragment stops after " +
                     std::to_string(LOOP_LIMIT) + " turns of its loops)",
                 {}};
            if (job.maxTimeouts > 0 && ++timeouts >= job.maxTimeouts) {
                stopAll(i + 1, ProbeStatus::Timeout,
                        "not drawn: an earlier render of this program timed out");
                break;
            }
        }
    }
    report(job, setupMs, drawMs, slowestMs);
    return out;
}

} // namespace llum::check
