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

void winnow(const std::string& text, int stage, std::vector<Fingerprints::Print>& out) {
    const auto tokens = normalisedTokens(text);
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
            out.push_back({grams[best], stage, tokens[best].second});
            last = best;
        }
    }
}

std::string percent(double v) {
    char b[16];
    std::snprintf(b, sizeof b, "%.0f%%", v * 100.0);
    return b;
}

// Lines as "12-30" ranges, neighbours (within 3 lines) joined.
std::vector<std::pair<int, int>> ranges(std::vector<int> lines) {
    std::sort(lines.begin(), lines.end());
    std::vector<std::pair<int, int>> r;
    for (int l : lines) {
        if (!r.empty() && l <= r.back().second + 3)
            r.back().second = std::max(r.back().second, l);
        else
            r.push_back({l, l});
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
    winnow(vertex, 0, f.prints);
    winnow(fragment, 1, f.prints);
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
            std::map<std::pair<int, int>, std::pair<std::vector<int>, std::vector<int>>> lines;
            for (const auto& [hash, prints] : own[a]) {
                const auto it = own[b].find(hash);
                if (it == own[b].end())
                    continue;
                ++shared;
                for (const Fingerprints::Print* p : prints)
                    for (const Fingerprints::Print* q : it->second) {
                        lines[{p->stage, q->stage}].first.push_back(p->line);
                        lines[{p->stage, q->stage}].second.push_back(q->line);
                    }
            }
            const std::size_t smaller = std::min(own[a].size(), own[b].size());
            s.share = smaller == 0 ? (s.identical ? 1.0 : 0.0) : double(shared) / double(smaller);
            if (!s.identical && (shared < 8 || s.share < threshold))
                continue;
            for (const auto& [stages, ab] : lines) {
                const auto ra = ranges(ab.first), rb = ranges(ab.second);
                const char* names[] = {"vertex", "fragment"};
                std::string r = std::string(names[stages.first]) + " ";
                for (std::size_t i = 0; i < ra.size(); ++i)
                    r += (i ? ", " : "") + std::to_string(ra[i].first) + "-" +
                         std::to_string(ra[i].second);
                r += std::string(" ~ ") + names[stages.second] + " ";
                for (std::size_t i = 0; i < rb.size(); ++i)
                    r += (i ? ", " : "") + std::to_string(rb[i].first) + "-" +
                         std::to_string(rb[i].second);
                s.regions.push_back(r);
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

std::string similarSection(const std::vector<SimilarPair>& pairs,
                           const std::vector<std::string>& names, std::string& csv) {
    // What is shared, never why.
    std::ostringstream h, c;
    c << "a,b,share,identical,regions\n";
    h << "<h2>Similar submissions</h2>\n<p>Pairs whose shaders share long runs of code once "
         "names, numbers and spacing are set aside (the skeleton's code and code most of the "
         "class shares not counted); byte-identical pairs always.</p>\n";
    if (pairs.empty())
        h << "<p>None.</p>\n";
    for (const SimilarPair& p : pairs) {
        std::string regions;
        for (const std::string& r : p.regions)
            regions += (regions.empty() ? "" : "; ") + r;
        char share[16];
        std::snprintf(share, sizeof share, "%.2f", p.share);
        h << "<p><b>" << htmlText(names[p.a]) << "</b> and <b>" << htmlText(names[p.b])
          << "</b>: " << htmlText(p.sentence) << "<br><small>lines " << htmlText(regions)
          << "</small></p>\n";
        c << csvField(names[p.a]) << "," << csvField(names[p.b]) << "," << share << ","
          << (p.identical ? "yes" : "no") << "," << csvField(regions) << "\n";
    }
    csv = c.str();
    return h.str();
}

} // namespace llum::check
