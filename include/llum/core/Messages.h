#pragma once
// One catalogue of the messages llum shows a teacher or a student in English, Catalan and
// Spanish (the course is taught in Catalan), keyed by message id: what `llum check --lang`
// writes in the batch's report and feedback, and what the viewer and the page can use.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace llum {

enum class Language { English, Catalan, Spanish };

/// "en", "ca" or "es"; nothing for any other code.
std::optional<Language> parseLanguage(std::string_view code);
const char* languageCode(Language language);

/// Whether the catalogue has `id`.
bool hasMessage(std::string_view id);
/// The message `id` in `language`, `{1}`, `{2}` ... replaced by `args` in order. Throws
/// std::out_of_range naming an id the catalogue does not have.
std::string message(std::string_view id, Language language,
                    const std::vector<std::string>& args = {});
/// The message `id` in `language` as the catalogue holds it (placeholders left in), in
/// static storage: for a label drawn every frame. Throws std::out_of_range as message().
const char* messageText(std::string_view id, Language language);
/// Every id of the catalogue, in its order.
std::vector<std::string> messageIds();

} // namespace llum
