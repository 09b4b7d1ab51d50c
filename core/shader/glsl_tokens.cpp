// glsl_tokens.cpp: the GLSL tokenizer of glsl_tokens.h. Where drivers differ (backslash-newline
// continuations, a comment before a #, a lone carriage return), it reads the text as a C
// preprocessor does and reports the place, so that check_glsl refuses it.
#include "core/shader/glsl_tokens.h"

namespace gt {

namespace {

bool is_ident_start(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }
bool is_hex(char c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r'; }

class Lexer {
public:
    // directives: whether a # first on its line starts a preprocessor line (the source), or is
    // punctuation (the spliced text of one preprocessor line).
    Lexer(std::string_view s, bool directives) : s_(s), directives_(directives) {}

    GlslTokens run() {
        while (pos_ < s_.size()) step();
        return std::move(out_);
    }

private:
    std::string_view s_;
    bool directives_;
    std::size_t pos_ = 0;
    int line_ = 1;
    bool line_start_ = true;  // nothing but whitespace since the last line break
    GlslTokens out_;

    char at(std::size_t i) const { return i < s_.size() ? s_[i] : '\0'; }
    // The length of a line break at i: 1 for "\n", 2 for "\r\n", 0 for none.
    std::size_t newline_at(std::size_t i) const {
        if (at(i) == '\n') return 1;
        if (at(i) == '\r' && at(i + 1) == '\n') return 2;
        return 0;
    }
    // A backslash-newline at i: its length, or 0.
    std::size_t splice_at(std::size_t i) const {
        if (at(i) != '\\') return 0;
        const std::size_t n = newline_at(i + 1);
        return n ? n + 1 : 0;
    }
    void problem(std::size_t offset, const char* message) {
        if (directives_ && !out_.problem) out_.problem = GlslTokenProblem{offset, line_, message};
    }
    void emit(GlslTokenKind kind, std::size_t begin, int line, bool continued = false) {
        out_.tokens.push_back(GlslToken{kind, begin, pos_, line, continued});
        line_start_ = false;
    }

    // Past the // comment at pos_, up to (not over) the line break that ends it.
    void skip_line_comment() {
        pos_ += 2;
        while (pos_ < s_.size()) {
            if (const std::size_t n = splice_at(pos_)) {
                // A preprocessor joins the next line to the comment; not every driver does.
                problem(pos_, "a line continuation (\\ at the end of a line) inside a comment: "
                              "drivers disagree on where the comment ends");
                pos_ += n;
                ++line_;
            } else if (newline_at(pos_)) {
                return;
            } else {
                if (at(pos_) == '\r') problem(pos_, kLoneCr);
                if (at(pos_) == '\\' && pos_ + 1 == s_.size()) problem(pos_, kTrailingBackslash);
                ++pos_;
            }
        }
    }
    // Past the /* comment at pos_; in_directive: it must end on its line.
    void skip_block_comment(bool in_directive) {
        const std::size_t begin = pos_;
        const int first_line = line_;
        pos_ += 2;
        while (pos_ < s_.size() && !(s_[pos_] == '*' && at(pos_ + 1) == '/')) {
            if (splice_at(pos_))
                problem(pos_, "a line continuation (\\ at the end of a line) inside a comment: "
                              "drivers disagree on where the comment ends");
            if (s_[pos_] == '\r' && at(pos_ + 1) != '\n') problem(pos_, kLoneCr);
            if (s_[pos_] == '\n') ++line_;
            ++pos_;
        }
        if (pos_ >= s_.size()) {
            const int l = line_;
            line_ = first_line;
            problem(begin, "a /* comment that never ends; legal: close it with */");
            line_ = l;
            return;
        }
        pos_ += 2;
        if (in_directive && line_ != first_line) {
            const int l = line_;
            line_ = first_line;
            problem(begin, "a /* comment in a preprocessor line must end on that line");
            line_ = l;
        }
    }

    void directive() {
        const std::size_t begin = pos_;
        const int first_line = line_;
        bool continued = false;
        while (pos_ < s_.size()) {
            if (const std::size_t n = splice_at(pos_)) {
                continued = true;
                pos_ += n;
                ++line_;
            } else if (newline_at(pos_)) {
                break;
            } else if (s_[pos_] == '/' && at(pos_ + 1) == '/') {
                skip_line_comment();
            } else if (s_[pos_] == '/' && at(pos_ + 1) == '*') {
                skip_block_comment(true);
            } else {
                if (s_[pos_] == '\\' && pos_ + 1 == s_.size()) problem(pos_, kTrailingBackslash);
                if (s_[pos_] == '\r') problem(pos_, kLoneCr);
                ++pos_;
            }
        }
        emit(GlslTokenKind::Directive, begin, first_line, continued);
    }

    void number() {
        const std::size_t begin = pos_;
        const bool hex = at(pos_ + 1) == 'x' || at(pos_ + 1) == 'X';
        if (s_[pos_] == '0' && hex && is_hex(at(pos_ + 2))) {
            pos_ += 2;
            while (is_hex(at(pos_))) ++pos_;
        } else {
            while (is_digit(at(pos_))) ++pos_;
            if (at(pos_) == '.') ++pos_;
            while (is_digit(at(pos_))) ++pos_;
            const char e = at(pos_);
            if (e == 'e' || e == 'E') {
                std::size_t p = pos_ + 1;
                if (at(p) == '+' || at(p) == '-') ++p;
                if (is_digit(at(p))) {
                    pos_ = p;
                    while (is_digit(at(pos_))) ++pos_;
                }
            }
        }
        emit(GlslTokenKind::Number, begin, line_);
    }

    void step() {
        const char c = s_[pos_];
        if (c == '\n') {
            ++pos_;
            ++line_;
            line_start_ = true;
            return;
        }
        if (is_blank(c)) {
            if (c == '\r' && at(pos_ + 1) != '\n') problem(pos_, kLoneCr);
            ++pos_;
            return;
        }
        const std::size_t begin = pos_;
        const int line = line_;
        if (const std::size_t n = splice_at(pos_)) {
            problem(pos_, "a line continuation (\\ at the end of a line) outside a #define: "
                          "drivers disagree on it");
            pos_ += n;
            ++line_;
            return;
        }
        if (c == '/' && at(pos_ + 1) == '/') {
            skip_line_comment();
            emit(GlslTokenKind::Comment, begin, line);
        } else if (c == '/' && at(pos_ + 1) == '*') {
            skip_block_comment(false);
            emit(GlslTokenKind::Comment, begin, line);
        } else if (c == '#' && directives_ && line_start_) {
            directive();
        } else if (is_ident_start(c)) {
            while (is_ident_char(at(pos_))) ++pos_;
            emit(GlslTokenKind::Identifier, begin, line);
        } else if (is_digit(c) || (c == '.' && is_digit(at(pos_ + 1)))) {
            number();
        } else {
            if (c == '#')
                problem(pos_, "# must be the first thing on its line (comments count)");
            if (c == '\\' && pos_ + 1 == s_.size()) problem(pos_, kTrailingBackslash);
            ++pos_;
            emit(GlslTokenKind::Punct, begin, line);
        }
    }

    static constexpr const char* kLoneCr =
        "a carriage return without a line feed; legal: LF or CRLF line ends";
    static constexpr const char* kTrailingBackslash = "the text ends in \\ with no line after it";
};

}  // namespace

GlslTokens tokenize_glsl(std::string_view text) { return Lexer(text, true).run(); }

std::string_view GlslDirective::name() const {
    if (tokens.size() < 2 || tokens[1].kind != GlslTokenKind::Identifier) return {};
    return spelling(tokens[1]);
}

GlslDirective read_directive(std::string_view source, const GlslToken& directive) {
    GlslDirective d;
    const std::size_t end = directive.end < source.size() ? directive.end : source.size();
    d.text.reserve(end - directive.begin);
    d.origin.reserve(end - directive.begin);
    for (std::size_t i = directive.begin; i < end;) {
        // Drop each backslash-newline, as a preprocessor does before anything else.
        if (source[i] == '\\' && i + 1 < end && source[i + 1] == '\n') {
            i += 2;
        } else if (source[i] == '\\' && i + 2 < end && source[i + 1] == '\r' &&
                   source[i + 2] == '\n') {
            i += 3;
        } else {
            d.text.push_back(source[i]);
            d.origin.push_back(i);
            ++i;
        }
    }
    d.tokens = Lexer(d.text, false).run().tokens;
    return d;
}

}  // namespace gt
