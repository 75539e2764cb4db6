#pragma once
// The viewer's words in the student's language (--lang, the script's `lang`) come from llum's
// one message catalogue (llum/core/Messages.h: message, messageText), which the page and
// `llum check --lang` read too; a vocabulary name as shown is lab::shownName.
#include "llum/core/Messages.h"
#include "llum/lab/WindowText.h"

#include <string>
#include <string_view>

namespace llum::viewer {

using lab::shownName;

/// A widget's label: the words shown, then "##" and the id, so that a widget keeps its ImGui
/// id (its open or closed state, its focus) when the language changes.
inline std::string widget(Language language, std::string_view id) {
    return std::string(messageText(id, language)) + "##" + std::string(id);
}

} // namespace llum::viewer
