// test_glsl_source.cpp: the student-GLSL guard of core/shader/glsl_source.h: each refusal of
// check_glsl next to a text it lets through, bound_loops keeping every line where it was,
// parse_glsl_log on the logs of Mesa, NVIDIA and AMD/ANGLE, and Mesa itself (OSMesa,
// llvmpipe) compiling what bound_loops gives, placing errors at the student's lines and
// finishing a shader whose loop never ends, painting it magenta.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "core/render/offscreen.h"
#include "core/shader/glsl_source.h"

namespace {

using gt::bound_loops;
using gt::BoundedGlsl;
using gt::check_glsl;
using gt::GlslDiagnostic;
using gt::ShaderStage;

constexpr ShaderStage kVertex = ShaderStage::Vertex;
constexpr ShaderStage kFragment = ShaderStage::Fragment;

// What bound_loops puts before the student's first declaration, spelled out once.
const std::string kPrelude =
    "int gltutor_loop_count = 0; bool gltutor_loop_cut = false; bool gltutor_loop() { "
    "if (gltutor_loop_count >= 1024) { gltutor_loop_cut = true; return false; } "
    "++gltutor_loop_count; return true; } ";
const std::string kLectureMain =
    "\nvoid main() { gltutor_student_main(); if (gltutor_loop_cut) "
    "gl_FragColor = vec4(1.0, 0.0, 1.0, 1.0); }\n";

void expect_refused(const std::string& src, int line, const std::string& words,
                    ShaderStage stage = kFragment) {
    const std::optional<GlslDiagnostic> d = check_glsl(src, stage);
    ASSERT_TRUE(d.has_value()) << "passed:\n" << src;
    EXPECT_EQ(d->line, line) << d->message;
    EXPECT_NE(d->message.find(words), std::string::npos) << d->message;
    EXPECT_EQ(d->message.find('\n'), std::string::npos) << d->message;
    EXPECT_EQ(d->stage, stage);
}

void expect_passes(const std::string& src, ShaderStage stage = kFragment) {
    const std::optional<GlslDiagnostic> d = check_glsl(src, stage);
    EXPECT_FALSE(d.has_value()) << "line " << d->line << ": " << d->message << "\n" << src;
}

std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> out(1);
    for (const char c : s) {
        if (c == '\n') out.emplace_back();
        else out.back() += c;
    }
    return out;
}

bool is_subsequence(const std::string& small, const std::string& big) {
    std::size_t j = 0;
    for (const char c : big)
        if (j < small.size() && small[j] == c) ++j;
    return j == small.size();
}

// The property that keeps every driver's line numbers the student's own: the output is the
// source with pieces inserted (removing them gives the source back), no piece but an appended
// main() breaks a line, and line i of the source is inside line i of the output.
void expect_lines_kept(const std::string& src, ShaderStage stage) {
    const BoundedGlsl b = bound_loops(src, stage);
    std::string removed;
    std::size_t from = 0;
    bool appended = false;
    for (const gt::GlslInsertion& i : b.insertions) {
        ASSERT_LE(from, i.at);
        ASSERT_LE(i.at + i.size, b.text.size());
        removed += b.text.substr(from, i.at - from);
        const std::string piece = b.text.substr(i.at, i.size);
        if (piece.find('\n') != std::string::npos) {
            EXPECT_EQ(i.at + i.size, b.text.size()) << "a line break inside the text: " << piece;
            appended = true;
        }
        from = i.at + i.size;
    }
    removed += b.text.substr(from);
    EXPECT_EQ(removed, src);
    const std::vector<std::string> in = split_lines(src), out = split_lines(b.text);
    ASSERT_EQ(out.size(), in.size() + (appended ? 2 : 0)) << b.text;
    for (std::size_t i = 0; i < in.size(); ++i)
        EXPECT_TRUE(is_subsequence(in[i], out[i])) << "line " << i + 1 << ": " << out[i];
}

// ---- check_glsl: each rule refuses, and its neighbour passes --------------------------------

const std::string kMain = "void main() { gl_FragColor = vec4(1.0); }\n";

TEST(GlslCheck, SizeLimit) {
    std::string at_limit = kMain + "//";
    at_limit.resize(gt::kMaxGlslBytes, 'x');
    expect_passes(at_limit);
    const std::string over = at_limit + "x";
    const std::optional<GlslDiagnostic> d = check_glsl(over, kFragment);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->line, 0);
    EXPECT_EQ(d->message, "the source is 65537 bytes; legal: at most 65536");
}

TEST(GlslCheck, NulByte) {
    std::string src = kMain + "// a\n// b";
    expect_passes(src);
    src[kMain.size() + 7] = '\0';
    expect_refused(src, 3, "a NUL byte");
}

TEST(GlslCheck, Version) {
    for (const char* ok : {"#version 110\n", "#version 120\n", "#version 330\n",
                           "#version 330 core\n", "  #  version 120 // the lecture's\n",
                           "// a comment first\n/* and\n another */\n#version 120\n"})
        expect_passes(ok + kMain);
    const std::optional<GlslDiagnostic> d = check_glsl("#version 450\n" + kMain, kFragment);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->line, 1);
    EXPECT_EQ(d->message, "#version 450 is not a dialect gltutor knows; legal: none (GLSL 1.10), "
                          "110, 120, 330, 330 core");
    expect_refused("// x\n#version 330 compatibility\n" + kMain, 2, "#version 330 compatibility");
    expect_refused("#version 300 es\n" + kMain, 1, "#version 300 es is not");
    expect_refused("#version\n" + kMain, 1, "#version with no number");
    expect_refused("float x;\n#version 120\n" + kMain, 2, "#version must come first");
    expect_refused("#define A 1\n#version 120\n" + kMain, 2, "#version must come first");
}

TEST(GlslCheck, ExtensionAndInclude) {
    expect_passes("#version 120\n#pragma optimize(off)\n" + kMain);
    const std::optional<GlslDiagnostic> d =
        check_glsl("#version 120\n#extension GL_EXT_gpu_shader4 : enable\n" + kMain, kVertex);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->line, 2);
    EXPECT_EQ(d->message, "#extension is not allowed: gltutor's dialects need none");
    EXPECT_EQ(d->stage, kVertex);
    expect_refused("\n\n #include \"lights.glsl\"\n" + kMain, 3, "#include is not allowed");
}

TEST(GlslCheck, LoopInsideDefine) {
    expect_passes("#define N 3\n#define F(x) (x * 2.0)\n"
                  "void main() { float s = 0.0; for (int i = 0; i < N; ++i) s += F(1.0);\n"
                  "gl_FragColor = vec4(s); }\n");
    expect_refused("#define N 3\n#define LOOP for (int i = 0; i < N; ++i)\n" + kMain, 2,
                   "a loop inside #define cannot be bounded: write the loop out");
    // The loop on the third line of a continued #define is found on that line.
    expect_refused("#define N 3\n#define SPIN(c) \\\n    if (c) \\\n    while (c) {}\n" + kMain, 4,
                   "a loop inside #define");
    expect_refused("#define D do\n" + kMain, 1, "a loop inside #define");
    expect_refused("#define for\n" + kMain, 1, "a loop inside #define");
    // Not a #define: a loop in a comment of one is nothing.
    expect_passes("#define N 3 // for each light\n" + kMain);
}

// Mesa takes "#define false true", which would make gltutor_loop() never say stop.
TEST(GlslCheck, DefineOfTheBoundsWords) {
    expect_passes("#define falsely 0\n#define TRUE_COLOR vec4(1.0)\n" + kMain);
    const std::optional<GlslDiagnostic> d = check_glsl("\n#define false true\n" + kMain, kVertex);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->line, 2);
    EXPECT_EQ(d->message, "#define false is not allowed: gltutor's loop bound uses that word");
    for (const char* word : {"int", "bool", "true", "if", "return", "void", "main", "vec4",
                             "gl_FragColor", "gl_FragData"})
        expect_refused(std::string("#define /* c */ ") + word + "(x) x\n" + kMain, 1,
                       std::string("#define ") + word + " is not allowed");
}

TEST(GlslCheck, TokenPasting) {
    expect_passes("#define PICK(a, b) a b\n" + kMain);
    expect_refused("#define PASTE(a, b) a ## b\n" + kMain, 1, "## is not allowed");
    expect_refused("#define PASTE(a, b) a##b\n" + kMain, 1, "## is not allowed");
}

TEST(GlslCheck, DefineBrackets) {
    expect_passes("#define ONE (1.0)\n#define C vec3(0.2, 0.3, 0.4)\n" + kMain);
    expect_refused("#define OPEN (\n" + kMain, 1, "a #define whose brackets do not match");
    expect_refused("\n#define CLOSE )\n" + kMain, 2, "a #define whose brackets do not match");
    expect_refused("#define X (]\n" + kMain, 1, "a #define whose brackets do not match");
}

// A main whose expression nests `depth` brackets in all, the last ones on line 3.
std::string nested(int depth) {
    const int parens = depth - 2;  // main's { and vec4's ( are two
    std::string s = "void main() {\n    gl_FragColor = vec4(";
    for (int i = 0; i < parens; ++i) s += i == parens - 2 ? "\n(" : "(";
    s += "1.0";
    s += std::string(static_cast<std::size_t>(parens), ')');
    return s + ");\n}\n";
}

TEST(GlslCheck, Nesting) {
    expect_passes(nested(64));
    const std::optional<GlslDiagnostic> d = check_glsl(nested(65), kFragment);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->line, 3);
    EXPECT_EQ(d->message, "brackets nested 65 deep; legal: at most 64");
    const std::string deep_if = "#if " + std::string(65, '(') + "1" + std::string(65, ')');
    expect_refused(deep_if + "\n#endif\n" + kMain, 1, "brackets nested 65 deep");
}

TEST(GlslCheck, ReservedNames) {
    expect_passes("float gltutorfoo;\nfloat my_gltutor_foo;\n" + kMain);
    const std::optional<GlslDiagnostic> d = check_glsl("float x;\nfloat gltutor_foo;\n" + kMain,
                                                       kFragment);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->line, 2);
    EXPECT_EQ(d->message, "gltutor_foo: names that start with gltutor_ are reserved");
    expect_refused("#define gltutor_loop() true\n" + kMain, 1, "gltutor_loop: names that start");
    expect_refused(kMain + "void f() { gltutor_loop_cut = false; }\n", 2, "gltutor_loop_cut");
    expect_passes("// gltutor_loop in a comment is words\n" + kMain);
}

TEST(GlslCheck, LoopHeaderMustBeReadable) {
    expect_passes("void main() {\n for /* lights */ (int i = 0;\n      i < 2;\n      ++i) {}\n"
                  " int j = 0; while\n (j < 2) ++j;\n gl_FragColor = vec4(1.0); }\n");
    // A ( that only a preprocessor line could bring.
    expect_refused("void main() {\n    for\n#define X\n    (;;) {}\n}\n", 2,
                   "for without its ( right after it");
    expect_refused("#define S ;\nvoid main() {\n    for (int i = 0 S i < 3; ++i) {}\n}\n", 3,
                   "a for header with 1 ; at its top level; legal: exactly 2");
    expect_refused("void main() {\n    for (int i = 0; i < 3; ++i; ) {}\n}\n", 2,
                   "a for header with 3 ;");
    expect_refused("void main() {\n    int i = 0;\n    while (i < 3; ++i) {}\n}\n", 3,
                   "a ; inside a while condition");
    // #if could take the condition away; the ; seen would not be the compiler's.
    expect_refused("void main() {\n    for (int i = 0;\n#if 0\n    i < 3; ++i)\n#else\n    ; )\n"
                   "#endif\n    {}\n}\n",
                   3, "a preprocessor line inside a loop's header");
}

TEST(GlslCheck, CodeBrackets) {
    expect_refused("void main() {\n    float a = (1.0];\n}\n", 2,
                   "a ] that closes the ( of line 2");
    expect_refused("void main() {\n    float a = 1.0;\n", 1, "a { that is never closed");
    expect_refused(kMain + "}\n", 2, "a } that closes nothing");
}

TEST(GlslCheck, LineContinuations) {
    expect_passes("#define SUM(a, b) \\\n    ((a) + \\\r\n    (b))\n" + kMain);
    expect_refused("void main() {\n    float a = 1.0; \\\n}\n", 2,
                   "a line continuation (\\ at the end of a line) outside a #define");
    expect_refused("#if 1 \\\n    && 1\n#endif\n" + kMain, 1, "outside a #define");
    // A comment that a preprocessor continues onto the loop's line, or does not.
    expect_refused("void main() {\n    // no loop here \\\n    while (true) {}\n}\n", 2,
                   "a line continuation (\\ at the end of a line) inside a comment");
    expect_refused("/* *\\\n/ while (true) {} */\n" + kMain, 1, "inside a comment");
    expect_refused(kMain + "// the end \\", 2, "the text ends in \\ with no line after it");
}

TEST(GlslCheck, Comments) {
    expect_passes(kMain + "/* a comment\n   over lines */\n");
    expect_refused(kMain + "\n/* a comment\n", 3, "a /* comment that never ends");
    expect_passes("#define A 1 /* short */\n" + kMain);
    expect_refused("#define A 1 /* a comment\n that goes on */\n" + kMain, 1,
                   "a /* comment in a preprocessor line must end on that line");
}

TEST(GlslCheck, HashFirstOnItsLine) {
    expect_passes("   \t#define X 1\n" + kMain);
    expect_refused("/* first */ #define X 1\n" + kMain, 1, "# must be the first thing on its line");
    expect_refused(kMain + "float x; # pragma\n", 2, "# must be the first thing");
}

TEST(GlslCheck, LineEnds) {
    expect_passes("varying vec3 n;\r\nvoid main() {\r\n    gl_FragColor = vec4(n, 1.0);\r\n}\r\n");
    expect_refused("varying vec3 n;\r\nvoid main() {\r    gl_FragColor = vec4(n, 1.0);\n}\n", 2,
                   "a carriage return without a line feed");
}

TEST(GlslCheck, NoCodeOrNoMain) {
    for (const char* empty : {"", " \n\t\n", "// only a comment\n", "#define X 1\n/* */"})
        expect_refused(empty, 0, "the shader holds no code");
    expect_passes("void main() {}");
    // Else the driver would say no gltutor_student_main is defined.
    expect_refused("void shade() {}\nvoid f() { main(); }\n", 0,
                   "no main() at file scope; legal: void main() { ... }");
    expect_refused("// void main() {}\n#define M main\nvoid M() {}\n", 0, "no main()");
}

TEST(GlslCheck, FirstProblemInTheText) {
    expect_refused("float gltutor_a;\n#extension X : enable\n" + kMain, 1, "gltutor_a");
    expect_refused("#extension X : enable\nfloat gltutor_a;\n" + kMain, 1, "#extension");
    expect_refused("float gltutor_a;\n/* never closed\n", 1, "gltutor_a");
}

TEST(GlslCheck, DialectAndStageName) {
    EXPECT_EQ(gt::glsl_dialect(kMain), gt::GlslDialect::Lecture);
    EXPECT_EQ(gt::glsl_dialect("#version 120\n" + kMain), gt::GlslDialect::Lecture);
    EXPECT_EQ(gt::glsl_dialect("// x\n#version 330 core\n" + kMain), gt::GlslDialect::Core330);
    EXPECT_EQ(gt::glsl_dialect("#version 330\n" + kMain), gt::GlslDialect::Core330);
    EXPECT_STREQ(gt::stage_name(kVertex), "vertex");
    EXPECT_STREQ(gt::stage_name(kFragment), "fragment");
}

// ---- bound_loops ---------------------------------------------------------------------------

TEST(GlslBound, ExactTextVertex) {
    const std::string src =
        "// loops\n"
        "void f() {\n"
        "    for (int i = 0; i < 3; ++i) { }\n"
        "    while (true) { }\n"
        "    do { } while (false);\n"
        "    for (;;) { }\n"
        "    for (; /* never */ ;) { }\n"
        "    while (f(1, (2)) /* c */) { }\n"
        "}\n"
        "void main() { f(); }\n";
    const BoundedGlsl b = bound_loops(src, kVertex);
    EXPECT_EQ(b.text,
              "// loops\n" + kPrelude +
                  "void f() {\n"
                  "    for (int i = 0; (i < 3) && gltutor_loop(); ++i) { }\n"
                  "    while ((true) && gltutor_loop()) { }\n"
                  "    do { } while ((false) && gltutor_loop());\n"
                  "    for (;gltutor_loop();) { }\n"
                  "    for (;gltutor_loop() /* never */ ;) { }\n"
                  "    while ((f(1, (2))) && gltutor_loop() /* c */) { }\n"
                  "}\n"
                  "void main() { f(); }\n");
    EXPECT_EQ(b.loops, 6);
    EXPECT_EQ(b.unbounded_lines, (std::vector<int>{4, 6, 7}));
}

TEST(GlslBound, ExactTextLectureFragment) {
    const std::string src = "varying vec3 n;\nvoid main() {\n    gl_FragColor = vec4(n, 1.0);\n}";
    const BoundedGlsl b = bound_loops(src, kFragment);
    EXPECT_EQ(b.text, kPrelude + "varying vec3 n;\nvoid gltutor_student_main() {\n"
                                 "    gl_FragColor = vec4(n, 1.0);\n}" + kLectureMain);
    EXPECT_EQ(b.loops, 0);
    EXPECT_TRUE(b.unbounded_lines.empty());
    // The vertex stage and the 3.30 dialect keep their main.
    EXPECT_EQ(bound_loops(src, kVertex).text, kPrelude + src);
    const std::string core = "#version 330\nout vec4 color;\nvoid main() { color = vec4(1.0); }\n";
    EXPECT_EQ(bound_loops(core, kFragment).text,
              "#version 330\n" + kPrelude +
                  "out vec4 color;\nvoid main() { color = vec4(1.0); }\n");
}

TEST(GlslBound, MainRenamedOnlyAtFileScope) {
    const std::string src =
        "void main();\nvoid g() { main(); }\nvoid main() { g(); }\n";
    const BoundedGlsl b = bound_loops(src, kFragment);
    EXPECT_EQ(b.text, kPrelude + "void gltutor_student_main();\nvoid g() { main(); }\n"
                                 "void gltutor_student_main() { g(); }\n" + kLectureMain);
}

TEST(GlslBound, FragDataStudentsGetFragData) {
    const BoundedGlsl b = bound_loops("void main() { gl_FragData[0] = vec4(1.0); }\n", kFragment);
    EXPECT_NE(b.text.find("if (gltutor_loop_cut) gl_FragData[0] = vec4(1.0, 0.0, 1.0, 1.0); }"),
              std::string::npos);
    EXPECT_EQ(b.text.find("gl_FragColor"), std::string::npos);
}

TEST(GlslBound, PreludePlace) {
    // After #version and the comments and preprocessor lines at the top, on the first code line.
    EXPECT_EQ(bound_loops("#version 120\n// c\n#define N 2\n  float x;\n", kVertex).text,
              "#version 120\n// c\n#define N 2\n  " + kPrelude + "float x;\n");
    // Not inside an #ifdef that the desktop skips...
    const std::string es = "#ifdef GL_ES\nprecision mediump float;\n#endif\nfloat x;\n";
    EXPECT_EQ(bound_loops(es, kVertex).text,
              "#ifdef GL_ES\nprecision mediump float;\n#endif\n" + kPrelude + "float x;\n");
    // ...unless a loop in it would come before it.
    const BoundedGlsl b =
        bound_loops("#if 1\nvoid f() { while (true) {} }\n#endif\nfloat x;\n", kVertex);
    EXPECT_EQ(b.text, "#if 1\n" + kPrelude + "void f() { while ((true) && gltutor_loop()) {} }\n"
                      "#endif\nfloat x;\n");
}

TEST(GlslBound, CommentsAndPreprocessorLinesAreNotLoops) {
    const std::string src =
        "// for (;;) {} in a comment\n"
        "/* while (true) {}\n   for (;;) */\n"
        "#define NAME for_each_light\n"
        "#if 0 // while\n"
        "#endif\n"
        "float forward; float whiles; float do_for;\n"
        "void main() { gl_FragColor = vec4(forward); }\n";
    expect_passes(src);
    const BoundedGlsl b = bound_loops(src, kFragment);
    EXPECT_EQ(b.loops, 0);
    EXPECT_EQ(b.text.find("&& gltutor_loop()"), std::string::npos);
    expect_lines_kept(src, kFragment);
}

TEST(GlslBound, LoopCounts) {
    const std::string src =
        "#define F(x) x\n"
        "void main() {\n"
        "    float s = 0.0;\n"
        "    for (int i = 0; i < 2; ++i)\n"
        "        for (int j = 0; j < 2; ++j)\n"
        "            while (s < 1.0) s += 0.5;\n"
        "    F(for (int k = 0; k < 2; ++k) s += 1.0;)\n"
        "    do s -= 1.0; while (s > 0.0);\n"
        "    gl_FragColor = vec4(s);\n"
        "}\n";
    expect_passes(src);
    const BoundedGlsl b = bound_loops(src, kFragment);
    EXPECT_EQ(b.loops, 5);
    EXPECT_TRUE(b.unbounded_lines.empty());
    // The loop in a macro's argument is bounded where it is written.
    EXPECT_NE(b.text.find("F(for (int k = 0; (k < 2) && gltutor_loop(); ++k) s += 1.0;)"),
              std::string::npos);
}

TEST(GlslBound, LinesKept) {
    const std::vector<std::string> sources = {
        // A multi-line for header, comments in it and around it.
        "varying vec3 n;\nvoid main() {\n    vec3 c = vec3(0.0);\n    for (int i = 0;\n"
        "         i < 2; // for every light\n         ++i) {\n        c += n; /* for */\n    }\n"
        "    gl_FragColor = vec4(c, 1.0);\n}\n",
        // Preprocessor lines and a continued #define before the first code.
        "#version 120\n#define N 2\n#define SHADE(x) \\\n    ((x) * 0.5)\n\n"
        "void main() { float s = 0.0; for (int i = 0; i < N; ++i) s += SHADE(1.0);\n"
        "    gl_FragColor = vec4(s); }\n",
        // CRLF line ends, and no line end after the last line.
        "void main() {\r\n    int i = 0;\r\n    while (i < 4)\r\n        ++i;\r\n"
        "    gl_FragColor = vec4(float(i));\r\n}",
        // Everything on one line, with an endless loop.
        "void main() { for (;;) {} do {} while (true); gl_FragColor = vec4(1.0); }",
        // Only comments before the code, one of them over many lines.
        "/* A\n * long\n * comment\n */ void main() { gl_FragColor = vec4(1.0); }\n",
        "#version 330 core\nout vec4 color;\nvoid main() {\n    int i = 0;\n"
        "    do { ++i; } while (i < 3);\n    color = vec4(1.0);\n}\n",
    };
    for (const std::string& src : sources) {
        expect_passes(src);
        for (const ShaderStage stage : {kVertex, kFragment}) {
            SCOPED_TRACE(src);
            expect_lines_kept(src, stage);
        }
    }
}

TEST(GlslBound, OneLineOfTheShaderPerLineOfTheOutput) {
    const std::string src = "void main() {\n    for (;;) {}\n    gl_FragColor = vec4(1.0);\n}\n";
    const std::vector<std::string> out = split_lines(bound_loops(src, kFragment).text);
    ASSERT_EQ(out.size(), 7u);
    EXPECT_EQ(out[0], kPrelude + "void gltutor_student_main() {");
    EXPECT_EQ(out[1], "    for (;gltutor_loop();) {}");
    EXPECT_EQ(out[2], "    gl_FragColor = vec4(1.0);");
    EXPECT_EQ(out[3], "}");
    EXPECT_EQ(out[4], "");
    EXPECT_EQ(out[5].rfind("void main() { gltutor_student_main();", 0), 0u) << out[5];
    EXPECT_EQ(out[6], "");
}

TEST(GlslBound, InsertionsListed) {
    const BoundedGlsl b = bound_loops("void f() { while (x) {} }\n", kVertex);
    ASSERT_EQ(b.insertions.size(), 3u);
    EXPECT_EQ(b.insertions[0], (gt::GlslInsertion{0, kPrelude.size()}));
    EXPECT_EQ(b.text.substr(b.insertions[1].at, b.insertions[1].size), "(");
    EXPECT_EQ(b.text.substr(b.insertions[2].at, b.insertions[2].size), ") && gltutor_loop()");
}

// ---- parse_glsl_log ------------------------------------------------------------------------

TEST(GlslLog, Mesa) {
    const auto d = gt::parse_glsl_log(
        "0:12(5): error: `foo' undeclared\n"
        "0:3(14): warning: `x' used uninitialized\n"
        "\n"
        "0:2(1): preprocessor error: Unterminated comment\n"
        "error: linking with uncompiled/unspecialized shader\n",
        kVertex);
    EXPECT_EQ(d, (std::vector<GlslDiagnostic>{
                     {kVertex, 12, "`foo' undeclared"},
                     {kVertex, 3, "warning: `x' used uninitialized"},
                     {kVertex, 2, "Unterminated comment"},
                     {kVertex, 0, "linking with uncompiled/unspecialized shader"}}));
}

TEST(GlslLog, Nvidia) {
    const auto d = gt::parse_glsl_log(
        "0(12) : error C1008: undefined variable \"foo\"\r\n"
        "0(4) : warning C7050: \"v\" might be used before being initialized\r\n",
        kFragment);
    EXPECT_EQ(d, (std::vector<GlslDiagnostic>{
                     {kFragment, 12, "undefined variable \"foo\""},
                     {kFragment, 4, "warning: \"v\" might be used before being initialized"}}));
}

TEST(GlslLog, AmdAngleApple) {
    const auto d = gt::parse_glsl_log(
        "ERROR: 0:12: 'foo' : undeclared identifier \n"
        "ERROR: 1 compilation errors.  No code generated.\n\n\n"
        "WARNING: 0:3: Overflow in implicit constant conversion\n"
        "ERROR: 0:7: Use of undeclared identifier 'bar'\n",
        kFragment);
    EXPECT_EQ(d, (std::vector<GlslDiagnostic>{
                     {kFragment, 12, "'foo' : undeclared identifier"},
                     {kFragment, 0, "1 compilation errors.  No code generated."},
                     {kFragment, 3, "warning: Overflow in implicit constant conversion"},
                     {kFragment, 7, "Use of undeclared identifier 'bar'"}}));
}

TEST(GlslLog, LinesItCannotPlace) {
    const auto d = gt::parse_glsl_log(
        "Fragment info\n  \t\n0:99999999999(1): error: far\n0:5: half a place\nplain words",
        kFragment);
    EXPECT_EQ(d, (std::vector<GlslDiagnostic>{
                     {kFragment, 0, "Fragment info"},
                     {kFragment, 0, "0:99999999999(1): error: far"},
                     {kFragment, 0, "0:5: half a place"},
                     {kFragment, 0, "plain words"}}));
    EXPECT_TRUE(gt::parse_glsl_log("", kFragment).empty());
    EXPECT_TRUE(gt::parse_glsl_log("\n\r\n  \n", kFragment).empty());
}

// ---- Mesa compiles what bound_loops gives --------------------------------------------------

struct Compiled {
    GLuint shader = 0;
    bool ok = false;
    std::string log;
};

Compiled compile(const std::string& student, ShaderStage stage) {
    EXPECT_FALSE(check_glsl(student, stage).has_value()) << check_glsl(student, stage)->message;
    const std::string text = bound_loops(student, stage).text;
    Compiled c;
    c.shader = glCreateShader(stage == kVertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
    const char* p = text.c_str();
    glShaderSource(c.shader, 1, &p, nullptr);
    glCompileShader(c.shader);
    GLint status = 0, length = 0;
    glGetShaderiv(c.shader, GL_COMPILE_STATUS, &status);
    glGetShaderiv(c.shader, GL_INFO_LOG_LENGTH, &length);
    c.ok = status == GL_TRUE;
    c.log.assign(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(c.shader, length, nullptr, c.log.data());
    c.log.resize(c.log.find('\0'));
    return c;
}

// A linked program of the two stages, or 0 (with the logs in the test's failure).
GLuint link(const std::string& vertex, const std::string& fragment) {
    const Compiled v = compile(vertex, kVertex), f = compile(fragment, kFragment);
    EXPECT_TRUE(v.ok) << v.log;
    EXPECT_TRUE(f.ok) << f.log;
    const GLuint program = glCreateProgram();
    glAttachShader(program, v.shader);
    glAttachShader(program, f.shader);
    glLinkProgram(program);
    glDeleteShader(v.shader);
    glDeleteShader(f.shader);
    GLint status = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &status);
    if (status == GL_TRUE) return program;
    std::array<char, 4096> log{};
    glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    ADD_FAILURE() << "link: " << log.data();
    glDeleteProgram(program);
    return 0;
}

const std::string kPhongVertex = R"(// The lecture's per-pixel Phong, vertex half: eye space out.
varying vec3 eye_pos;
varying vec3 eye_normal;
void main() {
    eye_pos = vec3(gl_ModelViewMatrix * gl_Vertex);
    eye_normal = normalize(gl_NormalMatrix * gl_Normal);
    gl_Position = ftransform();
}
)";

const std::string kPhongFragment = R"(// Light 0, lit per pixel.
varying vec3 eye_pos;
varying vec3 eye_normal;
void main() {
    vec3 n = normalize(eye_normal);
    vec3 to_light = normalize(gl_LightSource[0].position.xyz - eye_pos);
    vec3 to_eye = normalize(-eye_pos);
    vec3 mirrored = reflect(-to_light, n);
    float d = max(dot(n, to_light), 0.0);
    float s = pow(max(dot(mirrored, to_eye), 0.0), gl_FrontMaterial.shininess);
    gl_FragColor = gl_FrontLightProduct[0].ambient + d * gl_FrontLightProduct[0].diffuse
                 + s * gl_FrontLightProduct[0].specular;
}
)";

const std::string kPhongLightsFragment = R"(// Two lights, summed in a loop.
varying vec3 eye_pos;
varying vec3 eye_normal;
void main() {
    vec3 n = normalize(eye_normal);
    vec4 sum = gl_FrontLightModelProduct.sceneColor;
    for (int i = 0; i < 2; ++i) {
        vec3 l = normalize(gl_LightSource[i].position.xyz - eye_pos);
        vec3 r = reflect(-l, n);
        float d = max(dot(n, l), 0.0);
        float s = pow(max(dot(r, normalize(-eye_pos)), 0.0), gl_FrontMaterial.shininess);
        sum += gl_FrontLightProduct[i].ambient + d * gl_FrontLightProduct[i].diffuse
             + s * gl_FrontLightProduct[i].specular;
    }
    gl_FragColor = sum;
}
)";

const std::string kCoreVertex = R"(#version 330
in vec3 position;
in vec3 normal;
uniform mat4 model_view;
uniform mat4 projection;
out vec3 eye_normal;
void main() {
    eye_normal = mat3(model_view) * normal;
    gl_Position = projection * model_view * vec4(position, 1.0);
}
)";

const std::string kCoreFragment = R"(#version 330
in vec3 eye_normal;
uniform vec3 light_dir;
out vec4 color;
void main() {
    float d = 0.0;
    for (int i = 0; i < 2; ++i) d += 0.5 * max(dot(normalize(eye_normal), light_dir), 0.0);
    color = vec4(vec3(d), 1.0);
}
)";

const std::string kPassVertex = "void main() { gl_Position = gl_Vertex; }\n";

class GlslMesa : public ::testing::Test {
protected:
    gt::OffscreenContext ctx{64, 64};

    // The colour of the middle pixel after a full-viewport quad drawn with the program.
    std::array<int, 3> draw(GLuint program) {
        glViewport(0, 0, 64, 64);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glUseProgram(program);
        glBegin(GL_QUADS);
        glVertex2f(-1, -1);
        glVertex2f(1, -1);
        glVertex2f(1, 1);
        glVertex2f(-1, 1);
        glEnd();
        glUseProgram(0);
        glFinish();
        std::array<unsigned char, 4> px{};
        glReadPixels(32, 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        return {px[0], px[1], px[2]};
    }
};

TEST_F(GlslMesa, LecturePhongCompilesAndLinks) {
    const GLuint p = link(kPhongVertex, kPhongFragment);
    EXPECT_NE(p, 0u);
    glDeleteProgram(p);
    const GLuint q = link(kPhongVertex, kPhongLightsFragment);
    EXPECT_NE(q, 0u);
    glDeleteProgram(q);
    EXPECT_EQ(bound_loops(kPhongLightsFragment, kFragment).loops, 1);
}

TEST_F(GlslMesa, Version120AndCore330CompileAndLink) {
    const GLuint p = link("#version 120\n" + kPhongVertex, "#version 120\n" + kPhongLightsFragment);
    EXPECT_NE(p, 0u);
    glDeleteProgram(p);
    EXPECT_EQ(gt::glsl_dialect(kCoreFragment), gt::GlslDialect::Core330);
    const GLuint q = link(kCoreVertex, kCoreFragment);
    EXPECT_NE(q, 0u);
    glDeleteProgram(q);
}

// Each with an undeclared name on line 7, after bound_loops has put its prelude on an earlier
// line and, in the last, bounded a loop before it.
TEST_F(GlslMesa, ErrorsAtTheStudentsLine) {
    const std::string body =
        "varying vec3 eye_normal;\n"
        "void main() {\n"
        "    vec3 n = normalize(eye_normal);\n"
        "    float d = max(n.z, 0.0);\n"
        "    d *= 0.5;\n"
        "    gl_FragColor = vec4(vec3(d) * undeclared_tint, 1.0);\n"
        "}\n";
    const std::string loop =
        "varying vec3 eye_normal;\n"
        "void main() {\n"
        "    float d = 0.0;\n"
        "    for (int i = 0; i < 2; ++i)\n"
        "        d += eye_normal.z;\n"
        "    gl_FragColor = vec4(vec3(d) * undeclared_tint, 1.0);\n"
        "}\n";
    for (const std::string& src : {"// no #version\n" + body, "#version 120\n" + body,
                                   "\n" + loop}) {
        SCOPED_TRACE(src);
        const Compiled c = compile(src, kFragment);
        glDeleteShader(c.shader);
        EXPECT_FALSE(c.ok);
        const std::vector<GlslDiagnostic> d = gt::parse_glsl_log(c.log, kFragment);
        ASSERT_FALSE(d.empty()) << c.log;
        EXPECT_EQ(d.front().line, 7) << c.log;
        EXPECT_NE(d.front().message.find("undeclared_tint"), std::string::npos) << c.log;
        for (const GlslDiagnostic& e : d) EXPECT_EQ(e.line, 7) << e.message;
    }
}

TEST_F(GlslMesa, EndlessLoopsFinishMagenta) {
    const std::array<int, 3> magenta{255, 0, 255}, green{0, 255, 0};
    const std::vector<std::string> endless = {
        "void main() {\n    for(;;){}\n    gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0);\n}\n",
        "void main() {\n    while(true){}\n    gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0);\n}\n",
        "void main() {\n    do {} while (true);\n    gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0);\n}\n",
        // Finite, but far past the budget; and the budget is shared with a helper's loop.
        "float f() { float s = 0.0; for (int i = 0; i < 1000; ++i) s += 1.0; return s; }\n"
        "void main() {\n    float s = f();\n    for (int i = 0; i < 100; ++i) s += 1.0;\n"
        "    gl_FragColor = vec4(0.0, s > 0.0 ? 1.0 : 0.0, 0.0, 1.0);\n}\n",
    };
    for (const std::string& src : endless) {
        SCOPED_TRACE(src);
        const GLuint p = link(kPassVertex, src);
        ASSERT_NE(p, 0u);
        EXPECT_EQ(draw(p), magenta);
        glDeleteProgram(p);
    }
    // Within the budget the student's colour stands.
    const GLuint p = link(kPassVertex,
                          "void main() {\n    float s = 0.0;\n"
                          "    for (int i = 0; i < 1000; ++i) s += 1.0;\n"
                          "    gl_FragColor = vec4(0.0, s / 1000.0, 0.0, 1.0);\n}\n");
    ASSERT_NE(p, 0u);
    EXPECT_EQ(draw(p), green);
    glDeleteProgram(p);
    // An endless loop in the vertex stage ends too (it has no colour to show it).
    const GLuint q = link("void main() {\n    while (true) {}\n    gl_Position = gl_Vertex;\n}\n",
                          "void main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }\n");
    ASSERT_NE(q, 0u);
    EXPECT_EQ(draw(q), green);
    glDeleteProgram(q);
}

}  // namespace
