// The batch's own sentences in the teacher's language (--lang): a row's reason and a
// diagnosis's sentence through the catalogue (src/core/Messages.cpp).
#include "BatchHtml.h"

#include "llum/core/Messages.h"

#include <regex>

namespace llum::check {

namespace {

// One reason llum writes, without "; " in it.
std::string localisedPart(const std::string& part, Language lang) {
    static const std::regex pair(
        R"(expected one \.vert and one \.frag, found (\d+) and (\d+)( that cannot be told apart: (.*)| \(left aside: (.*)\))?)");
    static const std::regex budget(
        R"(took longer than (\d+) s in all \(the submission's budget: .*\); stopped)");
    static const std::regex own(
        R"(llum's own error, not the student's(?: \(please report it\))?: (.*))");
    static const std::regex archive(
        R"((.*): an archive; this llum was built without libarchive(?: \(LLUM_WITH_LIBARCHIVE\))?: (?:unpack it first|not unpacked))");
    static const std::regex link(R"(a symbolic link(.*) that cannot be followed: (.*))");
    std::smatch m;
    if (std::regex_match(part, m, pair)) {
        const std::string base = message("reason.expected-pair", lang, {m[1], m[2]});
        if (m[4].matched)
            return message("reason.cannot-tell", lang, {base, m[4]});
        if (m[5].matched)
            return message("reason.left-aside", lang, {base, m[5]});
        return base;
    }
    if (part == message("reason.skeleton", Language::English))
        return message("reason.skeleton", lang);
    if (part == message("reason.interrupted", Language::English))
        return message("reason.interrupted", lang);
    if (std::regex_match(part, m, budget))
        return message("reason.budget", lang, {m[1]});
    if (std::regex_match(part, m, own))
        return message("reason.own-error", lang, {m[1]});
    if (std::regex_match(part, m, archive))
        return message("reason.no-archives", lang, {m[1]});
    if (std::regex_match(part, m, link))
        return message("reason.link", lang, {m[1]}) + ": " + m[2].str();
    return part;
}

} // namespace

std::string localisedReason(const std::string& reason, Language lang) {
    if (lang == Language::English)
        return reason;
    // A reason and what was left out beside it, "; " between them; the pairs that cannot be
    // told apart have "; " between them too, so those go whole.
    if (reason.find(" that cannot be told apart: ") != std::string::npos)
        return localisedPart(reason, lang);
    // Split at "; " outside parentheses (the budget's reason has one inside its own).
    std::string out, part;
    int depth = 0;
    for (std::size_t i = 0; i < reason.size(); ++i) {
        const char c = reason[i];
        depth += c == '(' ? 1 : c == ')' ? -1 : 0;
        if (depth <= 0 && c == ';' && i + 1 < reason.size() && reason[i + 1] == ' ') {
            out += localisedPart(part, lang) + "; ";
            part.clear();
            ++i;
            continue;
        }
        part += c;
    }
    return out + localisedPart(part, lang);
}

std::string mistakeSentence(const std::string& id, Language lang, const std::string& fallback) {
    return hasMessage("mistake." + id) ? message("mistake." + id, lang) : fallback;
}

} // namespace llum::check
