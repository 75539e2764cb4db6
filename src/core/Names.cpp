#include "llum/core/Names.h"

#include <algorithm>

namespace llum {

std::size_t editDistance(std::string_view a, std::string_view b) {
    // Three rows of the table: a swap looks two back.
    std::vector<std::size_t> before(b.size() + 1), last(b.size() + 1), row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        last[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            row[j] = std::min(
                {last[j] + 1, row[j - 1] + 1, last[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                row[j] = std::min(row[j], before[j - 2] + 1);
        }
        std::swap(before, last);
        std::swap(last, row);
    }
    return last[b.size()];
}

std::string_view closest(std::string_view typed, std::span<const std::string_view> names) {
    std::string_view best;
    std::size_t bestDistance = 3; // only close misspellings
    for (std::string_view name : names) {
        const std::size_t d = editDistance(typed, name);
        if (d < bestDistance && d < std::max<std::size_t>(name.size(), 2) / 2 + 1) {
            best = name;
            bestDistance = d;
        }
    }
    return best;
}

} // namespace llum
