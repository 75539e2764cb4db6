// The nearest of llum's variants to the student's images, with a confidence from the margin.
#include "CheckInternal.h"

#include "llum/core/ImageCompare.h"

#include <algorithm>
#include <limits>

namespace llum::check {

double imagesDistance(const std::vector<Image>& a, const std::vector<Image>& b) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t p = 0; p < a.size() && p < b.size(); ++p) {
        if (a[p].width == 0 || b[p].width == 0 || a[p].width != b[p].width ||
            a[p].height != b[p].height)
            continue;
        sum += compareImages(a[p], b[p], 255).meanDiff;
        ++n;
    }
    return n == 0 ? std::numeric_limits<double>::infinity() : sum / n;
}

namespace {

// Under this margin between the places the stage is "stage-unknown" (real pairs were
// misjudged at 0.2 and 0.12).
constexpr double STAGE_MIN_CONFIDENCE = 0.25;

// 1 when the alternative is far, 0 when it is as near as the best.
double margin(double best, double alternative) {
    if (!(alternative > 0.0) || alternative == std::numeric_limits<double>::infinity())
        return alternative == std::numeric_limits<double>::infinity() ? 1.0 : 0.0;
    return std::clamp((alternative - best) / alternative, 0.0, 1.0);
}

} // namespace

Nearest diagnose(const std::vector<Variant>& variants,
                 const std::vector<std::vector<Image>>& variantImages,
                 const std::vector<Image>& studentImages) {
    Nearest out;
    std::vector<double> d(variants.size());
    std::size_t best = 0;
    for (std::size_t v = 0; v < variants.size(); ++v) {
        d[v] = imagesDistance(studentImages, variantImages[v]);
        // Strictly less: the reference comes first and wins a tie (a mutation that changes
        // nothing on the probes that ran is not a finding).
        if (d[v] < d[best])
            best = v;
    }
    if (variants.empty() || d[best] == std::numeric_limits<double>::infinity())
        return out;
    out.best = &variants[best];
    out.distance = d[best];
    const Variant& b = variants[best];
    auto nearestWhere = [&](auto pred) {
        double m = std::numeric_limits<double>::infinity();
        for (std::size_t v = 0; v < variants.size(); ++v)
            if (pred(variants[v]))
                m = std::min(m, d[v]);
        return m;
    };
    const double otherPlace =
        nearestWhere([&](const Variant& v) { return v.perVertex != b.perVertex; });
    const Variant* reference = nullptr;
    for (const Variant& v : variants)
        if (v.perVertex == b.perVertex && v.mutation.empty())
            reference = &v;
    // Never a guess: when the other place is nearly as near, the stage is not told.
    const double place = margin(d[best], otherPlace);
    if (place < STAGE_MIN_CONFIDENCE)
        out.diagnoses.push_back(
            {"stage-unknown", 1.0 - place,
             std::string("per vertex or per fragment: cannot tell (the nearest is ") +
                 (b.perVertex ? "per-vertex" : "per-fragment") +
                 ", the other place is nearly as near on the probes that ran)"});
    else
        out.diagnoses.push_back(
            {b.perVertex ? "per-vertex" : "per-fragment", place, reference ? reference->text : ""});
    // Each mistake of the nearest variant, its confidence from the nearest variant without
    // it (so one of two mistakes can be sure while the other is not).
    for (std::size_t k = 0; k < b.ids.size(); ++k) {
        const std::string& id = b.ids[k];
        if (std::any_of(out.diagnoses.begin(), out.diagnoses.end(),
                        [&](const Diagnosis& x) { return x.id == id; }))
            continue; // two variants of one id (wrong-formula)
        const double without = nearestWhere([&](const Variant& v) {
            return std::find(v.ids.begin(), v.ids.end(), id) == v.ids.end();
        });
        out.diagnoses.push_back({id, margin(d[best], without), b.texts[k]});
    }
    return out;
}

} // namespace llum::check
