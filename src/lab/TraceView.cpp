#include "llum/lab/TraceView.h"

namespace llum::lab {

namespace {

TraceLine::Kind kindOf(const std::string& line) {
    if (line.find(">>>") != std::string::npos)
        return TraceLine::Departure;
    if (line.find("matches the drawn pixel") != std::string::npos)
        return TraceLine::Match;
    if (line.find("does NOT match") != std::string::npos || line.rfind("yours: ", 0) == 0)
        return TraceLine::Mismatch;
    if (line.rfind("      |", 0) == 0)
        return TraceLine::Value;
    return TraceLine::Plain;
}

} // namespace

TraceView traceView(const std::string& trace) {
    TraceView t;
    const std::size_t mark = trace.find("  >>> |");
    if (mark != std::string::npos) {
        // The start of the line before the one at `line` (a line's start), or 0.
        auto previous = [&](std::size_t line) {
            const std::size_t nl = line < 2 ? std::string::npos : trace.rfind('\n', line - 2);
            return nl == std::string::npos ? std::size_t(0) : nl + 1;
        };
        std::size_t from = previous(mark);
        while (from > 0 && trace.compare(from, 7, "      |") == 0) // values: up to their line
            from = previous(from);
        const std::size_t end = trace.find('\n', mark);
        t.departure = true;
        if (mark > from) // without its line end
            t.before = trace.substr(from, mark - from - 1);
        t.departureLine = trace.substr(mark, end - mark);
    }
    for (const char* verdict : {"matches the drawn pixel", "does NOT match"}) {
        const std::size_t v = trace.find(verdict);
        if (v == std::string::npos)
            continue;
        const std::size_t from = trace.rfind('\n', v), end = trace.find('\n', v);
        const std::size_t b = from == std::string::npos ? 0 : from + 1;
        t.verdicts.push_back({verdict[0] == 'm' ? TraceLine::Match : TraceLine::Mismatch,
                              trace.substr(b, end == std::string::npos ? end : end - b)});
    }
    t.separated = mark != std::string::npos || trace.find("match") != std::string::npos;
    std::size_t at = 0;
    while (at < trace.size()) {
        std::size_t end = trace.find('\n', at);
        if (end == std::string::npos)
            end = trace.size();
        std::string line = trace.substr(at, end - at);
        at = end + 1;
        const TraceLine::Kind kind = kindOf(line);
        t.lines.push_back({kind, std::move(line)});
    }
    return t;
}

} // namespace llum::lab
