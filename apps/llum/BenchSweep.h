#pragma once

#include <string>
#include <vector>

namespace llum::cli {

/// `llum bench --sweep`: gouraud vs phong, 1 vs 8 lights, over resolutions and mesh sizes.
struct SweepArgs {
    std::string out = "llum-bench";
    bool quick = false;
    std::vector<int> resolutions; ///< empty: the default sweep's
    long long maxTriangles = 0;   ///< 0: no limit
    int frames = 0;               ///< the fewest rounds per cell; 0: the sweep's default
    double budgetSeconds = 0.0;   ///< per cell; 0: the sweep's default
};

int runBenchSweep(const SweepArgs& args);

} // namespace llum::cli
