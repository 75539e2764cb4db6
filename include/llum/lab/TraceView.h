#pragma once

// llum_lab: the trace of the student's program at a pixel (`llum explain --shaders`'s text) as
// the inspector shows it: first what to look at without scrolling (the first departure from
// the reference with the source line above it, and whether the trace is the drawn pixel), then
// every line with its kind, which the front end colours.
#include <optional>
#include <string>
#include <vector>

namespace llum::lab {

struct TraceLine {
    enum Kind {
        Plain,
        Departure, ///< marked >>>: where the student's value first leaves the reference's
        Match,     ///< "matches the drawn pixel"
        Mismatch,  ///< "does NOT match", or a "yours: " line (why there is no trace)
        Value      ///< a value under its source line ("      | ...")
    };
    Kind kind = Plain;
    std::string text;
};

struct TraceView {
    bool departure = false;            ///< the trace has a line marked >>>
    std::optional<std::string> before; ///< the source line above it (with its values)
    std::string departureLine;
    std::vector<TraceLine> verdicts; ///< the lines that say whether it matches the drawn pixel
    bool separated = false;          ///< the summary above is set apart from the lines
    std::vector<TraceLine> lines;    ///< every line of the trace
};

TraceView traceView(const std::string& trace);

} // namespace llum::lab
