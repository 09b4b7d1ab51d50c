// glsl_literals.cpp: the draggable numbers of a GLSL source (glsl_literals.h).
#include "core/shader/glsl_literals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/shader/glsl_tokens.h"

namespace gt {

namespace {

bool is_float_spelling(std::string_view s) {
    return s.find('.') != std::string_view::npos || s.find('e') != std::string_view::npos ||
           s.find('E') != std::string_view::npos;
}

GlslLiteral literal_at(std::string_view source, const GlslToken& t) {
    GlslLiteral lit;
    lit.begin = t.begin;
    lit.end = t.end;
    lit.line = t.line;
    const std::size_t line_start = source.rfind('\n', t.begin == 0 ? 0 : t.begin - 1);
    lit.column = static_cast<int>(t.begin - (line_start == std::string_view::npos || t.begin == 0 ? 0 : line_start + 1));
    const std::string spelling(source.substr(t.begin, t.end - t.begin));
    lit.value = std::strtod(spelling.c_str(), nullptr);
    const std::size_t dot = spelling.find('.');
    int decimals = 0;
    if (dot != std::string::npos)
        while (dot + 1 + decimals < spelling.size() && spelling[dot + 1 + decimals] >= '0' &&
               spelling[dot + 1 + decimals] <= '9')
            ++decimals;
    lit.decimals = std::max(decimals, 1);
    return lit;
}

}  // namespace

GlslNumbers find_glsl_numbers(std::string_view source) {
    GlslNumbers out;
    const GlslTokens tt = tokenize_glsl(source);
    const std::vector<GlslToken>& tok = tt.tokens;
    // Only the code's tokens: comments and directives hold no number a student drags.
    std::vector<const GlslToken*> code;
    for (const GlslToken& t : tok)
        if (t.kind != GlslTokenKind::Comment && t.kind != GlslTokenKind::Directive) code.push_back(&t);
    auto text = [&](const GlslToken* t) { return source.substr(t->begin, t->end - t->begin); };
    auto is = [&](std::size_t i, std::string_view s) { return i < code.size() && text(code[i]) == s; };
    for (std::size_t i = 0; i < code.size(); ++i) {
        const GlslToken* t = code[i];
        if (t->kind == GlslTokenKind::Identifier && (text(t) == "vec3" || text(t) == "vec4") && is(i + 1, "(")) {
            // vecN( n , n , n [, n] ): every argument one number in [0, 1].
            const std::size_t want = text(t) == "vec3" ? 3 : 4;
            std::vector<GlslLiteral> parts;
            std::size_t j = i + 2;
            while (j < code.size() && code[j]->kind == GlslTokenKind::Number) {
                const GlslLiteral lit = literal_at(source, *code[j]);
                if (lit.value < 0 || lit.value > 1) break;
                parts.push_back(lit);
                ++j;
                if (is(j, ",")) ++j;
                else break;
            }
            if (parts.size() == want && is(j, ")")) {
                GlslColour c;
                c.begin = t->begin;
                c.end = code[j]->end;
                c.line = t->line;
                c.column = literal_at(source, *t).column;
                for (GlslLiteral& lit : parts) {
                    c.literals.push_back(out.literals.size());
                    out.literals.push_back(lit);
                }
                out.colours.push_back(std::move(c));
                i = j;
                continue;
            }
        }
        if (t->kind == GlslTokenKind::Number && is_float_spelling(text(t))) {
            GlslLiteral lit = literal_at(source, *t);
            // A unary minus belongs to the number (-0.5 drags through 0 to 0.5), a binary one
            // does not (a - 0.5).
            if (i > 0 && text(code[i - 1]) == "-" && code[i - 1]->end == t->begin) {
                const std::string_view before = i > 1 ? text(code[i - 2]) : std::string_view("(");
                static constexpr std::string_view unary_after[] = {"(", ",", "=", "*", "/", "+", "-", "return", "?", ":", "<", ">"};
                for (std::string_view u : unary_after)
                    if (before == u) {
                        lit.begin = code[i - 1]->begin;
                        lit.column -= 1;
                        lit.value = -lit.value;
                        break;
                    }
            }
            out.literals.push_back(lit);
        }
    }
    return out;
}

std::string format_glsl_float(double value, int decimals) {
    decimals = std::clamp(decimals, 1, 6);
    if (!std::isfinite(value)) value = 0;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    std::string s = buf;
    if (s == "-0" + std::string(".") + std::string(static_cast<size_t>(decimals), '0')) s.erase(0, 1);
    return s;
}

std::string replace_glsl_literal(const std::string& source, const GlslLiteral& lit, double value) {
    if (lit.end > source.size() || lit.begin > lit.end) return source;
    const std::string spelling = source.substr(lit.begin, lit.end - lit.begin);
    const int decimals = is_float_spelling(spelling) ? lit.decimals : 2;
    return source.substr(0, lit.begin) + format_glsl_float(value, decimals) + source.substr(lit.end);
}

}  // namespace gt
