// test_export.cpp: code export without compiling anything: the numbers in the exported code
// read back to exactly the state's floats, the GLUT program has the promised shape, and
// `gltutor export` keeps the command line's promises (exit 2, one line, no partial file).
// Compiling and running the code: test_export_snippets.cpp and test_export_glut.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <regex>

#include "core/code/export.h"
#include "core/state/params.h"
#include "core/code/printer.h"
#include "core/state/state_json.h"
#include "export_test_util.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

float literal(const std::string& text) {
    char* end = nullptr;
    const float v = std::strtof(text.c_str(), &end);
    EXPECT_TRUE(*end == 'f' || *end == 0) << "not a float literal: " << text;
    return v;
}

std::vector<float> numbers(const std::string& list) {
    std::vector<float> out;
    static const std::regex num(R"([-+]?[0-9][0-9.eE+-]*f?)");
    for (auto it = std::sregex_iterator(list.begin(), list.end(), num); it != std::sregex_iterator(); ++it)
        out.push_back(literal(it->str()));
    return out;
}

// Every "GLfloat name[] = { a , b };" and "GLfloat name = a;" of the code, by name.
std::map<std::string, std::vector<float>> declarations(const std::string& code) {
    std::map<std::string, std::vector<float>> out;
    static const std::regex decl(R"(GLfloat (\w+)(\[\])? *= (\{[^}]*\}|[^;]+);)");
    for (auto it = std::sregex_iterator(code.begin(), code.end(), decl); it != std::sregex_iterator(); ++it) {
        EXPECT_EQ(out.count((*it)[1]), 0u) << "declared twice: " << (*it)[1];
        out[(*it)[1]] = numbers((*it)[3]);
    }
    return out;
}

// The arguments of the first call to `fn` in the code.
std::vector<float> call_args(const std::string& code, const std::string& fn, size_t from = 0) {
    const size_t p = code.find(fn + "(", from);
    if (p == std::string::npos) return {};
    const size_t e = code.find(");", p);
    std::string args = code.substr(p + fn.size() + 1, e - p - fn.size() - 1);
    // Drop comments (gluLookAt's /* eye */) before reading numbers.
    for (size_t c; (c = args.find("/*")) != std::string::npos;) args.erase(c, args.find("*/", c) + 2 - c);
    return numbers(args);
}

// The round trip: every number of the snippet is the command list's float, bit for bit, and
// the command list's float is the state's (through the parameter table).
void expect_round_trip(const Scene& s, int w, int h, const std::string& what) {
    SCOPED_TRACE(what);
    ExportOptions eo;
    eo.width = w;
    eo.height = h;
    const std::string code = export_snippet(s, eo);
    const auto decls = declarations(code);
    const auto calls = export_calls(s, w, h);
    size_t named = 0;
    for (const GlCall& c : calls) {
        if (c.array_name.empty() || c.fn == GlFn::Uniform1i || c.fn == GlFn::LightModeli) continue;
        ++named;
        auto it = decls.find(c.array_name);
        ASSERT_NE(it, decls.end()) << c.array_name << " is not declared\n" << code;
        ASSERT_EQ(static_cast<int>(it->second.size()), c.n) << c.array_name;
        const ParamDesc* p = c.param_path.empty() ? nullptr : find_param(c.param_path);
        for (int k = 0; k < c.n; ++k) {
            const float printed = it->second[static_cast<size_t>(k)];
            EXPECT_EQ(printed, c.v[static_cast<size_t>(k)]) << c.array_name << "[" << k << "]";
            if (p) {
                EXPECT_EQ(printed, p->floats_of(s)[k]) << c.param_path << "[" << k << "]";
            }
        }
    }
    EXPECT_EQ(decls.size(), named) << "a declaration no call uses";

    const auto clear = call_args(code, "glClearColor");
    ASSERT_EQ(clear.size(), 4u);
    for (size_t k = 0; k < 4; ++k) EXPECT_EQ(clear[k], s.clear_color[k]);
    const auto persp = call_args(code, "gluPerspective");
    ASSERT_EQ(persp.size(), 4u);
    EXPECT_EQ(persp[0], s.camera.fovy);
    EXPECT_EQ(persp[1], static_cast<float>(w) / static_cast<float>(h));
    EXPECT_EQ(persp[2], s.camera.znear);
    EXPECT_EQ(persp[3], s.camera.zfar);
    const auto look = call_args(code, "gluLookAt");
    ASSERT_EQ(look.size(), 9u);
    for (size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(look[k], s.camera.eye[k]);
        EXPECT_EQ(look[3 + k], s.camera.center[k]);
        EXPECT_EQ(look[6 + k], s.camera.up[k]);
    }
    size_t from = 0;
    for (int a = 0; a < 3; ++a) {
        if (s.rotation[static_cast<size_t>(a)] == 0) continue;
        const size_t p = code.find("glRotatef(", from);
        ASSERT_NE(p, std::string::npos);
        const auto r = call_args(code, "glRotatef", p);
        ASSERT_EQ(r.size(), 4u);
        EXPECT_EQ(r[0], s.rotation[static_cast<size_t>(a)]);
        EXPECT_EQ(r[1 + static_cast<size_t>(a)], 1.0f);
        from = p + 1;
    }
}

std::string headless() { return std::string(GLTUTOR_BINARY_DIR) + "/gltutor-headless"; }

void expect_bad_export(const std::string& args, const std::string& must_mention) {
    const std::string out = temp_dir() + "/bad-export.c";
    std::filesystem::remove(out);
    const RunResult r = run("env -u DISPLAY " + gltutor() + " export " + args + " --out " + out);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("gltutor: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(must_mention), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << "a partial file was written for " << args;
    for (const auto& e : std::filesystem::directory_iterator(temp_dir()))
        EXPECT_EQ(e.path().filename().string().find("bad-export.c.tmp"), std::string::npos);
}

}  // namespace

TEST(Export, SnippetIsTheCommandWindowsCodeWithExactFloats) {
    const Scene s = default_scene(Tutor::LightMaterial);
    const std::string code = export_snippet(s);
    // One comment line saying what produced it, then the code.
    const std::string first = code.substr(0, code.find('\n'));
    EXPECT_EQ(first.rfind("/* gltutor ", 0), 0u) << first;
    EXPECT_NE(first.find("lightmaterial"), std::string::npos);
    EXPECT_NE(first.find("function body"), std::string::npos);
    EXPECT_EQ(first.substr(first.size() - 2), "*/");
    EXPECT_NE(code.find("GLfloat light_pos[] = { -2.0f , 2.0f , 2.0f , 1.0f };"), std::string::npos) << code;
    EXPECT_NE(code.find("GLfloat material_Kd[] = { 0.427451f , 0.470588f , 0.541176f , 1.0f };"),
              std::string::npos);
    EXPECT_NE(code.find("gluPerspective(60.0f, 1.0f, 0.5f, 8.0f);"), std::string::npos);
    EXPECT_NE(code.find("glEnable(GL_LIGHT0);"), std::string::npos);
    EXPECT_NE(code.find("draw_model();"), std::string::npos);
    // The rest is exactly the printer's text for the same command list.
    PrintOptions po;
    po.round_trip = true;
    EXPECT_EQ(code.substr(first.size() + 1), print_code(export_calls(s, 512, 512), po).text);
    // The aspect ratio follows the view's size.
    ExportOptions wide;
    wide.width = 640;
    wide.height = 480;
    EXPECT_NE(export_snippet(s, wide).find("gluPerspective(60.0f, 1.3333334f, 0.5f, 8.0f);"), std::string::npos);
}

TEST(Export, RoundTripLiteralsAreShortAndReadable) {
    EXPECT_EQ(format_float(60, true), "60.0f");
    EXPECT_EQ(format_float(180, true), "180.0f");
    EXPECT_EQ(format_float(0.5f, true), "0.5f");
    EXPECT_EQ(format_float(-2, true), "-2.0f");
    EXPECT_EQ(format_float(0.427451f, true), "0.427451f");
    EXPECT_EQ(format_float(1e-7f, true), "1e-07f");
    std::mt19937 rng(7);
    for (int i = 0; i < 20000; ++i) {
        const float v = std::ldexp(uniform(rng, -1, 1), std::uniform_int_distribution<int>(-30, 30)(rng));
        const std::string t = format_float(v, true);
        ASSERT_EQ(std::strtof(t.c_str(), nullptr), v) << t;
        ASSERT_EQ(t.back(), 'f');
        ASSERT_NE(t.find_first_of(".e"), std::string::npos) << t << " would be an int literal";
    }
}

TEST(Export, NumbersParseBackToTheStatesFloats) {
    for (const NamedScene& n : export_scenes(0, true)) expect_round_trip(n.scene, n.width, n.height, n.name);
    std::mt19937 rng(99);
    for (int i = 0; i < 300; ++i) {
        const int w = std::uniform_int_distribution<int>(16, 2000)(rng), h = std::uniform_int_distribution<int>(16, 2000)(rng);
        expect_round_trip(random_scene(rng, true), w, h, "random " + std::to_string(i));
    }
}

TEST(Export, GlutProgramHasThePromisedShape) {
    const Scene s = default_scene(Tutor::LightPosition);
    const Mesh mesh = load_model(s.model);
    const std::string prog = export_glut_program(s, mesh, 320, 200);
    for (const char* must : {"#include <GL/glut.h>", "glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_DOUBLE);",
                             "glutInitWindowSize(320, 200);", "glutInitWindowPosition(50, 50);",
                             "glutDisplayFunc(display);", "glutReshapeFunc(reshape);",
                             "glutKeyboardFunc(keyboard);", "key == 27 || key == 'q'",
                             "cc -std=c99 -Wall -Wextra -Werror prog.c -lglut -lGLU -lGL -lm",
                             "glutSwapBuffers();", "static void lighting(void)",
                             "gluPerspective(60.0f, (GLfloat) window_width / (GLfloat) window_height, 0.5f, 8.0f);"})
        EXPECT_NE(prog.find(must), std::string::npos) << must;
    // The lighting code comes first; the model's data last.
    const size_t lighting = prog.find("static void lighting(void)");
    EXPECT_LT(lighting, prog.find("static void display(void)"));
    EXPECT_LT(lighting, prog.find("glLightfv("));
    EXPECT_GT(prog.find("static const GLfloat model_vertices["), prog.find("int main("));
    // Its lighting declarations are the snippet's, number for number.
    ExportOptions eo;
    eo.width = 320;
    eo.height = 200;
    EXPECT_EQ(declarations(prog), declarations(export_snippet(s, eo)));
    // No trailing blanks, no tabs: it is meant to be read.
    EXPECT_EQ(prog.find(" \n"), std::string::npos);
    EXPECT_EQ(prog.find('\t'), std::string::npos);
}

TEST(Export, GlutProgramMeshDataIsTheMeshBitForBit) {
    Scene s = default_scene(Tutor::LightPosition);
    s.model = {"sphere", 5};
    Mesh mesh = load_model(s.model);
    mesh.normals[1] = -0.0f;  // the sign of zero survives too
    const std::string prog = export_glut_program(s, mesh, 64, 64);
    auto array = [&](const std::string& name) {
        const size_t p = prog.find("static const GLfloat " + name + "[");
        EXPECT_NE(p, std::string::npos) << name;
        const size_t b = prog.find('{', p), e = prog.find("};", p);
        return numbers(prog.substr(b, e - b));
    };
    const auto pos = array("model_vertices"), nrm = array("model_normals");
    ASSERT_EQ(pos.size(), mesh.positions.size());
    ASSERT_EQ(nrm.size(), mesh.normals.size());
    EXPECT_EQ(std::memcmp(pos.data(), mesh.positions.data(), pos.size() * sizeof(float)), 0);
    EXPECT_EQ(std::memcmp(nrm.data(), mesh.normals.data(), nrm.size() * sizeof(float)), 0);
    EXPECT_TRUE(std::signbit(nrm[1]));
}

TEST(Export, TheTorusIsGlutsOwn) {
    const Scene s = default_scene(Tutor::LightMaterial);
    const std::string prog = export_glut_program(s, load_model(s.model), 512, 512);
    EXPECT_NE(prog.find("glutSolidTorus(0.25, 0.75, 28, 28);"), std::string::npos);
    EXPECT_EQ(prog.find("model_vertices"), std::string::npos);
    // A mesh that is not GLUT's torus (here: changed) gets its arrays.
    Mesh other = load_model(s.model);
    other.positions[0] += 0.001f;
    EXPECT_EQ(export_glut_program(s, other, 512, 512).find("glutSolidTorus"), std::string::npos);
}

TEST(Export, TitleAndNamesCannotBreakTheCode) {
    Scene s = default_scene(Tutor::LightMaterial);
    ExportOptions eo;
    eo.format = ExportFormat::Glut;
    eo.window_title = "a \"quoted\" \\ title */ with\nnewline";
    const std::string prog = export_glut_program(s, load_model(s.model), eo);
    EXPECT_NE(prog.find(R"(glutCreateWindow("a \"quoted\" \\ title */ with\nnewline");)"), std::string::npos);
}

TEST(Export, FormatsAndFileNames) {
    ExportFormat f{};
    EXPECT_TRUE(parse_export_format("glut", f));
    EXPECT_EQ(f, ExportFormat::Glut);
    EXPECT_TRUE(parse_export_format("snippet", f));
    EXPECT_EQ(f, ExportFormat::Snippet);
    EXPECT_FALSE(parse_export_format("pdf", f));
    const Scene s = default_scene(Tutor::LightPosition);
    EXPECT_EQ(suggested_export_filename(s, ExportFormat::Glut), "lightposition.c");
    EXPECT_EQ(suggested_export_filename(s, ExportFormat::Snippet), "lightposition-snippet.c");
    ExportOptions eo;
    eo.format = ExportFormat::Glut;
    EXPECT_NE(export_code(s, eo).find("int main("), std::string::npos);
    eo.width = 0;
    EXPECT_THROW(export_code(s, eo), std::invalid_argument);
}

// ---- the command line ----------------------------------------------------------------------

TEST(ExportCli, WritesSnippetAndGlutWithNoDisplayFromBothExecutables) {
    for (const std::string& exe : {gltutor(), headless()}) {
        const std::string snip = temp_dir() + "/cli-snippet.c", prog = temp_dir() + "/cli-prog.c";
        RunResult r = run("env -u DISPLAY " + exe + " export --out " + snip);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(slurp(snip), export_snippet(default_scene(Tutor::LightMaterial)));
        r = run("env -u DISPLAY " + exe + " export --tutor lightposition --format glut --size 320x200 --out " + prog);
        ASSERT_EQ(r.status, 0) << r.err;
        const Scene s = default_scene(Tutor::LightPosition);
        EXPECT_EQ(slurp(prog), export_glut_program(s, load_model(s.model), 320, 200));
    }
}

TEST(ExportCli, StateModelAndStdout) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.lights[0].position = {0.1f, 0.2f, 0.3f, 1};
    s.front.shininess = 77.7f;
    const std::string state = temp_dir() + "/export-state.json";
    write_text(state, scene_to_json(s));
    const RunResult r = run(gltutor() + " export --state " + state + " --size 300x100 --out -");
    ASSERT_EQ(r.status, 0) << r.err;
    ExportOptions eo;
    eo.width = 300;
    eo.height = 100;
    EXPECT_EQ(r.out, export_snippet(s, eo));
    EXPECT_NE(r.out.find("GLfloat light_pos[] = { 0.1f , 0.2f , 0.3f , 1.0f };"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("GLfloat material_Se   = 77.7f;"), std::string::npos) << r.out;
    const RunResult m = run(gltutor() + " export --model sphere --format glut --out -");
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_NE(m.out.find("gltutor's sphere"), std::string::npos);
}

TEST(ExportCli, BadInputGivesOneLineExit2AndNoFile) {
    const std::string d = temp_dir();
    write_text(d + "/export-malformed.json", "{\n  \"lights\": [ {\"enabled\": tru } ]\n}\n");
    expect_bad_export("--state " + d + "/export-malformed.json", "export-malformed.json:2:");
    write_text(d + "/export-range.json", "{\"material\": {\"front\": {\"shininess\": 129}}}");
    expect_bad_export("--state " + d + "/export-range.json", "legal: [0, 128]");
    expect_bad_export("--state " + d + "/no-such-state.json", "no-such-state.json");
    expect_bad_export("--format pdf", "--format pdf");
    expect_bad_export("--size 0x100", "--size 0x100");
    expect_bad_export("--size wide", "WIDTHxHEIGHT");
    expect_bad_export("--tutor lightshow", "lightshow");
    expect_bad_export("--model nosuchmodel --format glut", "nosuchmodel");
    write_text(d + "/export-broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    expect_bad_export("--model " + d + "/export-broken.obj --format glut", "export-broken.obj");
}

TEST(ExportCli, FailureLeavesAnExistingFileAlone) {
    const std::string out = temp_dir() + "/keep.c";
    write_text(out, "/* the student's own file */\n");
    const RunResult r = run(gltutor() + " export --format nope --out " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(slurp(out), "/* the student's own file */\n");
    const RunResult w = run(gltutor() + " export --out /nonexistent-dir/x.c");
    EXPECT_EQ(w.status, 2);
    EXPECT_EQ(count_lines(w.err), 1) << w.err;
    EXPECT_NE(w.err.find("/nonexistent-dir/x.c"), std::string::npos) << w.err;
}

// `gltutor export > lighting.c`, as `gltutor state > mystate.json`: without --out (or with
// --out -) the code goes to standard output, byte for byte what --out FILE writes.
TEST(ExportCli, WithoutOutItPrintsWhatOutFileWrites) {
    const std::string file = temp_dir() + "/stdout-twin.c";
    for (const std::string args : {"", " --format glut --tutor lightposition --size 320x200"}) {
        const RunResult printed = run(gltutor() + " export" + args);
        ASSERT_EQ(printed.status, 0) << args << printed.err;
        EXPECT_TRUE(printed.err.empty()) << printed.err;
        const RunResult dash = run(gltutor() + " export" + args + " --out -");
        ASSERT_EQ(dash.status, 0) << dash.err;
        std::filesystem::remove(file);
        const RunResult written = run(gltutor() + " export" + args + " --out " + file);
        ASSERT_EQ(written.status, 0) << written.err;
        EXPECT_TRUE(written.out.empty());
        EXPECT_FALSE(printed.out.empty());
        EXPECT_EQ(printed.out, slurp(file)) << args;
        EXPECT_EQ(dash.out, printed.out) << args;
    }
    const Scene s = default_scene(Tutor::LightPosition);
    EXPECT_EQ(run(gltutor() + " export --format glut --tutor lightposition --size 320x200").out,
              export_glut_program(s, load_model(s.model), 320, 200));
}
