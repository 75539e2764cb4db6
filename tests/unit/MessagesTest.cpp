// llum's message catalogue (llum/core/Messages.h): every id in the three languages, the same
// placeholders in each, a few messages checked word for word.
#include "llum/core/Messages.h"

#include <gtest/gtest.h>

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
