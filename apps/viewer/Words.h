#pragma once
// The viewer's words in the student's language (--lang, the script's `lang`), from llum's one
// message catalogue (llum/core/Messages.h), which the page and `llum check --lang` read too.
#include "llum/core/Messages.h"

#include <string>
#include <string_view>
#include <vector>

namespace llum::viewer {

/// The catalogue's text for `id` (static storage: fit for ImGui's `const char*`).
inline const char* tr(Language language, std::string_view id) {
    return messageText(id, language);
}

/// The text with `{1}`, `{2}` ... filled in.
inline std::string tr(Language language, std::string_view id,
                      const std::vector<std::string>& args) {
    return message(id, language, args);
}

/// A widget's label: the words shown, then "##" and the id, so that a widget keeps its ImGui
/// id (its open or closed state, its focus) when the language changes.
inline std::string widget(Language language, std::string_view id) {
    return std::string(messageText(id, language)) + "##" + std::string(id);
}

/// A vocabulary name as shown ("eye" -> "ull (SCO)"): the catalogue's `name.NAME` where it
/// has one (gouraud, phong, flat are the lecture's names in every language).
inline std::string shownName(Language language, std::string_view name) {
    const std::string id = "name." + std::string(name);
    return hasMessage(id) ? std::string(messageText(id, language)) : std::string(name);
}

} // namespace llum::viewer
