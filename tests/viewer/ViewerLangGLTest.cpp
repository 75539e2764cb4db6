// `llum view --lang` and the script's `lang` in a real window (xvfb-run, as ViewerGLTest):
// every word the window draws (ImGui's log of the panel, the inspector and the keys, then
// the views' labels and the corner: the script's `panel-text`) is the catalogue's Catalan
// (llum/core/Messages.h), with none of its English left, the same frame drawn in English for
// comparison.
#include "cli/CliRun.h"

#include "llum/core/Messages.h"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace llum::test;
using llum::Language;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

// The panel's text without the lines of `llum explain`'s own text (printed by `inspect` on
// stdout, in English by design: its formulas' words are the lecture's).
std::string withoutLines(const std::string& text, const std::string& explained) {
    std::set<std::string> drop;
    for (std::string& l : linesOf(explained))
        if (l.find_first_not_of(' ') != std::string::npos)
            drop.insert(std::move(l));
    std::string out;
    for (const std::string& l : linesOf(text))
        if (!drop.count(l))
            out += l + '\n';
    return out;
}

// The ids of the viewer's and the page's words (the catalogue's lab block).
bool labWord(const std::string& id) {
    for (const char* prefix : {"name.", "lab.", "label.", "view.", "key.", "param."})
        if (id.rfind(prefix, 0) == 0)
            return true;
    return false;
}

// A message's text between its placeholders ("{1} triangles, view {2}x{3}" -> " triangles,
// view ", "x"), each at least `shortest` bytes long.
std::vector<std::string> pieces(const std::string& text, std::size_t shortest) {
    std::vector<std::string> out;
    std::string piece;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '{' && i + 2 < text.size() && text[i + 2] == '}') {
            if (piece.size() >= shortest)
                out.push_back(piece);
            piece.clear();
            i += 2;
        } else {
            piece += text[i];
        }
    }
    if (piece.size() >= shortest)
        out.push_back(piece);
    return out;
}

// Whether `text` has `piece` as words of its own ("file" is not in "Core Profile").
bool hasWords(const std::string& text, const std::string& piece) {
    auto letter = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; };
    for (std::size_t at = text.find(piece); at != std::string::npos;
         at = text.find(piece, at + 1)) {
        const bool before = at > 0 && letter(piece.front()) && letter(text[at - 1]);
        const std::size_t end = at + piece.size();
        const bool after = end < text.size() && letter(piece.back()) && letter(text[end]);
        if (!before && !after)
            return true;
    }
    return false;
}

struct Drawn {
    std::string en, ca; // every word drawn, explain's own lines left out
};

// One run: the same split, inspected pixel and keys drawn in English, then in Catalan.
Drawn drawnWords(const std::string& name, const std::vector<std::string>& extra) {
    const fs::path dir = freshDir(name);
    const fs::path en = dir / "en.txt", ca = dir / "ca.txt";
    writeText(dir / "script.txt", "split gouraud phong\n"
                                  "heatmap on\n"
                                  "help on\n"
                                  "inspect 80 500\n"
                                  "lang en\n"
                                  "wait 3\n"
                                  "panel-text " +
                                      en.string() +
                                      "\n"
                                      "lang ca\n"
                                      "wait 3\n"
                                      "panel-text " +
                                      ca.string() + "\nwindow-screenshot " +
                                      (dir / "ca.png").string() + "\nquit\n");
    std::vector<std::string> args = {"view", "--size", "480x1000"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--script", (dir / "script.txt").string()});
    const RunResult r = runLlum(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return {withoutLines(readText(en), r.out), withoutLines(readText(ca), r.out)};
}

} // namespace

TEST(ViewerLangGL, ThePanelLabelsInspectorAndKeysAreCatalanWithNoEnglishLeft) {
    const Drawn d = drawnWords("viewer_lang_ca", {});
    ASSERT_FALSE(d.en.empty());
    ASSERT_FALSE(d.ca.empty());
    // The log holds what the window drew: a few of each part, word for word.
    for (const char* en : {"Shading and view", "Lights", "Pixel inspector", "this help",
                           "0: gouraud, vertex normals, phong R.v", "2: difference |left - right|"})
        EXPECT_NE(d.en.find(en), std::string::npos) << en << "\n" << d.en;
    for (const char* ca :
         {"Ombrejat i vista", "Focus", "Inspector de píxels", "aquesta ajuda",
          "0: gouraud, normals per vèrtex, phong R.v", "2: diferència |esquerra - dreta|",
          "Vista dividida", "píxel (80, 500) de la vista 0: llum explain"})
        EXPECT_NE(d.ca.find(ca), std::string::npos) << ca << "\n" << d.ca;

    // Every Catalan word shared with any Catalan text of the catalogue is not English left.
    std::vector<std::string> catalan;
    for (const std::string& id : llum::messageIds())
        catalan.push_back(llum::messageText(id, Language::Catalan));
    auto inCatalan = [&](const std::string& piece) {
        for (const std::string& c : catalan)
            if (c.find(piece) != std::string::npos)
                return true;
        return false;
    };
    int translated = 0;
    for (const std::string& id : llum::messageIds()) {
        if (!labWord(id))
            continue;
        const std::string en = llum::messageText(id, Language::English);
        const std::string ca = llum::messageText(id, Language::Catalan);
        if (en == ca)
            continue;
        bool drawn = false; // drawn in the English frame
        for (const std::string& p : pieces(en, 4)) {
            if (hasWords(d.en, p))
                drawn = true;
            if (!inCatalan(p))
                EXPECT_FALSE(hasWords(d.ca, p)) << id << ": \"" << p << "\" is still English\n"
                                                << d.ca;
        }
        translated += drawn;
    }
    // Most of the panel's words were on screen in English, and none of them in Catalan (a
    // log that caught nothing fails here).
    EXPECT_GE(translated, 60) << d.en;
}

TEST(ViewerLangGL, TheLangOptionStartsInItsLanguage) {
    const fs::path dir = freshDir("viewer_lang_es");
    writeText(dir / "script.txt", "wait 2\npanel-text " + (dir / "es.txt").string() + "\nquit\n");
    const RunResult r = runLlum(
        {"view", "--size", "320x200", "--lang", "es", "--script", (dir / "script.txt").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string es = readText(dir / "es.txt");
    EXPECT_NE(es.find("Sombreado y vista"), std::string::npos) << es;
    EXPECT_NE(es.find("Focos"), std::string::npos) << es;
    EXPECT_EQ(es.find("Shading and view"), std::string::npos) << es;
}

TEST(ViewerLangGL, AnUnknownLanguageIsAUsageErrorNamingTheAcceptedOnes) {
    const RunResult r = runLlum({"view", "--lang", "fr"});
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("--lang: expected ca, es or en, got \"fr\""), std::string::npos) << r.err;
}
