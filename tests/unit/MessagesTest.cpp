// llum's message catalogue (llum/core/Messages.h): every id in the three languages, the same
// placeholders in each, a few messages checked word for word.
#include "llum/core/Messages.h"

#include "llum/core/BitmapFont.h"
#include "llum/core/Image.h"
#include "llum/core/Names.h"
#include "llum/core/Primitives.h"

#include <gtest/gtest.h>

#include <glm/vec3.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <regex>
#include <set>
#include <stdexcept>

using llum::Language;
using llum::message;

namespace {

std::set<std::string> placeholders(const std::string& text) {
    std::set<std::string> found;
    const std::regex brace(R"(\{\d+\})");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), brace);
         it != std::sregex_iterator(); ++it)
        found.insert(it->str());
    return found;
}

} // namespace

TEST(Messages, EveryIdInEachLanguageWithTheSamePlaceholders) {
    const std::vector<std::string> ids = llum::messageIds();
    ASSERT_GE(ids.size(), 40u);
    EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), ids.size()) << "an id twice";
    for (const std::string& id : ids) {
        const std::string en = message(id, Language::English);
        const std::string ca = message(id, Language::Catalan);
        const std::string es = message(id, Language::Spanish);
        EXPECT_FALSE(en.empty() || ca.empty() || es.empty()) << id;
        EXPECT_EQ(placeholders(ca), placeholders(en)) << id;
        EXPECT_EQ(placeholders(es), placeholders(en)) << id;
    }
}

TEST(Messages, AFewWordForWordInEachLanguage) {
    EXPECT_EQ(message("verdict.pass", Language::English), "pass");
    EXPECT_EQ(message("verdict.pass", Language::Catalan), "correcte");
    EXPECT_EQ(message("verdict.pass", Language::Spanish), "correcto");
    EXPECT_EQ(message("verdict.no-pair", Language::English), "no pair");
    EXPECT_EQ(message("verdict.no-pair", Language::Catalan), "sense parell");
    EXPECT_EQ(message("verdict.no-pair", Language::Spanish), "sin par");
    EXPECT_EQ(message("report.shown", Language::English, {"3", "40"}), "3 of 40 shown");
    EXPECT_EQ(message("report.shown", Language::Catalan, {"3", "40"}), "3 de 40 mostrats");
    EXPECT_EQ(message("report.shown", Language::Spanish, {"3", "40"}), "3 de 40 mostrados");
    EXPECT_EQ(message("feedback.probes-fail", Language::Catalan, {"plain grazing"}),
              "proves que fallen: plain grazing");
    EXPECT_EQ(message("mistake.normal-not-renormalized", Language::Catalan),
              "la normal interpolada no es torna a normalitzar al fragment shader");
    EXPECT_EQ(message("mistake.normal-not-renormalized", Language::Spanish),
              "la normal interpolada no se vuelve a normalizar en el fragment shader");
    EXPECT_EQ(message("mistake.normal-not-renormalized", Language::English),
              "the interpolated normal is not normalised again in the fragment shader");
    // An argument that holds a placeholder's text is not substituted again.
    EXPECT_EQ(message("report.out-of", Language::English, {"{1}"}), "out of {1}");
}

TEST(Messages, LanguagesByCodeAndUnknownIds) {
    for (const char* code : {"en", "ca", "es"})
        EXPECT_STREQ(llum::languageCode(llum::parseLanguage(code).value()), code);
    EXPECT_FALSE(llum::parseLanguage("fr"));
    EXPECT_FALSE(llum::parseLanguage("CA"));
    EXPECT_FALSE(llum::parseLanguage(""));
    EXPECT_TRUE(llum::hasMessage("mistake.light-not-in-eye-space"));
    EXPECT_FALSE(llum::hasMessage("mistake.no-such-mistake"));
    EXPECT_THROW(message("mistake.no-such-mistake", Language::Catalan), std::out_of_range);
}

namespace {

const std::filesystem::path ROOT = std::filesystem::path(LLUM_TEST_DATA_DIR) / ".." / "..";

std::string sourceText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

// The viewer (tr/widget), the split views' labels and the page (data-msg, say('...')) name
// their words by id: each id they name is the catalogue's, in the three languages.
TEST(Messages, EveryIdTheViewerAndThePageNameIsInTheCatalogue) {
    const std::regex quoted(
        R"re(["'`]((?:name|lab|label|view|key|param|web)\.[a-z0-9.-]+)["'`])re");
    std::set<std::string> named;
    std::vector<std::filesystem::path> files = {
        ROOT / "src/lab/SplitViews.cpp", ROOT / "web/site/index.html", ROOT / "web/site/page.js"};
    for (const auto& e : std::filesystem::directory_iterator(ROOT / "apps/viewer"))
        files.push_back(e.path());
    for (const std::filesystem::path& f : files) {
        const std::string text = sourceText(f);
        ASSERT_FALSE(text.empty()) << f;
        for (auto it = std::sregex_iterator(text.begin(), text.end(), quoted);
             it != std::sregex_iterator(); ++it) {
            std::string id = (*it)[1].str();
            if (id.back() == '.' || id.ends_with(".png")) // a prefix ("param." + name), a file
                continue;
            named.insert(id);
            EXPECT_TRUE(llum::hasMessage(id)) << f.filename() << " names \"" << id << "\"";
        }
    }
    EXPECT_GE(named.size(), 100u) << "the sources name fewer ids than they draw";
}

// Each primitive's slider ("param." + its parameter's name) and each split label's normals
// ("label.normals." + the mode) is looked up by a name made in code.
TEST(Messages, EveryPrimitiveParameterAndNormalsModeHasItsWords) {
    for (int p = 0; p <= int(llum::Primitive::Teapot); ++p)
        for (const llum::PrimitiveParameter& q : llum::primitiveInfo(llum::Primitive(p)).parameters)
            EXPECT_TRUE(llum::hasMessage("param." + std::string(q.name))) << q.name;
    for (const llum::Named<llum::NormalsMode>& n : llum::namesOf<llum::NormalsMode>())
        EXPECT_TRUE(llum::hasMessage("label.normals." + std::string(n.name))) << n.name;
    for (const char* space : {"world", "eye"})
        EXPECT_TRUE(llum::hasMessage(std::string("name.") + space));
}

TEST(Messages, TheTextAsHeldIsTheMessageWithoutArguments) {
    for (const std::string& id : llum::messageIds())
        for (Language l : {Language::English, Language::Catalan, Language::Spanish})
            if (placeholders(message(id, l)).empty())
                EXPECT_EQ(std::string(llum::messageText(id, l)), message(id, l)) << id;
    EXPECT_EQ(std::string(llum::messageText("lab.light", Language::Catalan)), "focus {1}");
    EXPECT_EQ(message("lab.light", Language::Catalan, {"0"}), "focus 0");
    EXPECT_EQ(message("view.summary", Language::Spanish, {"12", "640", "480"}),
              "12 triángulos, vista 640x480");
    EXPECT_THROW(llum::messageText("view.no-such-word", Language::English), std::out_of_range);
}

// The split views' labels are drawn with stb_easy_font (ASCII): a Catalan letter is drawn as
// its base letter, at its width, not read past the font's table.
TEST(Messages, ALabelsLatinLettersAreDrawnAsTheirBaseLetters) {
    const llum::BitmapFont font(1);
    EXPECT_EQ(font.width("normals per vèrtex"), font.width("normals per vertex"));
    EXPECT_EQ(font.width("il·luminació"), font.width("il.luminacio"));
    EXPECT_EQ(font.width("¿señal?"), font.width("?senal?"));
    llum::Image a(120, 16), b(120, 16);
    font.draw(a, 0, 0, "diferència", glm::vec3(1.0f));
    font.draw(b, 0, 0, "diferencia", glm::vec3(1.0f));
    EXPECT_EQ(a.pixels, b.pixels);
}

// Every diagnosis id docs/check.md documents (its two tables of ids: the program's reading
// and the diagnoses) has its sentence, "mistake.<id>", in the three languages: what --lang
// writes for it in the feedback and the report.
TEST(Messages, EveryDocumentedDiagnosisIdHasItsSentence) {
    std::ifstream in(std::filesystem::path(LLUM_TEST_DATA_DIR) / ".." / ".." / "docs" / "check.md");
    ASSERT_TRUE(in) << "docs/check.md";
    std::set<std::string> ids;
    std::string line;
    bool inTable = false;
    const std::regex id(R"(`([a-z]+(?:-[a-z]+)+|[a-z]+)`)");
    while (std::getline(in, line)) {
        if (line == "| id | meaning |" || line == "| id | the value at its line equals |") {
            inTable = true;
            continue;
        }
        if (line.rfind("#", 0) == 0) { // a table's rows go on after a paragraph, to a heading
            inTable = false;
            continue;
        }
        if (!inTable || line.rfind("| `", 0) != 0)
            continue;
        // The first cell: one id or several (`no-specular`, `no-ambient`, `no-diffuse`).
        const std::string cell = line.substr(2, line.find(" |", 2) - 2);
        for (auto it = std::sregex_iterator(cell.begin(), cell.end(), id);
             it != std::sregex_iterator(); ++it)
            ids.insert((*it)[1]);
    }
    EXPECT_GE(ids.size(), 28u) << ids.size();
    for (const char* known : {"light-not-in-eye-space", "no-diffuse", "uninitialised-variable",
                              "light-times-model-only", "timeout", "stage-unknown"})
        EXPECT_TRUE(ids.count(known)) << known;
    for (const std::string& i : ids) {
        EXPECT_TRUE(llum::hasMessage("mistake." + i)) << "no sentence for the id " << i;
        if (llum::hasMessage("mistake." + i))
            EXPECT_NE(message("mistake." + i, Language::Catalan),
                      message("mistake." + i, Language::English))
                << i;
    }
}
