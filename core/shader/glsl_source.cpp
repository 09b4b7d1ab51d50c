// glsl_source.cpp: check_glsl, bound_loops and parse_glsl_log of glsl_source.h, over the
// tokens of glsl_tokens.h. Every pass is linear in the text; nothing recurses on its input.
#include "core/shader/glsl_source.h"

#include <algorithm>
#include <string_view>

#include "core/shader/glsl_tokens.h"

namespace gt {

namespace {

using Kind = GlslTokenKind;

constexpr std::string_view kReserved = "gltutor_";
// The words of the text bound_loops adds, besides its gltutor_ names.
constexpr std::string_view kBoundWords[] = {"int", "bool", "false", "true", "if",
                                            "return", "void", "main", "vec4", "gl_FragColor",
                                            "gl_FragData"};

bool is_punct(std::string_view src, const GlslToken& t, char c) {
    return t.kind == Kind::Punct && src[t.begin] == c;
}
char closer_of(char open) { return open == '(' ? ')' : open == '[' ? ']' : '}'; }
bool is_opener(char c) { return c == '(' || c == '[' || c == '{'; }
bool is_closer(char c) { return c == ')' || c == ']' || c == '}'; }

int count_lines(std::string_view s, std::size_t from, std::size_t to) {
    return static_cast<int>(std::count(s.begin() + from, s.begin() + to, '\n'));
}

std::string nested_message(std::size_t depth) {
    return "brackets nested " + std::to_string(depth) +
           " deep; legal: at most " + std::to_string(kMaxGlslNesting);
}
std::string reserved_message(std::string_view name) {
    // A hostile name may be long; the message stays readable.
    const std::string shown(name.substr(0, 48));
    return shown + (name.size() > 48 ? "..." : "") +
           ": names that start with gltutor_ are reserved";
}

// A problem of check_glsl: where, for choosing the first, and what.
struct Problem {
    std::size_t offset = 0;
    int line = 0;
    std::string message;
};

// The rules of one preprocessor line. seen: whether a token came before it.
std::optional<Problem> check_directive(std::string_view src, const GlslToken& t, bool seen) {
    const GlslDirective d = read_directive(src, t);
    const std::string_view name = d.name();
    auto fail = [&](const GlslToken* at, std::string message) {
        const std::size_t offset = at ? d.origin[at->begin] : t.begin;
        return Problem{offset, t.line + count_lines(src, t.begin, offset), std::move(message)};
    };
    if (name == "version") {
        if (seen) return fail(nullptr, "#version must come first: only comments may precede it");
        std::string args;
        for (std::size_t i = 2; i < d.tokens.size(); ++i) {
            if (d.tokens[i].kind == Kind::Comment) continue;
            if (!args.empty()) args += ' ';
            args += d.spelling(d.tokens[i]);
        }
        if (args != "110" && args != "120" && args != "330" && args != "330 core") {
            if (args.size() > 40) args = args.substr(0, 40) + "...";
            return fail(nullptr, "#version " + (args.empty() ? "with no number" : args) +
                                     " is not a dialect gltutor knows; legal: none (GLSL 1.10), "
                                     "110, 120, 330, 330 core");
        }
    }
    if (name == "extension")
        return fail(nullptr, "#extension is not allowed: gltutor's dialects need none");
    if (name == "include") return fail(nullptr, "#include is not allowed: a shader is one text");
    if (t.continued && name != "define")
        return fail(nullptr, "a line continuation (\\ at the end of a line) outside a #define: "
                             "drivers disagree on it");
    const bool define = name == "define";
    if (define) {
        // A macro named like a word of what bound_loops adds would rewrite the bound itself
        // ("#define false true" and gltutor_loop() never says stop).
        for (std::size_t i = 2; i < d.tokens.size(); ++i) {
            if (d.tokens[i].kind == Kind::Comment) continue;
            const std::string_view macro = d.spelling(d.tokens[i]);
            for (const std::string_view word : kBoundWords)
                if (macro == word)
                    return fail(&d.tokens[i], "#define " + std::string(word) +
                                                  " is not allowed: gltutor's loop bound uses "
                                                  "that word");
            break;
        }
    }
    std::vector<char> open;
    for (std::size_t i = 1; i < d.tokens.size(); ++i) {
        const GlslToken& dt = d.tokens[i];
        const std::string_view s = d.spelling(dt);
        if (dt.kind == Kind::Identifier) {
            if (define && i > 1 && (s == "for" || s == "while" || s == "do"))
                return fail(&dt, "a loop inside #define cannot be bounded: write the loop out");
            if (s.starts_with(kReserved)) return fail(&dt, reserved_message(s));
        } else if (dt.kind == Kind::Punct) {
            const char c = s[0];
            if (define && c == '#' && i + 1 < d.tokens.size() && d.tokens[i + 1].begin == dt.end &&
                d.spelling(d.tokens[i + 1]) == "#")
                return fail(&dt, "## is not allowed: a pasted name could hide a loop");
            if (is_opener(c)) {
                open.push_back(c);
                if (open.size() > static_cast<std::size_t>(kMaxGlslNesting))
                    return fail(&dt, nested_message(open.size()));
            } else if (is_closer(c)) {
                // Only a #define's brackets matter: they land in code, where bound_loops matches
                // a loop's ( with its ).
                if (define && (open.empty() || closer_of(open.back()) != c))
                    return fail(&dt, "a #define whose brackets do not match; legal: each (, [ "
                                     "and { closed within it");
                if (!open.empty()) open.pop_back();
            }
        }
    }
    if (define && !open.empty())
        return fail(nullptr, "a #define whose brackets do not match; legal: each (, [ and { "
                             "closed within it");
    return std::nullopt;
}

// The rules of the code and the preprocessor lines, in the order of the text.
std::optional<Problem> check_tokens(std::string_view src, const std::vector<GlslToken>& tokens) {
    enum class Header { None, For, While };  // whose ( an open bracket is
    struct Open {
        char c;
        int line;
        Header header;
        int semis;  // ; directly inside
    };
    std::vector<Open> open;
    int open_headers = 0;
    const GlslToken* loop = nullptr;  // a for or while whose ( is due
    auto unread = [&](const GlslToken& keyword) {
        return std::string(token_text(src, keyword)) +
               " without its ( right after it: gltutor bounds only the loops it can read";
    };
    bool seen = false, code = false, main = false;
    for (const GlslToken& t : tokens) {
        if (t.kind == Kind::Comment) continue;
        const std::string_view s = token_text(src, t);
        if (loop && !is_punct(src, t, '(')) return Problem{t.begin, loop->line, unread(*loop)};
        if (t.kind == Kind::Directive) {
            if (open_headers > 0)
                return Problem{t.begin, t.line,
                               "a preprocessor line inside a loop's header: gltutor bounds only "
                               "the loops it can read"};
            if (auto p = check_directive(src, t, seen)) return p;
            seen = true;
            continue;
        }
        seen = code = true;
        if (t.kind == Kind::Identifier) {
            if (s.starts_with(kReserved)) return Problem{t.begin, t.line, reserved_message(s)};
            if (s == "for" || s == "while") loop = &t;
            main |= s == "main" && open.empty();
            continue;
        }
        if (t.kind != Kind::Punct) continue;
        const char c = s[0];
        if (is_opener(c)) {
            Header header = Header::None;
            if (loop) header = token_text(src, *loop) == "for" ? Header::For : Header::While;
            open.push_back(Open{c, t.line, header, 0});
            loop = nullptr;
            if (header != Header::None) ++open_headers;
            if (open.size() > static_cast<std::size_t>(kMaxGlslNesting))
                return Problem{t.begin, t.line, nested_message(open.size())};
        } else if (is_closer(c)) {
            if (open.empty())
                return Problem{t.begin, t.line, std::string("a ") + c + " that closes nothing"};
            const Open o = open.back();
            if (closer_of(o.c) != c)
                return Problem{t.begin, t.line,
                               std::string("a ") + c + " that closes the " + o.c + " of line " +
                                   std::to_string(o.line)};
            open.pop_back();
            if (o.header != Header::None) --open_headers;
            // A macro can only add ; (it may hold no brackets that do not match), and a ; too
            // many is a syntax error: so the ; seen are the ones the compiler sees.
            if (o.header == Header::For && o.semis != 2)
                return Problem{t.begin, o.line,
                               "a for header with " + std::to_string(o.semis) +
                                   " ; at its top level; legal: exactly 2"};
            if (o.header == Header::While && o.semis != 0)
                return Problem{t.begin, o.line, "a ; inside a while condition; legal: none"};
        } else if (c == ';' && !open.empty()) {
            ++open.back().semis;
        }
    }
    if (loop) return Problem{src.size(), loop->line, unread(*loop)};
    if (!open.empty())
        return Problem{src.size(), open.back().line,
                       std::string("a ") + open.back().c + " that is never closed"};
    if (!code) return Problem{src.size(), 0, "the shader holds no code; legal: at least a main()"};
    // Said here, as the driver would say it of the renamed one (gltutor_student_main).
    if (!main) return Problem{src.size(), 0, "no main() at file scope; legal: void main() { ... }"};
    return std::nullopt;
}

GlslDialect dialect_of(std::string_view src, const std::vector<GlslToken>& tokens) {
    for (const GlslToken& t : tokens) {
        if (t.kind == Kind::Comment) continue;
        if (t.kind != Kind::Directive) break;
        const GlslDirective d = read_directive(src, t);
        if (d.name() != "version") break;
        for (std::size_t i = 2; i < d.tokens.size(); ++i)
            if (d.tokens[i].kind != Kind::Comment)
                return d.spelling(d.tokens[i]) == "330" ? GlslDialect::Core330
                                                        : GlslDialect::Lecture;
        break;
    }
    return GlslDialect::Lecture;
}

}  // namespace

const char* stage_name(ShaderStage s) { return s == ShaderStage::Vertex ? "vertex" : "fragment"; }

GlslDialect glsl_dialect(const std::string& source) {
    return dialect_of(source, tokenize_glsl(source).tokens);
}

std::optional<GlslDiagnostic> check_glsl(const std::string& source, ShaderStage stage) {
    if (source.size() > kMaxGlslBytes)
        return GlslDiagnostic{stage, 0,
                              "the source is " + std::to_string(source.size()) +
                                  " bytes; legal: at most " + std::to_string(kMaxGlslBytes)};
    if (const std::size_t nul = source.find('\0'); nul != std::string::npos)
        return GlslDiagnostic{stage, 1 + count_lines(source, 0, nul),
                              "a NUL byte; legal: text only"};
    const GlslTokens lexed = tokenize_glsl(source);
    std::optional<Problem> p = check_tokens(source, lexed.tokens);
    if (lexed.problem && (!p || lexed.problem->offset <= p->offset))
        p = Problem{lexed.problem->offset, lexed.problem->line, lexed.problem->message};
    if (!p) return std::nullopt;
    return GlslDiagnostic{stage, p->line, p->message};
}

namespace {

constexpr std::string_view kStudentPrefix = "gltutor_student_";

// Defined before the student's first declaration, one line, valid in GLSL 1.10, 1.20 and 3.30:
// a global with a constant initialiser, and one counter for every loop of the invocation.
std::string loop_prelude() {
    const std::string budget = std::to_string(kGlslLoopBudget);
    return "int gltutor_loop_count = 0; bool gltutor_loop_cut = false; bool gltutor_loop() { "
           "if (gltutor_loop_count >= " + budget + ") { gltutor_loop_cut = true; return false; } "
           "++gltutor_loop_count; return true; } ";
}

struct Insert {
    std::size_t at;  // offset in the source
    std::string text;
};

// Where the prelude goes: before the first code token outside any #if (so that
// "#ifdef GL_ES precision mediump float; #endif" does not hide it), unless a loop comes before
// that; then before the very first code token. With no code, at the end.
std::size_t prelude_offset(std::string_view src, const std::vector<GlslToken>& tokens) {
    int conditional = 0;
    const GlslToken* first = nullptr;
    for (const GlslToken& t : tokens) {
        if (t.kind == Kind::Comment) continue;
        if (t.kind == Kind::Directive) {
            const GlslDirective d = read_directive(src, t);
            const std::string_view name = d.name();
            if (name == "if" || name == "ifdef" || name == "ifndef") ++conditional;
            if (name == "endif" && conditional > 0) --conditional;
            continue;
        }
        if (!first) first = &t;
        if (conditional == 0) return t.begin;
        const std::string_view s = token_text(src, t);
        if (s == "for" || s == "while") break;
    }
    return first ? first->begin : src.size();
}

}  // namespace

BoundedGlsl bound_loops(const std::string& source, ShaderStage stage) {
    const std::vector<GlslToken> tokens = tokenize_glsl(source).tokens;
    const bool wrap_main =
        stage == ShaderStage::Fragment && dialect_of(source, tokens) == GlslDialect::Lecture;
    BoundedGlsl out;
    std::vector<Insert> inserts;
    inserts.push_back(Insert{prelude_offset(source, tokens), loop_prelude()});

    // The code alone: loop headers are matched over it, comments and preprocessor lines aside.
    std::vector<const GlslToken*> code;
    for (const GlslToken& t : tokens)
        if (t.kind != Kind::Comment && t.kind != Kind::Directive) code.push_back(&t);
    struct Open {
        std::size_t at;      // index in code of the bracket
        int keyword_line;    // 0: not a loop's header
        bool is_for;
        std::size_t semis;   // ; directly inside, and where the first two are
        std::size_t semi[2];
    };
    std::vector<Open> open;
    // Wraps the condition between code[lo] and code[hi], both excluded.
    auto wrap = [&](std::size_t lo, std::size_t hi, int line) {
        if (hi == lo + 1) {
            inserts.push_back(Insert{code[lo]->end, "gltutor_loop()"});
            out.unbounded_lines.push_back(line);
        } else {
            inserts.push_back(Insert{code[lo + 1]->begin, "("});
            inserts.push_back(Insert{code[hi - 1]->end, ") && gltutor_loop()"});
            if (hi == lo + 2 && token_text(source, *code[lo + 1]) == "true")
                out.unbounded_lines.push_back(line);
        }
        ++out.loops;
    };
    bool frag_data = false;
    int keyword_line = 0;  // a for or while whose ( is the next token
    bool keyword_for = false;
    for (std::size_t k = 0; k < code.size(); ++k) {
        const GlslToken& t = *code[k];
        const std::string_view s = token_text(source, t);
        const int due = keyword_line;
        keyword_line = 0;
        if (t.kind == Kind::Identifier) {
            if (s == "for" || s == "while") {
                keyword_line = t.line;
                keyword_for = s == "for";
            }
            if (wrap_main && s == "main" && open.empty())
                inserts.push_back(Insert{t.begin, std::string(kStudentPrefix)});
            if (s == "gl_FragData") frag_data = true;
        } else if (t.kind == Kind::Punct && is_opener(s[0])) {
            open.push_back(Open{k, s[0] == '(' ? due : 0, keyword_for, 0, {0, 0}});
        } else if (t.kind == Kind::Punct && is_closer(s[0]) && !open.empty()) {
            // Brackets that do not match were refused by check_glsl; here any closer closes.
            const Open o = open.back();
            open.pop_back();
            if (o.keyword_line && !o.is_for) wrap(o.at, k, o.keyword_line);
            if (o.keyword_line && o.is_for && o.semis == 2)
                wrap(o.semi[0], o.semi[1], o.keyword_line);
        } else if (t.kind == Kind::Punct && s[0] == ';' && !open.empty()) {
            Open& o = open.back();
            if (o.semis < 2) o.semi[o.semis] = k;
            ++o.semis;
        }
    }
    if (wrap_main) {
        // After a line break of its own, so that every student line keeps its number.
        inserts.push_back(Insert{source.size(),
                                 std::string("\nvoid main() { gltutor_student_main(); if "
                                             "(gltutor_loop_cut) ") +
                                     (frag_data ? "gl_FragData[0]" : "gl_FragColor") +
                                     " = vec4(1.0, 0.0, 1.0, 1.0); }\n"});
    }
    std::stable_sort(inserts.begin(), inserts.end(),
                     [](const Insert& a, const Insert& b) { return a.at < b.at; });
    std::sort(out.unbounded_lines.begin(), out.unbounded_lines.end());
    std::size_t total = source.size();
    for (const Insert& i : inserts) total += i.text.size();
    out.text.reserve(total);
    std::size_t from = 0;
    for (const Insert& i : inserts) {
        out.text.append(source, from, i.at - from);
        out.insertions.push_back(GlslInsertion{out.text.size(), i.text.size()});
        out.text += i.text;
        from = i.at;
    }
    out.text.append(source, from, std::string::npos);
    return out;
}

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

// A run of 1 to 9 digits at s (more would not be a line number): its value, and s past it.
std::optional<int> take_number(std::string_view& s) {
    std::size_t n = 0;
    int value = 0;
    while (n < s.size() && s[n] >= '0' && s[n] <= '9') {
        if (++n > 9) return std::nullopt;
        value = value * 10 + (s[n - 1] - '0');
    }
    if (n == 0) return std::nullopt;
    s.remove_prefix(n);
    return value;
}

bool take(std::string_view& s, std::string_view prefix) {
    if (!s.starts_with(prefix)) return false;
    s.remove_prefix(prefix.size());
    return true;
}

// The place of a log line: "0:12(5):" (Mesa), "0(12) :" (NVIDIA), "ERROR: 0:12:" (AMD,
// ANGLE, Apple). The line, with s past the place and *warning set when the place says so.
std::optional<int> take_place(std::string_view& s, bool* warning) {
    std::string_view r = s;
    if (take(r, "ERROR:") || (take(r, "WARNING:") && (*warning = true))) {
        r = trim(r);
        std::optional<int> line;
        if (take_number(r) && take(r, ":") && (line = take_number(r)) && take(r, ":")) {
            s = r;
            return line;
        }
        *warning = false;
        return std::nullopt;
    }
    r = s;
    if (!take_number(r)) return std::nullopt;
    std::optional<int> line;
    if (take(r, ":")) {
        if ((line = take_number(r)) && take(r, "(") && take_number(r) && take(r, "):")) {
            s = r;
            return line;
        }
    } else if (take(r, "(") && (line = take_number(r)) && take(r, ")")) {
        r = trim(r);
        if (take(r, ":")) {
            s = r;
            return line;
        }
    }
    return std::nullopt;
}

// The kind word after a Mesa or NVIDIA place: "error:", "error C1008:", "preprocessor
// warning:", ... *warning is set for warnings; s goes past the word and its code.
void take_kind(std::string_view& s, bool* warning) {
    std::string_view r = trim(s);
    take(r, "preprocessor ");
    if (take(r, "error")) {
    } else if (take(r, "warning")) {
        *warning = true;
    } else {
        return;
    }
    // An optional code (C1008) up to the colon.
    const std::size_t colon = r.find(':');
    if (colon == std::string_view::npos || colon > 12) return;
    for (std::size_t i = 0; i < colon; ++i) {
        const char c = r[i];
        const bool digit = c >= '0' && c <= '9';
        const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
        if (!digit && !letter && c != ' ') return;
    }
    s = r.substr(colon + 1);
}

}  // namespace

std::vector<GlslDiagnostic> parse_glsl_log(const std::string& log, ShaderStage stage) {
    std::vector<GlslDiagnostic> out;
    std::string_view rest = log;
    while (!rest.empty()) {
        const std::size_t nl = rest.find('\n');
        std::string_view line = trim(rest.substr(0, nl));
        rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
        if (line.empty()) continue;
        bool warning = false;
        int at = 0;
        if (const std::optional<int> place = take_place(line, &warning)) {
            at = *place;
            take_kind(line, &warning);
        } else if (take(line, "ERROR:") || take(line, "error:")) {
        } else if (take(line, "WARNING:") || take(line, "warning:")) {
            warning = true;
        }
        const std::string_view message = trim(line);
        out.push_back(GlslDiagnostic{stage, at,
                                     (warning ? "warning: " : "") + std::string(message)});
    }
    return out;
}

}  // namespace gt
