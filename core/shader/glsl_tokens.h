// glsl_tokens.h: a small hand-written GLSL tokenizer for check_glsl and bound_loops
// (glsl_source.h). It only needs to know where code, comments and preprocessor lines are, and
// which identifiers there are, so numbers and operators are kept rough. One pass, linear time,
// no regex, never fails: what it cannot read the same way every driver would is reported as a
// problem for check_glsl to refuse.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gt {

enum class GlslTokenKind {
    Identifier,  // [A-Za-z_][A-Za-z0-9_]*
    Number,      // digits, a fraction and an exponent; a suffix such as f or u is an identifier
    Punct,       // one character of anything else (&& is two tokens)
    Comment,     // // to the end of the line, or /* to */
    Directive,   // # first on its line, to the end of the line and its continuations
};

struct GlslToken {
    GlslTokenKind kind = GlslTokenKind::Punct;
    std::size_t begin = 0, end = 0;  // bytes [begin, end) of the text tokenized
    int line = 1;                    // 1-based line of begin
    bool continued = false;          // a Directive that goes on past a backslash-newline
};

// A place where drivers could read the text differently from this tokenizer (so a loop could
// hide from bound_loops), or text no driver takes.
struct GlslTokenProblem {
    std::size_t offset = 0;
    int line = 1;
    std::string message;
};

struct GlslTokens {
    std::vector<GlslToken> tokens;
    std::optional<GlslTokenProblem> problem;  // the first one
};

// Whitespace is dropped; every other byte is in exactly one token. Lines are counted at '\n'
// (a "\r\n" is one line end).
GlslTokens tokenize_glsl(std::string_view text);

// One preprocessor line as the preprocessor reads it: its backslash-newlines removed, then
// tokenized with # as punctuation (so tokens[0] is the # and tokens[1], when an identifier, is
// the directive's name).
struct GlslDirective {
    std::string text;                 // the spliced line
    std::vector<std::size_t> origin;  // origin[i]: offset in the source of text[i]
    std::vector<GlslToken> tokens;    // offsets into text; line is left at 1
    std::string_view name() const;    // "define", "version", ...; empty when there is none
    std::string_view spelling(const GlslToken& t) const {
        return std::string_view(text).substr(t.begin, t.end - t.begin);
    }
};
GlslDirective read_directive(std::string_view source, const GlslToken& directive);

inline std::string_view token_text(std::string_view source, const GlslToken& t) {
    return source.substr(t.begin, t.end - t.begin);
}

}  // namespace gt
