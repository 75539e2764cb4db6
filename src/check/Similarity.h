#pragma once
// Submissions that share long runs of code: winnowed k-gram fingerprints (Schleimer, Wilkerson
// and Aiken's winnowing, as MOSS and Dolos use it) over the shaders' tokens with names,
// literals and whitespace normalised; the course's skeleton excluded and what most of the
// class shares discounted. It says what is shared, never why.
#include "llum/core/Messages.h"

#include <cstdint>
#include <string>
#include <vector>

namespace llum::check {

/// One submission's code as fingerprints.
struct Fingerprints {
    /// Each fingerprint's hash and where it starts: the stage (0 vertex, 1 fragment) and line.
    struct Print {
        std::uint64_t hash;
        int stage, line;
        int token = 0; ///< the k-gram's first token in its stage's `tokens`
    };
    std::vector<Print> prints;
    /// Each stage's normalised tokens (their text's hash, their line): a match is grown over
    /// them to the whole run the two texts share.
    struct Token {
        std::uint64_t hash;
        int line;
    };
    std::vector<Token> tokens[2];
    std::uint64_t bytesHash = 0; ///< of the two texts as they are (byte-identical pairs)
    bool empty() const { return prints.empty(); }
};

inline constexpr int SIMILARITY_K = 12;     ///< tokens per k-gram
inline constexpr int SIMILARITY_WINDOW = 6; ///< k-grams per winnowing window

/// The normalised tokens of a GLSL text: GLSL's keywords, types and built-in functions as
/// they are, every other name `I`, every number `N`, a directive `#`; comments and
/// whitespace gone. Each with its line.
std::vector<std::pair<std::string, int>> normalisedTokens(const std::string& text);

/// The fingerprints of a pair's two texts.
Fingerprints fingerprint(const std::string& vertex, const std::string& fragment);

/// A pair of submissions that share code.
struct SimilarPair {
    std::size_t a = 0, b = 0; ///< indices into the submissions given
    double share = 0.0;       ///< of the smaller one's fingerprints, 0..1, after exclusions
    bool identical = false;   ///< the two texts byte for byte
    /// One run of tokens the two share, whole (each shared fingerprint grown to the longest
    /// run of equal normalised tokens around it): a's stage and lines, b's stage and lines.
    struct Region {
        int stageA = 0, firstA = 0, lastA = 0; ///< stage 0 vertex, 1 fragment; lines 1-based
        int stageB = 0, firstB = 0, lastB = 0;
    };
    std::vector<Region> spans; ///< in a's order
    /// The same as text, "fragment 12-30 ~ fragment 14-32" (a's lines ~ b's lines).
    std::vector<std::string> regions;
    std::string sentence; ///< "these two share 94% of their code" / "... are byte-identical"
};

/// The pairs to show: byte-identical ones always, others sharing at least `threshold` of the
/// smaller one's fingerprints (and 8 fingerprints at least), with the skeleton's fingerprints
/// excluded and those in more than half of a class of 4 or more discounted (not counted).
/// Most shared first.
std::vector<SimilarPair> similarPairs(const std::vector<Fingerprints>& submissions,
                                      const Fingerprints& skeleton, double threshold = 0.6);

/// The report's "Similar submissions" section (HTML) for `pairs` of the submissions named
/// `names`: each pair's share and, side by side, each matching region's code in the two
/// submissions for the first 20 pairs that are not byte-identical (`sources[i]`: submission
/// i's vertex and fragment texts; empty: lines only);
/// `csv` gets similar.csv (a,b,share,identical,regions). Names and code are escaped.
std::string similarSection(const std::vector<SimilarPair>& pairs,
                           const std::vector<std::string>& names,
                           const std::vector<std::pair<std::string, std::string>>& sources,
                           std::string& csv, Language language = Language::English);

} // namespace llum::check
