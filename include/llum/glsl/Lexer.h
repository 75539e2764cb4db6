#pragma once

// The stage's text as tokens, for what glslang does not give: where a statement ends (its
// nodes carry start points only), the bounds checked before glslang sees the text (nesting,
// macros), and the places the trace's instrumentation goes. Comments are skipped; a
// preprocessor directive is one token.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace llum::glsl {

struct Token {
    enum class Kind { Identifier, Number, Punct, Directive };
    Kind kind;
    std::size_t begin, end; ///< bytes of the text
    int line, column;       ///< 1-based, as glslang counts them
};

class Tokens {
  public:
    explicit Tokens(std::string_view text);

    const std::vector<Token>& all() const { return tokens_; }
    std::string_view text(const Token& t) const { return text_.substr(t.begin, t.end - t.begin); }
    bool is(std::size_t i, std::string_view s) const {
        return i < tokens_.size() && text(tokens_[i]) == s;
    }
    /// The first token that starts at or after (line, column); size() when none.
    std::size_t at(int line, int column) const;
    /// The byte offset of (line, column).
    std::size_t offset(int line, int column) const;
    /// The deepest nesting of ( [ { in the text.
    int maxNesting() const { return maxNesting_; }

  private:
    std::string_view text_;
    std::vector<Token> tokens_;
    std::vector<std::size_t> lineStarts_;
    int maxNesting_ = 0;
};

/// An upper bound of the tokens the text's macros can expand to where used (each macro's
/// body with the macros it names expanded), saturating at `cap`.
std::size_t macroExpansionBound(const Tokens& tokens, std::size_t cap);

/// The text with every #line directive blanked (spaces, newlines kept), so that glslang's
/// positions are the file's own lines.
std::string withoutLineDirectives(std::string_view text);

} // namespace llum::glsl
