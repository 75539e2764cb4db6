#include "llum/lecture/RatioInterval.h"

#include "llum/core/Assert.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace llum::lecture {

namespace {

// P(B <= k), B ~ Binomial(n, 1/2), summed in logarithms: 2^-n underflows past n = 1074.
double binomialHalfCdf(std::size_t n, std::size_t k) {
    double p = 0.0;
    const double logHalfN = -double(n) * std::log(2.0);
    for (std::size_t i = 0; i <= k && i <= n; ++i)
        p += std::exp(std::lgamma(double(n) + 1.0) - std::lgamma(double(i) + 1.0) -
                      std::lgamma(double(n - i) + 1.0) + logHalfN);
    return std::min(p, 1.0);
}

} // namespace

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double medianIntervalCoverage(std::size_t pairs, std::size_t rank) {
    if (rank == 0 || 2 * rank > pairs + 1)
        return 0.0;
    return 1.0 - 2.0 * binomialHalfCdf(pairs, rank - 1);
}

std::size_t medianIntervalRank(std::size_t pairs, double level) {
    std::size_t k = 0;
    while (2 * (k + 1) <= pairs + 1 && medianIntervalCoverage(pairs, k + 1) >= level)
        ++k;
    return k;
}

RatioInterval ratioInterval(const std::vector<double>& baseMs, const std::vector<double>& otherMs,
                            double level) {
    LLUM_ASSERT(baseMs.size() == otherMs.size(),
                "lecture::ratioInterval(): the samples are not paired");
    RatioInterval r;
    r.pairs = baseMs.size();
    if (r.pairs == 0)
        return r;
    std::vector<double> ratios(r.pairs);
    for (std::size_t i = 0; i < r.pairs; ++i)
        ratios[i] = otherMs[i] / std::max(baseMs[i], 1e-9);
    std::sort(ratios.begin(), ratios.end());
    const std::size_t n = r.pairs;
    r.median = median(ratios);
    const std::size_t k = std::max<std::size_t>(medianIntervalRank(n, level), 1);
    r.low = ratios[k - 1];
    r.high = ratios[n - k];
    r.confidence = medianIntervalCoverage(n, k);
    return r;
}

bool isNarrow(const RatioInterval& r, double relativeWidth, double level) {
    return r.confidence >= level && r.low > 0.0 && r.high <= r.low * (1.0 + relativeWidth);
}

CostVerdict costVerdict(const RatioInterval& r, double level) {
    if (r.confidence < level)
        return CostVerdict::NotDistinguishable;
    const double dearer = 1.0 + NEGLIGIBLE_DIFFERENCE, cheaper = 1.0 / dearer;
    const double widen = 1.0 + BORDERLINE_MARGIN;
    const auto touches = [&r, widen](double threshold) {
        return r.low <= threshold * widen && r.high >= threshold / widen;
    };
    if (touches(dearer) || touches(cheaper))
        return CostVerdict::Borderline;
    if (r.low > dearer)
        return CostVerdict::Dearer;
    if (r.high < cheaper)
        return CostVerdict::Cheaper;
    return CostVerdict::NotDistinguishable;
}

const char* toString(CostVerdict v) {
    switch (v) {
    case CostVerdict::Dearer:
        return "dearer";
    case CostVerdict::Cheaper:
        return "cheaper";
    case CostVerdict::Borderline:
        return "borderline";
    case CostVerdict::NotDistinguishable:
        break;
    }
    return "not distinguishable";
}

std::string describeInterval(const RatioInterval& r) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.2f (%.0f%% interval %.2f to %.2f, %zu pairs)", r.median,
                  std::floor(r.confidence * 100.0), r.low, r.high, r.pairs);
    return buf;
}

} // namespace llum::lecture
