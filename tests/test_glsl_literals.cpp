// test_glsl_literals.cpp: the numbers of a GLSL source that the Shader page drags
// (core/shader/glsl_literals.h): float literals with their places, colours of literals in [0, 1],
// nothing from comments or preprocessor lines, and a literal written back in its own decimals.
#include <gtest/gtest.h>

#include "core/shader/glsl_literals.h"

using namespace gt;

TEST(GlslLiterals, FloatsWithTheirLinesAndColumnsNotIntegersNorComments) {
    const std::string src =
        "#define K 0.25\n"
        "// 0.75 in a comment\n"
        "void main() {\n"
        "    float a = 0.5 * 2.0e1;\n"
        "    for (int i = 0; i < 8; ++i) {}\n"
        "    gl_FragColor = vec4(a);\n"
        "}\n";
    const GlslNumbers n = find_glsl_numbers(src);
    ASSERT_EQ(n.literals.size(), 2u);
    EXPECT_EQ(n.literals[0].line, 4);
    EXPECT_EQ(n.literals[0].column, 14);
    EXPECT_DOUBLE_EQ(n.literals[0].value, 0.5);
    EXPECT_EQ(src.substr(n.literals[0].begin, n.literals[0].end - n.literals[0].begin), "0.5");
    EXPECT_DOUBLE_EQ(n.literals[1].value, 20.0);
    EXPECT_TRUE(n.colours.empty());
}

TEST(GlslLiterals, AColourIsAVec3OrVec4OfLiteralsInZeroToOne) {
    const std::string src = "vec3 a = vec3(0.8, 0.45, 0.1);\nvec4 b = vec4(1, 0, 0, 1.0);\n"
                            "vec3 c = vec3(1.5, 0.0, 0.0);\nvec3 d = vec3(0.5, x, 0.5);\nvec4 e = vec4(0.5);\n";
    const GlslNumbers n = find_glsl_numbers(src);
    ASSERT_EQ(n.colours.size(), 2u);
    EXPECT_EQ(n.colours[0].line, 1);
    EXPECT_EQ(n.colours[0].literals.size(), 3u);
    EXPECT_DOUBLE_EQ(n.literals[n.colours[0].literals[1]].value, 0.45);
    EXPECT_EQ(n.colours[1].line, 2);
    EXPECT_EQ(n.colours[1].literals.size(), 4u);  // integers count inside a colour
    EXPECT_EQ(src.substr(n.colours[1].begin, n.colours[1].end - n.colours[1].begin), "vec4(1, 0, 0, 1.0)");
}

TEST(GlslLiterals, AUnaryMinusBelongsToItsNumberABinaryOneDoesNot) {
    const std::string src = "float a = -0.5; float b = x -0.25; float c = f(-1.5);\n";
    const GlslNumbers n = find_glsl_numbers(src);
    ASSERT_EQ(n.literals.size(), 3u);
    EXPECT_DOUBLE_EQ(n.literals[0].value, -0.5);
    EXPECT_DOUBLE_EQ(n.literals[1].value, 0.25);
    EXPECT_DOUBLE_EQ(n.literals[2].value, -1.5);
}

TEST(GlslLiterals, AValueIsWrittenBackInItsOwnDecimals) {
    const std::string src = "float a = 0.50;\n";
    const GlslLiteral lit = find_glsl_numbers(src).literals.at(0);
    EXPECT_EQ(lit.decimals, 2);
    EXPECT_EQ(replace_glsl_literal(src, lit, 0.8), "float a = 0.80;\n");
    EXPECT_EQ(replace_glsl_literal(src, lit, -0.004), "float a = 0.00;\n");  // no "-0.00"
    EXPECT_EQ(format_glsl_float(1, 1), "1.0");  // always a float literal
    GlslLiteral beyond = lit;
    beyond.end = 999;
    EXPECT_EQ(replace_glsl_literal(src, beyond, 1.0), src);  // a stale place changes nothing
}
