// The verdicts of `llum experiment cost` and `llum bench --sweep` from timing samples alone:
// the median of paired ratios, its order-statistic interval, and what the interval supports.
// Every rank and coverage below is worked out by hand from Binomial(n, 1/2).
#include "llum/lecture/RatioInterval.h"

#include <gtest/gtest.h>

#include <vector>

using namespace llum::lecture;

namespace {

// Gouraud frames that vary (a loaded machine), and phong frames at the given ratio to each.
struct Paired {
    std::vector<double> gouraud, phong;
};

Paired paired(const std::vector<double>& ratios) {
    const double gouraudMs[] = {2, 4, 1, 3, 5, 2, 4, 1, 2, 3, 6, 1, 2, 5, 3, 2, 4, 1, 2, 3};
    Paired p;
    for (std::size_t i = 0; i < ratios.size(); ++i) {
        p.gouraud.push_back(gouraudMs[i % 20]);
        p.phong.push_back(gouraudMs[i % 20] * ratios[i]);
    }
    return p;
}

} // namespace

TEST(RatioInterval, RanksAndCoverageOfTheMediansOrderStatisticInterval) {
    // n = 5: even [x_(1), x_(5)] covers with 1 - 2/32 = 0.9375 < 0.95: no interval.
    EXPECT_EQ(medianIntervalRank(5), 0u);
    EXPECT_DOUBLE_EQ(medianIntervalCoverage(5, 1), 1.0 - 2.0 / 32.0);
    // n = 6: [x_(1), x_(6)], 1 - 2/64.
    EXPECT_EQ(medianIntervalRank(6), 1u);
    EXPECT_DOUBLE_EQ(medianIntervalCoverage(6, 1), 1.0 - 2.0 / 64.0);
    // n = 8: P(B <= 1) = 9/256 = 0.035 > 0.025, so k = 1 still.
    EXPECT_EQ(medianIntervalRank(8), 1u);
    // n = 9: P(B <= 1) = 10/512 = 0.0195 <= 0.025, P(B <= 2) = 46/512 > 0.025: k = 2.
    EXPECT_EQ(medianIntervalRank(9), 2u);
    EXPECT_DOUBLE_EQ(medianIntervalCoverage(9, 2), 1.0 - 20.0 / 512.0);
    // n = 20: P(B <= 5) = (1 + 20 + 190 + 1140 + 4845 + 15504) / 2^20 = 21700 / 1048576
    // = 0.0207; P(B <= 6) = 60460 / 1048576 = 0.0577: k = 6.
    EXPECT_EQ(medianIntervalRank(20), 6u);
    EXPECT_NEAR(medianIntervalCoverage(20, 6), 1.0 - 2.0 * 21700.0 / 1048576.0, 1e-12);
    // A rank past the middle has no interval.
    EXPECT_EQ(medianIntervalCoverage(9, 6), 0.0);
    // Many pairs do not underflow: about 1.96 sqrt(n) / 2 ranks either side of the middle.
    const std::size_t k = medianIntervalRank(2000);
    EXPECT_GE(k, 955u);
    EXPECT_LE(k, 958u);
}

TEST(RatioInterval, TheMedianOfPairedRatiosAndItsInterval) {
    // 9 rounds; sorted ratios 1.1 1.2 1.3 1.4 1.5 1.6 1.7 1.8 1.9: median x_(5) = 1.5,
    // k = 2: [x_(2), x_(8)] = [1.2, 1.8].
    const Paired p = paired({1.5, 1.2, 1.9, 1.4, 1.3, 1.6, 1.1, 1.8, 1.7});
    const RatioInterval r = ratioInterval(p.gouraud, p.phong);
    EXPECT_EQ(r.pairs, 9u);
    EXPECT_DOUBLE_EQ(r.median, 1.5);
    EXPECT_DOUBLE_EQ(r.low, 1.2);
    EXPECT_DOUBLE_EQ(r.high, 1.8);
    EXPECT_DOUBLE_EQ(r.confidence, 1.0 - 20.0 / 512.0);
    // Its bottom, 1.20, is within 5% of 1.15 (below 1.2075): borderline, not dearer.
    EXPECT_EQ(costVerdict(r), CostVerdict::Borderline);
    EXPECT_EQ(describeInterval(r), "1.50 (96% interval 1.20 to 1.80, 9 pairs)");
    EXPECT_FALSE(isNarrow(r, 0.06)); // 1.8 / 1.2 = 1.5
    // A frame stalled by another process (a round at 100x) moves neither bound.
    const Paired stalled = paired({1.5, 1.2, 100.0, 1.4, 1.3, 1.6, 1.1, 1.8, 1.7});
    const RatioInterval s = ratioInterval(stalled.gouraud, stalled.phong);
    EXPECT_DOUBLE_EQ(s.median, 1.5);
    EXPECT_DOUBLE_EQ(s.low, 1.2);
    EXPECT_DOUBLE_EQ(s.high, 1.8);
}

TEST(RatioInterval, AnEvenCountTakesTheMiddlePairsMean) {
    // 20 rounds at 1.01, 1.02, ..., 1.20 (gouraud 1 ms each, so the ratios are exact):
    // median (x_(10) + x_(11)) / 2 = 1.105; k = 6: [x_(6), x_(15)] = [1.06, 1.15].
    std::vector<double> g(20, 1.0), p;
    for (int i = 20; i >= 1; --i) // in any order
        p.push_back(1.0 + 0.01 * i);
    const RatioInterval r = ratioInterval(g, p);
    EXPECT_DOUBLE_EQ(r.median, 1.105);
    EXPECT_DOUBLE_EQ(r.low, 1.06);
    EXPECT_DOUBLE_EQ(r.high, 1.15);
    // 6% to 15% dearer: its top reaches 1.15, the threshold itself: borderline.
    EXPECT_EQ(costVerdict(r), CostVerdict::Borderline);
    EXPECT_FALSE(isNarrow(r, 0.06)); // 1.15 / 1.06 = 1.085
    EXPECT_TRUE(isNarrow(r, 0.09));
}

TEST(RatioInterval, AVerdictOnlyWhereTheIntervalSupportsIt) {
    // The interval holds 1: no difference shown, whatever the median says.
    EXPECT_EQ(costVerdict({31, 1.01, 0.97, 1.05, 0.96}), CostVerdict::NotDistinguishable);
    // Holding 1 and reaching 1.15 too: borderline.
    EXPECT_EQ(costVerdict({31, 1.08, 0.97, 1.20, 0.96}), CostVerdict::Borderline);
    // Above 1 but within the negligible 15%, clear of its band (1.15 / 1.05 = 1.0952): none
    // either.
    EXPECT_EQ(costVerdict({31, 1.05, 1.02, 1.09, 0.96}), CostVerdict::NotDistinguishable);
    // Wholly above 1.15 * 1.05 = 1.2075: dearer.
    EXPECT_EQ(costVerdict({31, 1.30, 1.21, 1.34, 0.96}), CostVerdict::Dearer);
    // Wholly below 0.8696 / 1.05 = 0.8282: cheaper.
    EXPECT_EQ(costVerdict({31, 0.7, 0.5, 0.82, 0.96}), CostVerdict::Cheaper);
    // Holding 0.8696: borderline.
    EXPECT_EQ(costVerdict({31, 0.85, 0.8, 0.88, 0.96}), CostVerdict::Borderline);
    // Five rounds all at 2x: the widest interval covers only 93.75%, so no verdict.
    const Paired five = paired({2, 2, 2, 2, 2});
    const RatioInterval r = ratioInterval(five.gouraud, five.phong);
    EXPECT_DOUBLE_EQ(r.confidence, 1.0 - 2.0 / 32.0);
    EXPECT_EQ(costVerdict(r), CostVerdict::NotDistinguishable);
    EXPECT_FALSE(isNarrow(r, 0.06));
    EXPECT_STREQ(toString(CostVerdict::NotDistinguishable), "not distinguishable");
}

TEST(RatioInterval, AnIntervalThatTouchesAThresholdIsBorderline) {
    // The bands, by hand: dearer D = 1.15, from D / 1.05 = 1.095238 to D * 1.05 = 1.2075;
    // cheaper C = 1 / 1.15 = 0.869565, from C / 1.05 = 0.828157 to C * 1.05 = 0.913043.
    const auto verdict = [](double low, double high) {
        return costVerdict({31, 0.5 * (low + high), low, high, 0.96});
    };
    EXPECT_EQ(verdict(1.2076, 1.30), CostVerdict::Dearer);
    EXPECT_EQ(verdict(1.2074, 1.30), CostVerdict::Borderline); // its bottom in the band
    EXPECT_EQ(verdict(1.00, 1.0953), CostVerdict::Borderline); // its top in the band
    EXPECT_EQ(verdict(1.00, 1.0951), CostVerdict::NotDistinguishable);
    EXPECT_EQ(verdict(0.70, 0.8281), CostVerdict::Cheaper);
    EXPECT_EQ(verdict(0.70, 0.8283), CostVerdict::Borderline);
    EXPECT_EQ(verdict(0.9131, 1.0), CostVerdict::NotDistinguishable);
    EXPECT_EQ(verdict(0.9129, 1.0), CostVerdict::Borderline);
    // Wide enough to hold both thresholds: borderline, not "not distinguishable".
    EXPECT_EQ(verdict(0.61, 4.10), CostVerdict::Borderline);
    EXPECT_STREQ(toString(CostVerdict::Borderline), "borderline");
}

TEST(RatioInterval, TheCellThatFlippedIsBorderlineInEveryRun) {
    // benchmarks.md: 32x32, 8 lights, 199,712 triangles printed "not distinguishable" at
    // 0.88 (0.83 to 0.92) and "cheaper" in the two runs after (their intervals were not
    // recorded: two just below 0.8696 stand for them here). And with the margin at 5%, before,
    // 128x128, 8 lights at 199,712 said "dearer" at 1.14 (1.09 to 1.21), then not (1.18, 0.61
    // to 4.10; 1.09, 1.02 to 1.16). Runs of one cell at a threshold now say one word.
    for (const RatioInterval& r :
         {RatioInterval{15, 0.88, 0.83, 0.92, 0.96}, RatioInterval{15, 0.85, 0.80, 0.86, 0.96},
          RatioInterval{15, 0.86, 0.82, 0.90, 0.96}})
        EXPECT_EQ(costVerdict(r), CostVerdict::Borderline) << describeInterval(r);
    for (const RatioInterval& r :
         {RatioInterval{14, 1.14, 1.09, 1.21, 0.96}, RatioInterval{14, 1.18, 0.61, 4.10, 0.96},
          RatioInterval{14, 1.09, 1.02, 1.16, 0.96}})
        EXPECT_EQ(costVerdict(r), CostVerdict::Borderline) << describeInterval(r);
}

TEST(RatioInterval, ThreeNoisyRunsOfOneTruthGiveOneVerdict) {
    // The same true ratio (1.3) under three kinds of noise: one run with a slow stretch (the
    // load changes between rounds, not within one), one with stalled rounds, one plain. The
    // intervals differ; the verdict does not.
    const Paired slowStretch = paired({1.31, 1.29, 1.30, 1.32, 1.28, 1.30, 1.31, 1.29, 1.30});
    const Paired stalls = paired({1.3, 4.0, 1.29, 1.31, 0.2, 1.3, 1.32, 1.28, 1.3});
    const Paired plain = paired({1.25, 1.35, 1.3, 1.33, 1.27, 1.3, 1.31, 1.29, 1.3});
    for (const Paired* p : {&slowStretch, &stalls, &plain}) {
        const RatioInterval r = ratioInterval(p->gouraud, p->phong);
        EXPECT_EQ(costVerdict(r), CostVerdict::Dearer) << describeInterval(r);
    }
}
