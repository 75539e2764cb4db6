// Similar submissions: a renamed, reformatted copy is found; byte-identical ones always; the
// skeleton's code and what most of the class shares do not count; unrelated pairs are not
// flagged.
#include "check/Similarity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace llum::check;

namespace {

std::string read(const std::string& pair, const char* file) {
    std::ifstream in(fs::path(LLUM_TEST_DATA_DIR) / "check" / pair / file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Whole words of `text` renamed by `names`.
std::string renamed(const std::string& text, const std::map<std::string, std::string>& names) {
    std::string out, word;
    auto flush = [&] {
        const auto it = names.find(word);
        out += it == names.end() ? word : it->second;
        word.clear();
    };
    for (const char c : text) {
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
            word += c;
        } else {
            flush();
            out += c;
        }
    }
    flush();
    return out;
}

// A function of its own for submission `i`: statements whose operators follow i's digits, so
// that no two submissions' token runs agree for long.
std::string ownCode(int i) {
    const char* ops[] = {"+", "-", "*", "/", "+ 2.0 *", "- 0.5 *", "* (1.0 -", "/ (3.0 +"};
    std::string s = "float extra" + std::to_string(i) + "(float a, float b) {\n";
    for (int j = 0; j < 30; ++j) {
        const std::string op = ops[(i * 5 + j * (i + 3) + j * j) % 8];
        const bool paren = op.find('(') != std::string::npos;
        s += "    a = a " + op + " b" + (paren ? ")" : "") + ";\n";
        if ((i + j) % 4 == 0)
            s += "    if (a > b) b = a;\n";
    }
    return s + "    return a;\n}\n";
}

} // namespace

TEST(Similarity, ARenamedReformattedCopyIsFoundAndByteIdenticalAlways) {
    const std::string vert = read("phong", "student.vert"), frag = read("phong", "student.frag");
    const std::map<std::string, std::string> names = {
        {"Ambient", "CompAmbient"}, {"Difus", "Difusa"},      {"Especular", "Espec"},
        {"colRes", "resultat"},     {"NormSCO", "nrm"},       {"colFocus", "c"},
        {"shine", "brillantor"},    {"FragColor", "sortida"}, {"NSCO_norm", "n"},
        {"focusSCO", "llumSCO"},    {"L", "dirLlum"},         {"R", "refl"}};
    std::string copy = renamed(frag, names);
    // Other literals, other spacing, comments of its own.
    for (std::size_t at; (at = copy.find("\n    ")) != std::string::npos;)
        copy.replace(at, 5, "\n\t  ");
    for (std::size_t at; (at = copy.find("0.0")) != std::string::npos;)
        copy.replace(at, 3, "0.");
    copy = "// Practica 2, la meva\n" + copy + "\n// fi\n";
    const std::vector<Fingerprints> cls = {fingerprint(vert, frag), fingerprint(vert, copy),
                                           fingerprint(vert, frag)};
    const std::vector<SimilarPair> pairs = similarPairs(cls, {});
    ASSERT_EQ(pairs.size(), 3u);
    // The byte-identical pair first, then the copy with each.
    EXPECT_TRUE(pairs[0].identical);
    EXPECT_EQ(pairs[0].a, 0u);
    EXPECT_EQ(pairs[0].b, 2u);
    EXPECT_EQ(pairs[0].sentence, "these two are byte-identical");
    EXPECT_FALSE(pairs[1].identical);
    EXPECT_GT(pairs[1].share, 0.95);
    EXPECT_EQ(pairs[1].sentence, "these two share 100% of their code");
    ASSERT_FALSE(pairs[1].regions.empty());
    EXPECT_EQ(pairs[1].regions.front().rfind("vertex ", 0), 0u) << pairs[1].regions.front();
}

TEST(Similarity, TheSkeletonsCodeAndWhatTheClassSharesDoNotCount) {
    const std::string vert = read("phong", "student.vert"), frag = read("phong", "student.frag");
    // Two submissions that are the skeleton (the phong pair) and a small function each.
    const std::vector<Fingerprints> two = {fingerprint(vert, frag + ownCode(1)),
                                           fingerprint(vert, frag + ownCode(2))};
    EXPECT_FALSE(similarPairs(two, {}).empty()) << "without the skeleton they share its code";
    Fingerprints skeleton = fingerprint(vert, "");
    const Fingerprints f = fingerprint(frag, "");
    skeleton.prints.insert(skeleton.prints.end(), f.prints.begin(), f.prints.end());
    EXPECT_TRUE(similarPairs(two, skeleton).empty()) << similarPairs(two, skeleton)[0].sentence;

    // The same two in a class of five that all share the lecture's code: discounted.
    std::vector<Fingerprints> five = two;
    for (int i = 3; i <= 5; ++i)
        five.push_back(fingerprint(vert, frag + ownCode(i)));
    EXPECT_TRUE(similarPairs(five, {}).empty()) << similarPairs(five, {})[0].sentence;
    // But one that copied another's own code too is found among them.
    five.push_back(fingerprint(vert, frag + ownCode(4)));
    const std::vector<SimilarPair> found = similarPairs(five, {});
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].a, 3u);
    EXPECT_EQ(found[0].b, 5u);
    EXPECT_TRUE(found[0].identical);
}

// A pair of another style, written for this test: Gouraud, a light array looped over in main,
// no helper functions, the lecture's R computed inline.
const char* GOURAUD_VERT = R"(#version 330 core
layout (location = 0) in vec3 vertex;
layout (location = 1) in vec3 normal;
layout (location = 2) in vec3 matamb;
layout (location = 3) in vec3 matdiff;
layout (location = 4) in vec3 matspec;
layout (location = 5) in float matshin;
uniform mat4 proj, view, TG;
uniform int numFocus;
uniform vec3 posFocus[4];
uniform vec3 colFocus[4];
uniform vec3 llumAmbient;
out vec3 fcolor;
void main()
{
    mat4 vm = view * TG;
    vec4 p = vm * vec4(vertex, 1.0);
    mat3 nm = inverse(transpose(mat3(vm)));
    vec3 n = normalize(nm * normal);
    vec3 acc = llumAmbient * matamb;
    for (int i = 0; i < numFocus; ++i) {
        vec3 lp = (view * vec4(posFocus[i], 1.0)).xyz;
        vec3 l = normalize(lp - p.xyz);
        float d = max(dot(n, l), 0.0);
        acc += colFocus[i] * matdiff * d;
        if (d > 0.0 && matshin > 0.0) {
            vec3 r = reflect(-l, n);
            vec3 e = normalize(-p.xyz);
            acc += colFocus[i] * matspec * pow(max(dot(r, e), 0.0), matshin);
        }
    }
    fcolor = acc;
    gl_Position = proj * p;
}
)";
const char* GOURAUD_FRAG = R"(#version 330 core
in vec3 fcolor;
out vec4 FragColor;
void main() { FragColor = vec4(fcolor, 1.0); }
)";

TEST(Similarity, UnrelatedPairsAreNotFlagged) {
    // The phong pair (helpers Ambient/Difus/Especular, per fragment, one light) and the one
    // above (everything in main, per vertex, a light array): the lecture's formula in both.
    const std::vector<Fingerprints> cls = {
        fingerprint(read("phong", "student.vert"), read("phong", "student.frag")),
        fingerprint(GOURAUD_VERT, GOURAUD_FRAG)};
    const std::vector<SimilarPair> pairs = similarPairs(cls, {}, 0.0);
    ASSERT_EQ(pairs.size() <= 1, true);
    if (!pairs.empty())
        EXPECT_LT(pairs[0].share, 0.3) << pairs[0].sentence;
    EXPECT_TRUE(similarPairs(cls, {}).empty());
    // (The test data's pairs are not unrelated: most are one base pair with a mistake put in,
    // and names-by-use is phong with its uniforms renamed: found, 100%.)
    const std::vector<Fingerprints> renamedPair = {
        cls[0],
        fingerprint(read("names-by-use", "student.vert"), read("names-by-use", "student.frag"))};
    ASSERT_EQ(similarPairs(renamedPair, {}).size(), 1u);
    EXPECT_EQ(similarPairs(renamedPair, {})[0].sentence, "these two share 100% of their code");
}

// A renamed copy, two comment lines put on top: its matching region is the whole shader in
// both, lines 1-22 of the original and 3-24 of the copy (by hand: the directive is the first
// token, the closing brace of main the last), and the report shows the two regions' code side
// by side, each with its own names.
TEST(Similarity, TheMatchingRegionsOfARenamedCopyAreItsWholeShaderSideBySide) {
    const std::string frag = "#version 330 core\n"                               // 1
                             "in vec3 NormSCO;\n"                                // 2
                             "in vec3 vertSCO;\n"                                // 3
                             "out vec4 FragColor;\n"                             // 4
                             "uniform vec3 posFocus;\n"                          // 5
                             "uniform vec3 colFocus;\n"                          // 6
                             "uniform vec3 llumAmbient;\n"                       // 7
                             "uniform vec3 matamb, matdiff, matspec;\n"          // 8
                             "uniform float matshin;\n"                          // 9
                             "vec3 Ambient() { return llumAmbient * matamb; }\n" // 10
                             "vec3 Difus(vec3 N, vec3 L) {\n"                    // 11
                             "    float d = max(0.0, dot(N, L));\n"              // 12
                             "    return colFocus * matdiff * d;\n"              // 13
                             "}\n"                                               // 14
                             "vec3 Especular(vec3 N, vec3 L, vec3 v) {\n"        // 15
                             "    if (dot(N, L) <= 0.0) return vec3(0.0);\n"     // 16
                             "    vec3 R = reflect(-L, N);\n"                    // 17
                             "    return colFocus * matspec * pow(max(0.0, dot(R, v)), matshin);\n"
                             "}\n"             // 19
                             "void main() {\n" // 20
                             "    vec3 N = normalize(NormSCO), L = normalize(posFocus - vertSCO);\n"
                             "    FragColor = vec4(Ambient() + Difus(N, L) + Especular(N, L, "
                             "normalize(-vertSCO)), 1.0); }\n"; // 22
    const std::map<std::string, std::string> names = {
        {"NormSCO", "nSCO"}, {"vertSCO", "pSCO"}, {"FragColor", "sortida"}, {"posFocus", "focus"},
        {"Ambient", "Amb"},  {"Difus", "Dif"},    {"Especular", "Esp"},     {"matshin", "brill"}};
    const std::string copy = "// Practica 2\n// la meva versio\n" + renamed(frag, names);
    const std::vector<Fingerprints> cls = {fingerprint("", frag), fingerprint("", copy)};
    const std::vector<SimilarPair> pairs = similarPairs(cls, {});
    ASSERT_EQ(pairs.size(), 1u);
    ASSERT_EQ(pairs[0].spans.size(), 1u) << pairs[0].regions.size();
    const SimilarPair::Region& g = pairs[0].spans[0];
    EXPECT_EQ(g.stageA, 1);
    EXPECT_EQ(g.stageB, 1);
    EXPECT_EQ(g.firstA, 1);
    EXPECT_EQ(g.lastA, 22);
    EXPECT_EQ(g.firstB, 3);
    EXPECT_EQ(g.lastB, 24);
    EXPECT_EQ(pairs[0].regions, std::vector<std::string>{"fragment 1-22 ~ fragment 3-24"});

    std::string csv;
    const std::string h = similarSection(pairs, {"Laia", "Pau"}, {{"", frag}, {"", copy}}, csv);
    const std::size_t left = h.find("<pre class=\"code\" data-lines=\"1-22\">");
    const std::size_t right = h.find("<pre class=\"code\" data-lines=\"3-24\">");
    ASSERT_NE(left, std::string::npos) << h;
    ASSERT_NE(right, std::string::npos) << h;
    const std::string a = h.substr(left, h.find("</pre>", left) - left);
    const std::string b = h.substr(right, h.find("</pre>", right) - right);
    // Each side its own code: the original's names on the left, the copy's on the right, the
    // comments above the copy's region left out.
    EXPECT_NE(a.find("<span class=\"n\">17</span>    vec3 R = reflect(-L, N);"), std::string::npos)
        << a;
    EXPECT_NE(b.find("<span class=\"n\">19</span>    vec3 R = reflect(-L, N);"), std::string::npos)
        << b;
    EXPECT_NE(a.find("vec3 Difus(vec3 N, vec3 L)"), std::string::npos) << a;
    EXPECT_NE(b.find("vec3 Dif(vec3 N, vec3 L)"), std::string::npos) << b;
    EXPECT_EQ(b.find("Practica"), std::string::npos) << b;
    EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 22);
    EXPECT_EQ(std::count(b.begin(), b.end(), '\n'), 22);
    EXPECT_NE(csv.find("Laia,Pau,1.00,no,fragment 1-22 ~ fragment 3-24"), std::string::npos) << csv;
}
