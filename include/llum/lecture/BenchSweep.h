#pragma once

#include "llum/lecture/Sweep.h"

#include <string>
#include <vector>

namespace llum::lecture {

/// `llum bench --sweep`'s options: gouraud vs phong, 1 vs 8 lights, over resolutions and mesh
/// sizes.
struct SweepArgs {
    std::string out = "llum-bench";
    bool quick = false;
    std::vector<int> resolutions; ///< empty: the default sweep's
    long long maxTriangles = 0;   ///< 0: no limit
    int frames = 0;               ///< the fewest rounds per cell; 0: the sweep's default
    double budgetSeconds = 0.0;   ///< per cell; 0: the sweep's default
};

/// The sweep the options ask for. Throws UsageError for a resolution outside 1..8192 or a
/// --max-triangles that leaves no mesh.
SweepConfig sweepConfig(const SweepArgs& args);

/// The table's header and one row of it, as the sweep prints them (each with its newline).
std::string sweepHeader();
std::string sweepRowLine(const SweepRow& row);

/// Runs the sweep on a GlRenderer, printing the device, the table as it goes and the
/// crossovers on stdout, and writes sweep.csv, sweep.svg and sweep.png into args.out. Throws
/// IoError when the folder cannot be made.
int runBenchSweep(const SweepArgs& args);

} // namespace llum::lecture
