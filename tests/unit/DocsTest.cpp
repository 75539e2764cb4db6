// A doc that states a value is checked against the code's value: docs/scene-format.md's
// description of the built-in default scene is read and compared with defaultScene().
// Every relative link in README.md and docs/*.md leads to a file that exists and, with a
// #section, to a heading of that file; no doc points to a contract outside the repository.
#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::filesystem::path ROOT = std::filesystem::path(LLUM_TEST_DATA_DIR) / ".." / "..";

std::string readDoc(const char* name) {
    std::ifstream in(ROOT / "docs" / name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string defaultSceneSection() {
    const std::string doc = readDoc("scene-format.md");
    const std::size_t start = doc.find("## The built-in default scene");
    const std::size_t end = doc.find("\n## ", start + 1);
    if (start == std::string::npos)
        return {};
    std::string section = doc.substr(start, end - start);
    for (char& c : section)
        if (c == '\n')
            c = ' ';
    return section;
}

// The three numbers of the first "(x, y, z)" after `lead` in `text`.
glm::vec3 vectorAfter(const std::string& text, const std::string& lead) {
    const std::regex re(lead + R"(\s*\(\s*(-?[0-9.]+),\s*(-?[0-9.]+),\s*(-?[0-9.]+)\))");
    std::smatch m;
    if (!std::regex_search(text, m, re))
        throw std::runtime_error("docs/scene-format.md: no \"" + lead + " (x, y, z)\"");
    return {std::stof(m[1]), std::stof(m[2]), std::stof(m[3])};
}

void expectVec(glm::vec3 doc, glm::vec3 code, const char* what) {
    for (int i = 0; i < 3; ++i)
        EXPECT_FLOAT_EQ(doc[i], code[i]) << what << " component " << i;
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// README.md and every docs/*.md, as paths relative to ROOT ("README.md", "docs/model.md").
std::vector<std::string> markdownFiles() {
    std::vector<std::string> files{"README.md"};
    for (const auto& e : std::filesystem::directory_iterator(ROOT / "docs"))
        if (e.is_regular_file() && e.path().extension() == ".md")
            files.push_back("docs/" + e.path().filename().string());
    std::sort(files.begin(), files.end());
    return files;
}

// The lines of a Markdown text that GitHub renders as text: fenced code blocks (``` or ~~~)
// and lines indented four spaces or more (indented code) are left out.
std::vector<std::string> proseLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    bool fenced = false;
    while (std::getline(in, line)) {
        const std::size_t first = line.find_first_not_of(' ');
        const std::string rest = first == std::string::npos ? "" : line.substr(first);
        if (first != std::string::npos && first < 4 &&
            (rest.rfind("```", 0) == 0 || rest.rfind("~~~", 0) == 0)) {
            fenced = !fenced;
            continue;
        }
        if (fenced || line.rfind("    ", 0) == 0 || line.rfind("\t", 0) == 0)
            continue;
        lines.push_back(line);
    }
    return lines;
}

// A line without its `code spans`.
std::string withoutCode(const std::string& line) {
    static const std::regex code("`[^`]*`");
    return std::regex_replace(line, code, "");
}

// Reads one UTF-8 code point at text[i] (advancing i); an invalid byte is returned as is.
char32_t nextCodePoint(const std::string& text, std::size_t& i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = byte(i);
    int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
    if (i + extra >= text.size())
        extra = 0;
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k)
        cp = (cp << 6) | (byte(i + k) & 0x3F);
    i += 1 + extra;
    return cp;
}

void appendUtf8(std::string& out, char32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

// GitHub's anchor for a heading's text: lower case, each space a '-', punctuation and symbols
// dropped (letters, digits, '-' and '_' stay, accented letters too). The Latin-1 and general
// punctuation blocks are the non-ASCII symbols these docs use (·, —, ’, §, ×, →, ≤).
std::string anchorOf(const std::string& heading) {
    std::string out;
    std::size_t i = 0;
    while (i < heading.size()) {
        char32_t cp = nextCodePoint(heading, i);
        if (cp < 0x80) {
            const char c = static_cast<char>(cp);
            if (c == ' ')
                out += '-';
            else if (c == '-' || c == '_' || std::isalnum(static_cast<unsigned char>(c)))
                out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            continue;
        }
        const bool latin1Symbol = cp >= 0xA0 && cp <= 0xBF && cp != 0xAA && cp != 0xB2 &&
                                  cp != 0xB3 && cp != 0xB5 && cp != 0xB9 && cp != 0xBA;
        const bool symbol = latin1Symbol || cp == 0xD7 || cp == 0xF7 ||
                            (cp >= 0x2000 && cp < 0x2070) || (cp >= 0x20A0 && cp < 0x2C00);
        if (symbol)
            continue;
        if ((cp >= 0xC0 && cp <= 0xDE && cp != 0xD7))
            cp += 0x20; // Latin-1 capitals
        appendUtf8(out, cp);
    }
    return out;
}

// The anchors a Markdown file's headings produce (a repeated one gets -1, -2, ...), and any
// <a name="..."> or id="..." given in it.
std::set<std::string> anchorsOf(const std::string& text) {
    std::set<std::string> anchors;
    static const std::regex heading(R"(^ {0,3}#{1,6}\s+(.*?)\s*#*\s*$)");
    static const std::regex html(R"re((?:name|id)="([^"]+)")re");
    static const std::regex linkTarget(R"(\]\([^)]*\))");
    for (const std::string& line : proseLines(text)) {
        std::smatch m;
        if (std::regex_match(line, m, heading)) {
            // a link in a heading shows its text only
            const std::string shown = std::regex_replace(m[1].str(), linkTarget, "]");
            std::string cleaned;
            for (char c : shown)
                if (c != '[' && c != ']')
                    cleaned += c;
            const std::string base = anchorOf(cleaned);
            std::string a = base;
            for (int n = 1; anchors.count(a); ++n)
                a = base + "-" + std::to_string(n);
            anchors.insert(a);
        }
        for (std::sregex_iterator it(line.begin(), line.end(), html), end; it != end; ++it)
            anchors.insert((*it)[1].str());
    }
    return anchors;
}

// Each relative link (or image) of a Markdown file that does not resolve: "TARGET: why".
std::vector<std::string> brokenLinks(const std::filesystem::path& root, const std::string& file) {
    std::vector<std::string> broken;
    const std::filesystem::path dir = (root / file).parent_path();
    static const std::regex link(R"(\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\))");
    static const std::regex scheme(R"(^[a-zA-Z][a-zA-Z0-9+.-]*:)");
    for (const std::string& raw : proseLines(readFile(root / file))) {
        const std::string line = withoutCode(raw);
        for (std::sregex_iterator it(line.begin(), line.end(), link), end; it != end; ++it) {
            const std::string target = (*it)[1].str();
            if (std::regex_search(target, scheme))
                continue; // https:, mailto:: not a file of the repository
            const std::size_t hash = target.find('#');
            const std::string path = target.substr(0, hash);
            const std::string anchor = hash == std::string::npos ? "" : target.substr(hash + 1);
            if (!path.empty() && path[0] == '/') {
                broken.push_back(
                    target +
                    ": an absolute path (GitHub resolves it from the site, not the repository)");
                continue;
            }
            const std::filesystem::path resolved = path.empty() ? root / file : dir / path;
            if (!std::filesystem::exists(resolved)) {
                broken.push_back(target + ": no such file");
                continue;
            }
            if (anchor.empty())
                continue;
            if (resolved.extension() != ".md") {
                broken.push_back(target + ": a #section of a file that is not Markdown");
                continue;
            }
            if (!anchorsOf(readFile(resolved)).count(anchor))
                broken.push_back(target + ": no heading of " + resolved.filename().string() +
                                 " makes #" + anchor);
        }
    }
    return broken;
}

} // namespace

TEST(Docs, TheDefaultSceneIsDescribedWithTheCodesValues) {
    const std::string section = defaultSceneSection();
    ASSERT_FALSE(section.empty()) << "docs/scene-format.md has no default scene section";
    const llum::Scene scene = llum::defaultScene();
    ASSERT_EQ(scene.lights.size(), 1u);
    expectVec(vectorAfter(section, "world space at"), scene.lights[0].position, "light");
    expectVec(vectorAfter(section, "camera at"), scene.camera.eye, "camera eye");
    expectVec(vectorAfter(section, "looking at"), scene.camera.target, "camera target");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(section, m, std::regex(R"(`fovy` ([0-9.]+))")));
    EXPECT_FLOAT_EQ(std::stof(m[1]), scene.camera.fovy);
    ASSERT_TRUE(std::regex_search(section, m, std::regex(R"(ambient ([0-9.]+))")));
    EXPECT_FLOAT_EQ(std::stof(m[1]), scene.ambient.x);
    EXPECT_NE(section.find(std::string("`") + llum::toString(scene.shading) + "`"),
              std::string::npos)
        << llum::toString(scene.shading);
}

// Every public header, include/llum/<layer>/X.h, has its row "| <layer>/X.h |" in
// docs/architecture.md's tables of headers, and every row names a header that exists; no
// header is left flat in include/llum/.
TEST(Docs, TheArchitectureNamesEveryPublicHeader) {
    const std::string doc = readDoc("architecture.md");
    ASSERT_FALSE(doc.empty());
    std::set<std::string> headers;
    for (const auto& layer : std::filesystem::directory_iterator(ROOT / "include" / "llum")) {
        EXPECT_TRUE(layer.is_directory())
            << layer.path().filename() << " is in include/llum/, not in a layer's folder";
        if (!layer.is_directory())
            continue;
        for (const auto& e : std::filesystem::directory_iterator(layer.path()))
            if (e.path().extension() == ".h")
                headers.insert(layer.path().filename().string() + "/" +
                               e.path().filename().string());
    }
    for (const std::string& h : headers)
        EXPECT_NE(doc.find("| " + h + " |"), std::string::npos)
            << h << " is not in docs/architecture.md's tables of headers";
    const std::regex row(R"(\n\| ([a-z]+/[A-Za-z0-9_]+\.h) \|)");
    int rows = 0;
    for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator();
         ++it, ++rows)
        EXPECT_EQ(headers.count((*it)[1].str()), 1u)
            << (*it)[1].str() << " is in docs/architecture.md but not in include/llum/";
    EXPECT_EQ(rows, int(headers.size()));
    EXPECT_GT(headers.size(), 60u);
}

TEST(Docs, AnchorsFollowGitHubsRule) {
    EXPECT_EQ(anchorOf("Perspective-correct vs the lecture's formulas"),
              "perspective-correct-vs-the-lectures-formulas");
    EXPECT_EQ(anchorOf("The viewer: the bunny at 1280x720 in `phong`"),
              "the-viewer-the-bunny-at-1280x720-in-phong");
    EXPECT_EQ(anchorOf("Your shaders, live (for students)"), "your-shaders-live-for-students");
    EXPECT_EQ(anchorOf("Càlcul color en VS: limitacions"), "càlcul-color-en-vs-limitacions");
    EXPECT_EQ(anchorOf("Realisme: Il·luminació (2)"), "realisme-illuminació-2");
    EXPECT_EQ(anchorOf("`MUT_*` and snake_case"), "mut_-and-snake_case");
    const std::set<std::string> a =
        anchorsOf("# Title\n\n## Notes\n\n```\n## not a heading\n```\n\n## Notes\n");
    EXPECT_EQ(a, (std::set<std::string>{"title", "notes", "notes-1"}));
}

TEST(Docs, TheLinkCheckerFindsABrokenLink) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("llum-docs-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "docs");
    std::ofstream(dir / "docs" / "a.md") << "# A page\n\n## Its section\n";
    std::ofstream(dir / "docs" / "b.md")
        << "[ok](a.md) [ok](a.md#its-section) [ok](#here) `[code](missing.md)`\n\n"
           "    [indented code](missing.md)\n\n"
           "[gone](missing.md) [no section](a.md#nowhere) ![no image](img/none.png)\n\n"
           "[web](https://example.org/x.md)\n\n## Here\n";
    const std::vector<std::string> broken = brokenLinks(dir, "docs/b.md");
    std::filesystem::remove_all(dir);
    ASSERT_EQ(broken.size(), 3u) << ::testing::PrintToString(broken);
    EXPECT_EQ(broken[0].rfind("missing.md:", 0), 0u);
    EXPECT_EQ(broken[1].rfind("a.md#nowhere:", 0), 0u);
    EXPECT_EQ(broken[2].rfind("img/none.png:", 0), 0u);
}

TEST(Docs, EveryRelativeLinkResolves) {
    int files = 0;
    for (const std::string& file : markdownFiles()) {
        ++files;
        for (const std::string& b : brokenLinks(ROOT, file))
            ADD_FAILURE() << file << ": " << b;
    }
    EXPECT_GT(files, 10);
}

// The contract is docs/model.md; no doc sends a reader to a specification outside the
// repository.
TEST(Docs, NoDocCitesASpecificationOutsideTheRepository) {
    for (const std::string& file : markdownFiles()) {
        std::istringstream in(readFile(ROOT / file));
        std::string line;
        for (int n = 1; std::getline(in, line); ++n)
            for (const char* cited : {"SPEC.md", "SPEC \xC2\xA7", "SPEC's", "seed lecture"})
                EXPECT_EQ(line.find(cited), std::string::npos)
                    << file << ":" << n << ": cites \"" << cited << "\": link to docs/model.md";
    }
}

TEST(Docs, TheConfusionMatrixHoldsItsDiagonalForEveryLabelledPair) {
    // docs/check-confusion.md is written by bench/Confusion.cpp from tests/data/labels.json:
    // each labelled pair has its row, with the labels' ids as expected and llum's the same
    // ("ok"), and nothing off the diagonal. A label added without running the tool again, or
    // a run that names another id, fails here.
    const std::string doc = readDoc("check-confusion.md");
    ASSERT_FALSE(doc.empty());
    std::ifstream in(std::filesystem::path(LLUM_TEST_DATA_DIR) / "labels.json");
    std::stringstream text;
    text << in.rdbuf();
    const std::string labels = text.str();
    const std::regex entry(
        R"re(\{"pair": "([^"]+)", "verdict": "(pass|fail)", "ids": \[([^\]]*)\]\})re");
    int pairs = 0;
    for (std::sregex_iterator it(labels.begin(), labels.end(), entry), end; it != end; ++it) {
        ++pairs;
        const std::string pair = (*it)[1], verdict = (*it)[2];
        std::vector<std::string> ids;
        const std::string list = (*it)[3];
        const std::regex quoted("\"([^\"]+)\"");
        for (std::sregex_iterator q(list.begin(), list.end(), quoted), qend; q != qend; ++q)
            ids.push_back((*q)[1]);
        std::sort(ids.begin(), ids.end());
        std::string expected;
        for (const std::string& id : ids)
            expected += (expected.empty() ? "" : ", ") + ("`" + id + "`");
        if (expected.empty())
            expected = "—";
        const std::string row = "| `" + pair + "` | " + verdict + " (" + verdict + ") | " +
                                expected + " | " + expected + " | ";
        const std::size_t at = doc.find(row);
        ASSERT_NE(at, std::string::npos) << row;
        const std::size_t eol = doc.find('\n', at);
        EXPECT_NE(doc.substr(at, eol - at).find("| ok |"), std::string::npos) << row;
    }
    EXPECT_GE(pairs, 20);
    EXPECT_EQ(doc.find("**differs**"), std::string::npos);
    EXPECT_NE(doc.find("Every pair as its labels say."), std::string::npos);
    // Off the diagonal: each matrix row has one count, in its own column.
    const std::size_t matrix = doc.find("| expected \\ named |");
    ASSERT_NE(matrix, std::string::npos);
    std::istringstream lines(doc.substr(matrix));
    std::string header, line;
    std::getline(lines, header);
    std::vector<std::string> columns;
    for (std::size_t p = header.find("`"); p != std::string::npos;
         p = header.find("`", header.find("`", p + 1) + 1))
        columns.push_back(header.substr(p + 1, header.find("`", p + 1) - p - 1));
    std::getline(lines, line); // | --- |
    int rows = 0;
    while (std::getline(lines, line) && line.rfind("| `", 0) == 0) {
        ++rows;
        const std::string id = line.substr(3, line.find('`', 3) - 3);
        std::vector<std::string> cells;
        std::size_t p = line.find('|', 1);
        while (p != std::string::npos) {
            const std::size_t q = line.find('|', p + 1);
            if (q == std::string::npos)
                break;
            std::string c = line.substr(p + 1, q - p - 1);
            c.erase(std::remove(c.begin(), c.end(), ' '), c.end());
            cells.push_back(c);
            p = q;
        }
        ASSERT_EQ(cells.size(), columns.size()) << line;
        for (std::size_t c = 0; c < cells.size(); ++c)
            EXPECT_EQ(!cells[c].empty(), columns[c] == id) << id << " named as " << columns[c];
    }
    EXPECT_GE(rows, 10);
}
