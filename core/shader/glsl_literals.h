// glsl_literals.h: the numbers in a student's GLSL that the Shader page lets them drag, as the
// command window's numbers drag: each float literal, and each vec3(...) or vec4(...) whose
// arguments are all literals in [0, 1], which gets a colour swatch. Text only (the tokenizer of
// glsl_tokens.h), so the window and the page find the same numbers.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gt {

struct GlslLiteral {
    std::size_t begin = 0, end = 0;  // bytes of the source
    int line = 1;                    // 1-based
    int column = 0;                  // 0-based, in bytes from the line's start
    double value = 0;
    int decimals = 1;                // digits after the point as written (at least 1)
};

struct GlslColour {
    std::size_t begin = 0, end = 0;   // the whole vecN(...)
    int line = 1, column = 0;         // of its first character
    std::vector<std::size_t> literals;  // indices into GlslNumbers::literals, one per component
};

struct GlslNumbers {
    std::vector<GlslLiteral> literals;
    std::vector<GlslColour> colours;
};

// Comments and preprocessor lines hold none. Integers (loop bounds, array indices) are not
// float literals and are not found, but an integer argument of a colour is (vec3(1, 0, 0)).
GlslNumbers find_glsl_numbers(std::string_view source);

// A float as GLSL writes it with `decimals` digits after the point: 0.5 -> "0.50" (2).
std::string format_glsl_float(double value, int decimals);

// `source` with literal `lit` written as `value` (in its own number of decimals; an integer
// colour component becomes a float with two).
std::string replace_glsl_literal(const std::string& source, const GlslLiteral& lit, double value);

}  // namespace gt
