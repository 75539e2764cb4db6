// Winnowed k-gram fingerprints of a pair's normalised tokens, and the pairs of a class that
// share them.
#include "Similarity.h"

#include "CheckInternal.h"

#include "llum/glsl/Lexer.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace llum::check {

namespace {

// GLSL's own words: kept, so that `dot(N, L)` and `max(N, L)` stay apart once names are `I`.
const std::unordered_set<std::string>& keywords() {
    static const std::unordered_set<std::string> k = {
        "attribute",   "const",        "uniform",
        "varying",     "layout",       "centroid",
        "flat",        "smooth",       "noperspective",
        "break",       "continue",     "do",
        "for",         "while",        "switch",
        "case",        "default",      "if",
        "else",        "in",           "out",
        "inout",       "float",        "int",
        "uint",        "void",         "bool",
        "true",        "false",        "invariant",
        "discard",     "return",       "mat2",
        "mat3",        "mat4",         "mat2x2",
        "mat3x3",      "mat4x4",       "vec2",
        "vec3",        "vec4",         "ivec2",
        "ivec3",       "ivec4",        "bvec2",
        "bvec3",       "bvec4",        "uvec2",
        "uvec3",       "uvec4",        "sampler2D",
        "samplerCube", "struct",       "precision",
        "highp",       "mediump",      "lowp",
        "radians",     "degrees",      "sin",
        "cos",         "tan",          "asin",
        "acos",        "atan",         "pow",
        "exp",         "log",          "exp2",
        "log2",        "sqrt",         "inversesqrt",
        "abs",         "sign",         "floor",
        "ceil",        "fract",        "mod",
        "min",         "max",          "clamp",
        "mix",         "step",         "smoothstep",
        "length",      "distance",     "dot",
        "cross",       "normalize",    "faceforward",
        "reflect",     "refract",      "transpose",
        "inverse",     "determinant",  "texture",
        "gl_Position", "gl_FragCoord", "gl_FrontFacing",
        "main"};
    return k;
}

std::uint64_t fnv(std::uint64_t h, const std::string& s) {
    for (const char c : s) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    h ^= 0xff; // a separator: "ab" "c" is not "a" "bc"
    return h * 1099511628211ull;
}

constexpr std::uint64_t FNV_START = 14695981039346656037ull;

void winnow(const std::string& text, int stage, Fingerprints& f) {
    std::vector<Fingerprints::Print>& out = f.prints;
    const auto tokens = normalisedTokens(text);
    for (const auto& [token, line] : tokens)
        f.tokens[stage].push_back({fnv(FNV_START, token), line});
    if (tokens.size() < std::size_t(SIMILARITY_K))
        return;
    std::vector<std::uint64_t> grams;
    for (std::size_t i = 0; i + SIMILARITY_K <= tokens.size(); ++i) {
        std::uint64_t h = FNV_START;
        for (int k = 0; k < SIMILARITY_K; ++k)
            h = fnv(h, tokens[i + std::size_t(k)].first);
        grams.push_back(h);
    }
    // In each window of W consecutive k-grams the smallest hash (the rightmost of equals) is
    // a fingerprint; one a window after the next shares is taken once.
    std::size_t last = grams.size();
    const std::size_t w = std::min<std::size_t>(SIMILARITY_WINDOW, grams.size());
    for (std::size_t start = 0; start + w <= grams.size(); ++start) {
        std::size_t best = start;
        for (std::size_t i = start; i < start + w; ++i)
            if (grams[i] <= grams[best])
                best = i;
        if (best != last) {
            out.push_back({grams[best], stage, tokens[best].second, int(best)});
            last = best;
        }
    }
}

std::string percent(double v) {
    char b[16];
    std::snprintf(b, sizeof b, "%.0f%%", v * 100.0);
    return b;
}

// A shared k-gram at tokens i (a's stage) and j (b's) grown both ways over equal tokens: the
// whole run the two share there, as token ranges [first, last].
struct Run {
    std::size_t a0, a1, b0, b1;
};
Run grow(const std::vector<Fingerprints::Token>& a, const std::vector<Fingerprints::Token>& b,
         std::size_t i, std::size_t j) {
    Run r{i, i, j, j};
    while (r.a0 > 0 && r.b0 > 0 && a[r.a0 - 1].hash == b[r.b0 - 1].hash) {
        --r.a0;
        --r.b0;
    }
    while (r.a1 + 1 < a.size() && r.b1 + 1 < b.size() && a[r.a1 + 1].hash == b[r.b1 + 1].hash) {
        ++r.a1;
        ++r.b1;
    }
    return r;
}

} // namespace

std::vector<std::pair<std::string, int>> normalisedTokens(const std::string& text) {
    const glsl::Tokens t(text);
    std::vector<std::pair<std::string, int>> out;
    out.reserve(t.all().size());
    for (const glsl::Token& tok : t.all()) {
        switch (tok.kind) {
        case glsl::Token::Kind::Identifier: {
            std::string s(t.text(tok));
            out.push_back({keywords().count(s) ? s : "I", tok.line});
            break;
        }
        case glsl::Token::Kind::Number:
            out.push_back({"N", tok.line});
            break;
        case glsl::Token::Kind::Directive:
            out.push_back({"#", tok.line});
            break;
        case glsl::Token::Kind::Punct:
            out.push_back({std::string(t.text(tok)), tok.line});
            break;
        }
    }
    return out;
}

Fingerprints fingerprint(const std::string& vertex, const std::string& fragment) {
    Fingerprints f;
    winnow(vertex, 0, f);
    winnow(fragment, 1, f);
    f.bytesHash = fnv(fnv(FNV_START, vertex), fragment);
    return f;
}

std::vector<SimilarPair> similarPairs(const std::vector<Fingerprints>& subs,
                                      const Fingerprints& skeleton, double threshold) {
    std::unordered_set<std::uint64_t> excluded;
    for (const Fingerprints::Print& p : skeleton.prints)
        excluded.insert(p.hash);
    // What most of the class shares (the lecture's formula, written the one way everyone
    // writes it) says nothing about two of them.
    std::unordered_map<std::uint64_t, std::size_t> in;
    std::size_t nonEmpty = 0;
    for (const Fingerprints& f : subs) {
        nonEmpty += !f.empty();
        std::unordered_set<std::uint64_t> once;
        for (const Fingerprints::Print& p : f.prints)
            if (once.insert(p.hash).second)
                ++in[p.hash];
    }
    if (nonEmpty >= 4)
        for (const auto& [hash, count] : in)
            if (count * 2 > nonEmpty)
                excluded.insert(hash);
    // Each submission's own fingerprints left: hash -> its lines.
    std::vector<std::unordered_map<std::uint64_t, std::vector<const Fingerprints::Print*>>> own(
        subs.size());
    for (std::size_t i = 0; i < subs.size(); ++i)
        for (const Fingerprints::Print& p : subs[i].prints)
            if (!excluded.count(p.hash))
                own[i][p.hash].push_back(&p);
    std::vector<SimilarPair> pairs;
    for (std::size_t a = 0; a < subs.size(); ++a) {
        for (std::size_t b = a + 1; b < subs.size(); ++b) {
            if (subs[a].empty() || subs[b].empty())
                continue;
            SimilarPair s{a, b};
            s.identical = subs[a].bytesHash == subs[b].bytesHash;
            std::size_t shared = 0;
            std::vector<std::pair<const Fingerprints::Print*, const Fingerprints::Print*>> matched;
            for (const auto& [hash, prints] : own[a]) {
                const auto it = own[b].find(hash);
                if (it == own[b].end())
                    continue;
                ++shared;
                for (const Fingerprints::Print* p : prints)
                    for (const Fingerprints::Print* q : it->second)
                        matched.push_back({p, q});
            }
            const std::size_t smaller = std::min(own[a].size(), own[b].size());
            s.share = smaller == 0 ? (s.identical ? 1.0 : 0.0) : double(shared) / double(smaller);
            if (!s.identical && (shared < 8 || s.share < threshold))
                continue;
            // Each shared k-gram grown to its whole run, in a's order: one inside the run
            // before it, on the same diagonal, is that run again.
            std::sort(matched.begin(), matched.end(), [](const auto& x, const auto& y) {
                return std::tie(x.first->stage, x.first->token, x.second->stage, x.second->token) <
                       std::tie(y.first->stage, y.first->token, y.second->stage, y.second->token);
            });
            std::vector<std::pair<std::pair<int, int>, Run>> runs; // (stages, run)
            for (const auto& [p, q] : matched) {
                const std::size_t i = std::size_t(p->token), j = std::size_t(q->token);
                bool inside = false;
                for (auto r = runs.rbegin(); r != runs.rend() && !inside; ++r)
                    inside = r->first == std::make_pair(p->stage, q->stage) && i >= r->second.a0 &&
                             i <= r->second.a1 && j - i == r->second.b0 - r->second.a0;
                if (!inside)
                    runs.push_back(
                        {{p->stage, q->stage},
                         grow(subs[a].tokens[p->stage], subs[b].tokens[q->stage], i, j)});
            }
            // Each run once, in a's order; a run inside another one (the same code matched at
            // two places of b) left out.
            std::sort(runs.begin(), runs.end(), [](const auto& x, const auto& y) {
                return std::tie(x.first.first, x.second.a0, x.second.a1, x.first.second,
                                x.second.b0) < std::tie(y.first.first, y.second.a0, y.second.a1,
                                                        y.first.second, y.second.b0);
            });
            const char* stageNames[] = {"vertex", "fragment"};
            int lastStage = -1;
            std::size_t reached = 0;
            for (const auto& [stages, run] : runs) {
                if (stages.first == lastStage && run.a1 <= reached)
                    continue;
                lastStage = stages.first;
                reached = run.a1;
                const auto& ta = subs[a].tokens[stages.first];
                const auto& tb = subs[b].tokens[stages.second];
                const SimilarPair::Region g{stages.first,  ta[run.a0].line, ta[run.a1].line,
                                            stages.second, tb[run.b0].line, tb[run.b1].line};
                s.spans.push_back(g);
                s.regions.push_back(std::string(stageNames[g.stageA]) + " " +
                                    std::to_string(g.firstA) + "-" + std::to_string(g.lastA) +
                                    " ~ " + stageNames[g.stageB] + " " + std::to_string(g.firstB) +
                                    "-" + std::to_string(g.lastB));
            }
            s.sentence = s.identical ? "these two are byte-identical"
                                     : "these two share " + percent(s.share) + " of their code";
            pairs.push_back(s);
        }
    }
    std::sort(pairs.begin(), pairs.end(), [](const SimilarPair& x, const SimilarPair& y) {
        return x.identical != y.identical ? x.identical : x.share > y.share;
    });
    return pairs;
}

namespace {

constexpr std::size_t SIDE_BY_SIDE_PAIRS = 20;

// Lines first..last of `text` (1-based), numbered, escaped.
std::string codeLines(const std::string& text, int first, int last) {
    std::istringstream in(text);
    std::string line, out;
    for (int n = 1; std::getline(in, line) && n <= last; ++n)
        if (n >= first)
            out += "<span class=\"n\">" + std::to_string(n) + "</span>" + htmlText(line) + "\n";
    return out;
}

} // namespace

std::string similarSection(const std::vector<SimilarPair>& pairs,
                           const std::vector<std::string>& names,
                           const std::vector<std::pair<std::string, std::string>>& sources,
                           std::string& csv, Language language) {
    // What is shared, never why.
    std::ostringstream h, c;
    c << "a,b,share,identical,regions\n";
    h << "<h2>" << htmlText(message("similar.title", language)) << "</h2>\n<p>"
      << htmlText(message("similar.hint", language)) << "</p>\n";
    if (pairs.empty())
        h << "<p>" << htmlText(message("similar.none", language)) << "</p>\n";
    const char* stageNames[] = {"vertex", "fragment"};
    std::size_t shownCode = 0;
    for (const SimilarPair& p : pairs) {
        std::string regions;
        for (const std::string& r : p.regions)
            regions += (regions.empty() ? "" : "; ") + r;
        char share[16];
        std::snprintf(share, sizeof share, "%.2f", p.share);
        const std::string sentence = p.identical
                                         ? message("similar.identical", language)
                                         : message("similar.share", language, {percent(p.share)});
        h << "<div class=\"similar\"><p><b>" << htmlText(names[p.a]) << "</b> &amp; <b>"
          << htmlText(names[p.b]) << "</b>: " << htmlText(sentence) << "<br><small>"
          << htmlText(message("similar.lines", language, {regions})) << "</small></p>\n";
        // The code side by side for the first pairs only, and not for byte-identical ones
        // (their regions are the whole files): a class of 300 made of a few pairs has
        // thousands, and their code would make report.html tens of MiB.
        const bool code = p.a < sources.size() && p.b < sources.size() && !p.identical &&
                          shownCode++ < SIDE_BY_SIDE_PAIRS;
        if (code && !p.spans.empty()) {
            h << "<details><summary>" << htmlText(message("similar.regions", language))
              << "</summary>\n";
            for (const SimilarPair::Region& g : p.spans) {
                const std::string& ta = g.stageA == 0 ? sources[p.a].first : sources[p.a].second;
                const std::string& tb = g.stageB == 0 ? sources[p.b].first : sources[p.b].second;
                h << "<table class=\"side\"><tr><th>" << htmlText(names[p.a]) << ", "
                  << stageNames[g.stageA] << " " << g.firstA << "-" << g.lastA << "</th><th>"
                  << htmlText(names[p.b]) << ", " << stageNames[g.stageB] << " " << g.firstB << "-"
                  << g.lastB << "</th></tr><tr><td><pre class=\"code\" data-lines=\"" << g.firstA
                  << "-" << g.lastA << "\">" << codeLines(ta, g.firstA, g.lastA)
                  << "</pre></td><td><pre class=\"code\" data-lines=\"" << g.firstB << "-"
                  << g.lastB << "\">" << codeLines(tb, g.firstB, g.lastB)
                  << "</pre></td></tr></table>\n";
            }
            h << "</details>\n";
        }
        h << "</div>\n";
        c << csvField(names[p.a]) << "," << csvField(names[p.b]) << "," << share << ","
          << (p.identical ? "yes" : "no") << "," << csvField(regions) << "\n";
    }
    csv = c.str();
    return h.str();
}

} // namespace llum::check
