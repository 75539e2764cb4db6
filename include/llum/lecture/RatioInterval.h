#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace llum::lecture {

/// The ratio of two timed things (phong frame / gouraud frame) from paired samples: in each
/// round both are drawn, one right after the other, and the round's ratio is taken, so a
/// change of load that lasts longer than a round cancels. The estimate is the median of the
/// rounds' ratios, and its interval the distribution-free one of order statistics: with n
/// ratios sorted, [x_(k), x_(n+1-k)] holds the true median with probability
/// 1 - 2 P(B <= k - 1), B ~ Binomial(n, 1/2), whatever the ratios' distribution (a loaded
/// machine's frame times have long tails; a mean and a normal interval do not hold there).
struct RatioInterval {
    std::size_t pairs = 0;
    double median = 0.0;
    double low = 0.0, high = 0.0; ///< the interval (the smallest and largest ratio without one)
    double confidence = 0.0;      ///< its exact coverage; below the level asked: too few pairs
};

/// The median of `v` (the mean of the middle two for an even count; 0 for none): of frame
/// times (llum bench, the sweep) and of ratios.
double median(std::vector<double> v);

/// The level of every interval the sweep prints.
constexpr double RATIO_LEVEL = 0.95;
/// A ratio within this fraction of 1 is no difference the lecture answers on. Pairing
/// removes the load's drift within a run, not its effect on the ratio itself: llvmpipe
/// shades fragments on a pool of threads that other processes slow down, and runs the vertex
/// stage on the calling thread, so the same cell's median moved by 10-15% between three runs
/// a minute apart on the shared 2-core machine, more than one run's interval (benchmarks.md).
constexpr double NEGLIGIBLE_DIFFERENCE = 0.15;

/// An interval that reaches within this fraction of a threshold (1 + NEGLIGIBLE_DIFFERENCE or
/// its inverse) touches it: its cell is "borderline", not a verdict. The same cell's bounds
/// moved by up to 5% between runs on the shared machine (benchmarks.md), so a cell that sits
/// at a threshold is borderline in every run instead of "cheaper" in one and "not
/// distinguishable" in the next.
constexpr double BORDERLINE_MARGIN = 0.05;

/// The largest k (1-based) whose interval [x_(k), x_(n+1-k)] covers the median with
/// probability >= level; 0 when even [x_(1), x_(n)] does not (n < 6 at 0.95).
std::size_t medianIntervalRank(std::size_t pairs, double level = RATIO_LEVEL);
/// 1 - 2 P(B <= k - 1), B ~ Binomial(pairs, 1/2): the coverage of ranks k and n + 1 - k.
double medianIntervalCoverage(std::size_t pairs, std::size_t rank);

/// ratios[i] = other[i] / base[i] (the i-th round); both of one size, times above 0.
RatioInterval ratioInterval(const std::vector<double>& baseMs, const std::vector<double>& otherMs,
                            double level = RATIO_LEVEL);

/// True once high / low <= 1 + relativeWidth with an interval at the level (the sweep stops
/// repeating a cell then).
bool isNarrow(const RatioInterval& r, double relativeWidth, double level = RATIO_LEVEL);

enum class CostVerdict {
    Dearer,             ///< the whole interval above 1 + NEGLIGIBLE_DIFFERENCE, clear of it
    Cheaper,            ///< the whole interval below 1 / (1 + NEGLIGIBLE_DIFFERENCE), clear of it
    Borderline,         ///< the interval touches a threshold (BORDERLINE_MARGIN)
    NotDistinguishable, ///< within the negligible difference, or too few pairs for an interval
};

/// What the interval supports, nothing more: the interval [low, high] against the thresholds
/// D = 1 + NEGLIGIBLE_DIFFERENCE and C = 1 / D, each widened to a band by BORDERLINE_MARGIN
/// (D / (1 + m) to D (1 + m)). Clear of both bands: dearer, cheaper or not distinguishable by
/// where it lies; meeting a band (its ends included): borderline.
CostVerdict costVerdict(const RatioInterval& r, double level = RATIO_LEVEL);
/// "dearer", "cheaper", "borderline", "not distinguishable".
const char* toString(CostVerdict v);
/// "1.52 (95% interval 1.48 to 1.57, 31 pairs)".
std::string describeInterval(const RatioInterval& r);

} // namespace llum::lecture
