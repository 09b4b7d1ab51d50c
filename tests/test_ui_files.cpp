// test_ui_files.cpp: the window's files and code, offscreen (ImGui over OSMesa): the "All code"
// page and the changed-line highlight, copying the exact snippet to the clipboard, exporting a
// C file that compiles, sessions saved and opened (bad files leave everything as it was),
// resetting a page or everything, and PNGs of the screen view and the window.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "core/code/export.h"
#include "core/state/params.h"
#include "core/render/render.h"
#include "core/state/state_json.h"
#include "export_test_util.h"
#include "ui/pages.h"
#include "ui/theme.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

// A fresh directory per test.
std::string test_dir(const std::string& name) {
    const std::string d = temp_dir() + "/ui-files-" + name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

// Runs a test body in another working directory (the dialogs' defaults are relative).
struct InDirectory {
    explicit InDirectory(const std::string& d) : old(std::filesystem::current_path()) {
        std::filesystem::current_path(d);
    }
    ~InDirectory() { std::filesystem::current_path(old); }
    std::filesystem::path old;
};

nlohmann::json layout(UiHarness& ui) {
    return nlohmann::json::parse(ui.app().layout_json());
}

// Types into the dialog's path field (it has focus and its text selected) and presses Enter.
void answer_dialog(UiHarness& ui, const std::string& path) {
    ui.frames(3);
    ASSERT_NE(ui.app().dialog_name(), "");
    ui.type(path);
    ui.key(kEnterKey);
    ui.frames(2);
}

// "GLfloat name[] = { 1.0f, 2.0f };" and "GLfloat name = 3.0f;": every declaration's numbers.
std::map<std::string, std::vector<float>> declarations(const std::string& code) {
    std::map<std::string, std::vector<float>> out;
    for (size_t at = code.find("GLfloat "); at != std::string::npos; at = code.find("GLfloat ", at + 1)) {
        const size_t name_begin = at + 8;
        const size_t name_end = code.find_first_of("[ =", name_begin);
        const size_t eq = code.find('=', name_end), semi = code.find(';', name_end);
        if (name_end == std::string::npos || eq == std::string::npos || semi == std::string::npos) break;
        std::vector<float>& v = out[code.substr(name_begin, name_end - name_begin)];
        const std::string nums = code.substr(eq + 1, semi - eq - 1);
        for (const char* p = nums.c_str(); *p;) {
            char* end = nullptr;
            const float f = std::strtof(p, &end);
            if (end == p) {
                ++p;  // '{', ',', '}', spaces
                continue;
            }
            v.push_back(f);
            p = end;
            if (*p == 'f') ++p;
        }
    }
    return out;
}

Viewport screen_viewport(UiHarness& ui) {
    const ui::Rect r = ui.app().layout().screen;
    // The harness's framebuffer is the display: one pixel per logical pixel.
    const int x = static_cast<int>(std::lround(r.x)), w = static_cast<int>(std::lround(r.x + r.w)) - x;
    const int top = static_cast<int>(std::lround(r.y)), bottom = static_cast<int>(std::lround(r.y + r.h));
    return Viewport{x, 0, w, bottom - top};
}

size_t line_of(const std::string& text, const std::string& what) {
    const size_t at = text.find(what);
    if (at == std::string::npos) return std::string::npos;
    return static_cast<size_t>(
        std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

} // namespace

// ---- the "All code" page ---------------------------------------------------------------------

TEST(UiAllCode, ShowsTheWholeProgramInOrderAndItsNumbersDrag) {
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::C);
    ui.frames(2);
    EXPECT_EQ(ui.app().active().page, ui::Page::AllCode);
    const std::string code = layout(ui)["code"];
    EXPECT_EQ(code, print_code(Renderer::screen_calls(ui.scene(), screen_viewport(ui))).text);
    // The order it runs in: the light's colours, glMaterial*, glLightModel*, the enables,
    // glShadeModel, the viewing transform and then the light's position (a light in the world).
    size_t last = 0;
    for (const char* call :
         {"GLfloat light_Kd[]", "glLightfv(GL_LIGHT0, GL_DIFFUSE", "glMaterialfv(GL_FRONT, GL_DIFFUSE",
          "glLightModelfv(GL_LIGHT_MODEL_AMBIENT", "glEnable(GL_LIGHTING);", "glEnable(GL_LIGHT0);",
          "glShadeModel(GL_SMOOTH);", "gluLookAt(", "glLightfv(GL_LIGHT0, GL_POSITION, light_pos);"}) {
        const size_t at = code.find(call);
        ASSERT_NE(at, std::string::npos) << call << "\n" << code;
        EXPECT_GE(at, last) << call << " out of order\n" << code;
        last = std::max(last, at);
    }
    // Every number on it is still a handle.
    const float se = ui.scene().front.shininess;
    ui.drag(UiHarness::centre(ui.span("material.front.shininess", 0).rect), 0, -20);
    EXPECT_NEAR(ui.scene().front.shininess, se + 20 * 0.25f, 1e-3f);
    ui.drag(UiHarness::centre(ui.span("camera.eye", 2).rect), 20, 0);
    EXPECT_NE(ui.scene().camera.eye[2], default_scene(Tutor::LightMaterial).camera.eye[2]);
    // Its numbers fit in the command window (it is scaled, not cut off), at a readable size.
    const ui::Rect cmd = ui.app().layout().command;
    for (const ui::SpanHit& h : ui.app().command_window().hits())
        EXPECT_TRUE(cmd.contains(h.rect.x + h.rect.w / 2, h.rect.y + h.rect.h / 2)) << h.param_path;
    // c again: back to the page it came from; both tutors have the page.
    ui.app().key(ui::Key::C);
    ui.frames();
    EXPECT_EQ(ui.app().active().page, ui::Page::Material);
    ui.app().set_tutor(Tutor::LightPosition);
    ui.frames();
    ui.app().key(ui::Key::C);
    ui.frames(2);
    EXPECT_EQ(ui.app().active().page, ui::Page::AllCode);
    EXPECT_NE(std::string(layout(ui)["code"]).find("glMaterialfv"), std::string::npos);
    ui.app().key(ui::Key::C);
    ui.frames();
    EXPECT_EQ(ui.app().active().page, ui::Page::Position);
}

// ---- the "Shader version" page -----------------------------------------------------------

// On the page the screen view is drawn by the page's own shaders: the same picture.
TEST(UiShaderVersion, TheScreenViewIsDrawnByTheShadersAndLooksTheSame) {
    UiHarness ui(1280, 800);
    ui.app().apply_preset("Brass");
    ui.frames(3);
    EXPECT_EQ(layout(ui)["screen_pipeline"], "fixed");
    const Image fixed = ui.pixels();
    ui.app().key(ui::Key::V);
    ui.frames(3);
    EXPECT_EQ(layout(ui)["screen_pipeline"], "gl33") << ui.app().status();
    const Image shaders = ui.pixels();
    const ui::Rect r = ui.app().layout().screen;
    // Below the view's label, which says who draws it.
    int worst = 0, lit = 0;
    for (int y = static_cast<int>(r.y) + 30; y < static_cast<int>(r.y + r.h); ++y)
        for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w); ++x)
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(int(fixed.at(x, y)[c]) - int(shaders.at(x, y)[c])));
                lit += c == 0 && fixed.at(x, y)[0] > 80;
            }
    EXPECT_LE(worst, 1);
    EXPECT_GT(lit, 1000) << "the model is in view";
    // Any other page: fixed function again.
    ui.app().key(ui::Key::V);
    ui.frames(2);
    EXPECT_EQ(layout(ui)["screen_pipeline"], "fixed");
}

TEST(UiShaderVersion, ShowsEachCallAboveItsUniformAndTheShadersAndItsNumbersDrag) {
    UiHarness ui(1920, 1200);  // the whole lighting code in view, glShadeModel included
    ui.app().key(ui::Key::V);
    ui.frames(2);
    EXPECT_EQ(ui.app().active().page, ui::Page::ShaderVersion);
    const std::string code = layout(ui)["code"];
    // Line by line: the fixed-function call, then its replacement; then the GLSL it feeds.
    size_t last = 0;
    for (const char* line :
         {"/* glLightfv(GL_LIGHT0, GL_DIFFUSE, light_Kd); */\nglUniform4fv(u_light_Kd[0], 1, light_Kd);\n",
          "/* glMaterialf(GL_FRONT, GL_SHININESS, material_Se); */\nglUniform1f(u_material_Se[0], material_Se);\n",
          "/* glShadeModel(GL_SMOOTH); */\nglUniform1i(u_flat_shading, GL_FALSE);\n",
          "/* gluLookAt(eye, center, up); */\nmat4_look_at(modelview, ",
          "/* glLightfv(GL_LIGHT0, GL_POSITION, light_pos): GL keeps the point in eye space, modelview * "
          "light_pos */\nglUniform4fv(u_light_pos[0], 1, eye_point(modelview, light_pos));\n",
          "draw_model(projection, modelview);\n", "uniform vec4  light_pos[8];", "vec4 lit_color(vec3 P, vec3 n, int side)",
          "// The vertex stage", "// The fragment stage"}) {
        const size_t at = code.find(line);
        ASSERT_NE(at, std::string::npos) << line << "\n" << code;
        EXPECT_GE(at, last) << line << " out of order";
        last = std::max(last, at);
    }
    // The numbers are the same handles as on the other pages.
    const float se = ui.scene().front.shininess;
    ui.drag(UiHarness::centre(ui.span("material.front.shininess", 0).rect), 0, -20);
    EXPECT_NEAR(ui.scene().front.shininess, se + 20 * 0.25f, 1e-3f);
    ui.frames(2);
    EXPECT_NE(std::string(layout(ui)["code"]).find(format_float(ui.scene().front.shininess, false)), std::string::npos);
    // GL_FALSE of u_flat_shading is glShadeModel's switch: a click makes it GL_FLAT.
    ui.click(UiHarness::centre(ui.span("shade_model", 0).rect));
    ui.frames(2);
    EXPECT_EQ(ui.scene().shade_model, ShadeModel::Flat);
    EXPECT_NE(std::string(layout(ui)["code"]).find("/* glShadeModel(GL_FLAT); */\nglUniform1i(u_flat_shading, GL_TRUE);"),
              std::string::npos);
    // v again: back to the page it came from; c and v go between the two whole programs.
    ui.app().key(ui::Key::V);
    ui.frames();
    EXPECT_EQ(ui.app().active().page, ui::Page::Material);
    ui.app().key(ui::Key::C);
    ui.app().key(ui::Key::V);
    ui.frames();
    EXPECT_EQ(ui.app().active().page, ui::Page::ShaderVersion);
    ui.app().key(ui::Key::V);
    ui.frames();
    EXPECT_EQ(ui.app().active().page, ui::Page::Material);
    // lightposition has the page too.
    ui.app().set_tutor(Tutor::LightPosition);
    ui.app().key(ui::Key::V);
    ui.frames(2);
    EXPECT_EQ(ui.app().active().page, ui::Page::ShaderVersion);
    EXPECT_NE(std::string(layout(ui)["code"]).find("mat4_look_at(modelview"), std::string::npos);
}

// The page in normal and lecture mode (written to GLTUTOR_SCREENSHOT_DIR when set, to look at):
// the fixed-function calls are comments, drawn in the comment colour.
TEST(UiShaderVersion, CommentsAreDrawnInTheirOwnColourInBothModes) {
    const char* env = std::getenv("GLTUTOR_SCREENSHOT_DIR");
    const std::string dir = env ? env : test_dir("shader_version_shots");
    for (bool lecture : {false, true}) {
        UiHarness shot(1600, 1000);
        shot.app().set_lecture(lecture);
        shot.app().key(ui::Key::V);
        shot.frames(4);
        const Image img = shot.pixels();
        write_png(dir + (lecture ? "/shader-version-lecture.png" : "/shader-version.png"), img);
        // The comment colour is the only green one in the code (text, numbers, words and help
        // are not): count the pixels of glyphs drawn in it, antialiased edges included.
        const ImU32 c = ui::code_palette(lecture).comment;
        ASSERT_GT(int((c >> 8) & 0xff), int(c & 0xff) + 20);
        const ui::Rect r = shot.app().layout().command;
        int comment_pixels = 0;
        for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h); ++y)
            for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w); ++x) {
                const uint8_t* p = img.at(x, y);
                comment_pixels += p[1] > p[0] + 20 && p[1] > p[2] + 20;
            }
        EXPECT_GT(comment_pixels, 500) << (lecture ? "lecture" : "normal") << " mode";
    }
}

// A drag holds the fade: between two moves (a slow machine, a pause) the dragged line stays lit
// and the tutor asks for no frames; after the release it fades.
TEST(UiAllCode, DragHoldsTheChangedLinesFade) {
    UiHarness ui(1280, 800);
    ui.frames(70);
    const ui::SpanHit se = ui.span("material.front.shininess", 0);
    const ImVec2 at = UiHarness::centre(se.rect);
    ui.move(at);
    ui.button(true);
    ui.move(ImVec2(at.x, at.y - 8));
    ui.move(ImVec2(at.x, at.y - 16));
    const size_t se_line = line_of(layout(ui)["code"], "GLfloat material_Se");
    ASSERT_NE(se_line, std::string::npos);
    EXPECT_FALSE(ui.app().wants_more_frames()) << "a drag holding still needs no frames";
    ui.frames(90);  // well over the second a fade lasts
    EXPECT_EQ(layout(ui)["line_highlights"][se_line].get<float>(), 1.0f) << "the fade holds during the drag";
    ui.button(false);
    EXPECT_TRUE(ui.app().wants_more_frames()) << "the fade starts at the release";
    ui.frames(90);
    EXPECT_EQ(layout(ui)["line_highlights"][se_line].get<float>(), 0.0f);
    EXPECT_FALSE(ui.app().wants_more_frames());
}

TEST(UiAllCode, ChangedLinesAreHighlightedAndFadeWithinASecond) {
    UiHarness ui(1280, 800);
    ui.frames(70);
    ASSERT_FALSE(ui.app().wants_more_frames()) << "an idle tutor asks for no frames";
    const Image before = ui.pixels();
    const ui::SpanHit se = ui.span("material.front.shininess", 0);
    // Press and move without releasing: mid-drag, the changed line is lit.
    const ImVec2 at = UiHarness::centre(se.rect);
    ui.frames(20);
    ui.move(at);
    ui.button(true);
    for (int i = 1; i <= 5; ++i)
        ui.move(ImVec2(at.x, at.y - 4.0f * static_cast<float>(i)));
    ui.button(false);
    const std::string code = layout(ui)["code"];
    const size_t se_line = line_of(code, "GLfloat material_Se");
    const size_t pos_line = line_of(code, "GLfloat light_pos[]");
    ASSERT_NE(se_line, std::string::npos) << code;
    std::vector<float> lit = layout(ui)["line_highlights"];
    ASSERT_EQ(lit.size(),
              static_cast<size_t>(std::count(code.begin(), code.end(), '\n') + (code.back() != '\n')));
    EXPECT_GT(lit[se_line], 0.9f);
    EXPECT_EQ(lit[pos_line], 0.0f) << "an unchanged line is not lit";
    EXPECT_EQ(std::count_if(lit.begin(), lit.end(), [](float f) { return f > 0; }), 1);
    EXPECT_TRUE(ui.app().wants_more_frames()) << "the fade needs frames";
    // The band is drawn: at the left of the line (under no text), the pixels differ.
    // "GLfloat material_Se   = " is the same text before and after: only the band changes it.
    const float x0 = ui.app().layout().command.x;
    const ui::Rect band{x0, se.rect.y, se.rect.x - 2 - x0, se.rect.h};
    EXPECT_GT(pixels_changed(before, ui.pixels(), band), 10);
    ui.frames(30);
    lit = layout(ui)["line_highlights"].get<std::vector<float>>();
    EXPECT_GT(lit[se_line], 0.0f);
    EXPECT_LT(lit[se_line], 0.9f) << "fading";
    ui.frames(40); // over a second after the last change
    lit = layout(ui)["line_highlights"].get<std::vector<float>>();
    EXPECT_EQ(lit[se_line], 0.0f);
    EXPECT_FALSE(ui.app().wants_more_frames()) << "no frames once the highlight has gone";
    EXPECT_EQ(pixels_changed(before, ui.pixels(), band), 0);
    // Switching pages lights nothing: the lines are new, not changed.
    ui.app().key(ui::Key::L);
    ui.frames(2);
    lit = layout(ui)["line_highlights"].get<std::vector<float>>();
    EXPECT_EQ(std::count_if(lit.begin(), lit.end(), [](float f) { return f > 0; }), 0);
}

// ---- copy and export -----------------------------------------------------------------------

TEST(UiExport, CopyPutsTheExactSnippetOnTheClipboard) {
    UiHarness ui(1280, 800);
    ui.app().apply_preset("Ruby");
    ui.drag(UiHarness::centre(ui.span("lights[0].position", 0).rect), 37, 0, 10, true);
    ui.frames();
    ui.app().key(ui::Key::CopyCode);
    ui.frames();
    const std::string clip = ImGui::GetClipboardText();
    const Viewport vp = screen_viewport(ui);
    ExportOptions eo;
    eo.width = vp.width;
    eo.height = vp.height;
    EXPECT_EQ(clip, export_snippet(ui.scene(), eo))
        << "the text of gltutor export --format snippet --size WxH";
    // Every declared number reads back to exactly the scene's float.
    const auto decls = declarations(clip);
    int checked = 0;
    for (const GlCall& c : export_calls(ui.scene(), vp.width, vp.height)) {
        if (c.array_name.empty() || c.param_path.empty() || !decls.count(c.array_name)) continue;
        const ParamDesc* p = find_param(c.param_path);
        ASSERT_NE(p, nullptr) << c.param_path;
        const auto& v = decls.at(c.array_name);
        ASSERT_EQ(static_cast<int>(v.size()), c.n) << c.array_name;
        for (int k = 0; k < c.n; ++k) {
            EXPECT_EQ(v[static_cast<size_t>(k)], p->floats_of(ui.scene())[k])
                << c.array_name << "[" << k << "]";
            ++checked;
        }
    }
    EXPECT_GT(checked, 20);
    EXPECT_EQ(decls.at("light_pos")[0], ui.scene().lights[0].position[0]);
    const int lines = static_cast<int>(std::count(clip.begin(), clip.end(), '\n'));
    EXPECT_EQ(ui.app().status().rfind("Copied " + std::to_string(lines) + " lines to the clipboard", 0), 0u)
        << ui.app().status();
    EXPECT_FALSE(ui.app().status_is_error());
}

TEST(UiExport, TheDialogWritesACFileThatCompiles) {
    const std::string dir = test_dir("export");
    InDirectory in(dir);
    UiHarness ui(1280, 800);
    ui.app().apply_preset("Gold");
    ui.app().key(ui::Key::ExportCode);
    ui.frames(3);
    EXPECT_EQ(ui.app().dialog_name(), "Export C file");
    const auto j = layout(ui);
    EXPECT_EQ(j["dialog"], "Export C file");
    // The default name is offered; Enter takes it.
    ui.key(kEnterKey);
    ui.frames(2);
    EXPECT_EQ(ui.app().dialog_name(), "") << ui.app().status();
    const std::string path = dir + "/" + suggested_export_filename(ui.scene(), ExportFormat::Snippet);
    ASSERT_TRUE(std::filesystem::exists(path)) << ui.app().status();
    const Viewport vp = screen_viewport(ui);
    ExportOptions eo;
    eo.width = vp.width;
    eo.height = vp.height;
    EXPECT_EQ(slurp(path), export_snippet(ui.scene(), eo));
    EXPECT_NE(ui.app().status().find("Wrote"), std::string::npos) << ui.app().status();
    // The snippet goes inside a function body, as its comment says: it compiles there.
    const std::string c_file = dir + "/homework.c";
    write_text(c_file,
               "#include <GL/gl.h>\n#include <GL/glu.h>\nvoid draw_model(void);\nvoid display(void) {\n" +
                   slurp(path) + "}\n");
    const RunResult cc =
        run(c_compiler() + " -std=c99 -Wall -Wextra -Werror -c " + c_file + " -o " + dir + "/homework.o");
    EXPECT_EQ(cc.status, 0) << cc.err;
    // The GLUT program, as the menu writes it, builds with the lecture's command line.
    const std::string prog = dir + "/prog.c";
    ASSERT_TRUE(ui.app().export_file(prog, ExportFormat::Glut, 320, 240)) << ui.app().status();
    EXPECT_EQ(slurp(prog), export_glut_program(ui.scene(), load_model(ui.scene().model), 320, 240));
    const RunResult glut = run(student_compile(prog, dir + "/prog"));
    EXPECT_EQ(glut.status, 0) << glut.err;
    EXPECT_NE(ui.app().status().find("a GLUT program, 320x240"), std::string::npos) << ui.app().status();
    // And the OpenGL 3.3 core program, with the command its comment gives.
    const std::string gl33 = dir + "/prog-gl33.c";
    ASSERT_TRUE(ui.app().export_file(gl33, ExportFormat::Gl33, 320, 240)) << ui.app().status();
    ExportOptions go;
    go.format = ExportFormat::Gl33;
    go.width = 320;
    go.height = 240;
    EXPECT_EQ(slurp(gl33), export_code(ui.scene(), go));
    const RunResult core = run(c_compiler() + " -std=c99 -Wall -Wextra -Werror " + gl33 + " -lglfw -lGL -lm -o " + dir + "/prog-gl33");
    EXPECT_EQ(core.status, 0) << core.err;
    EXPECT_NE(ui.app().status().find("an OpenGL 3.3 core program, 320x240"), std::string::npos) << ui.app().status();
}

TEST(UiExport, APathThatCannotBeWrittenShowsAnErrorAndWritesNothing) {
    const std::string dir = test_dir("unwritable");
    UiHarness ui(1280, 800);
    const Scene before = ui.scene();
    // A directory that is a file: fails for every user, root included.
    write_text(dir + "/notes", "not a directory\n");
    ui.app().key(ui::Key::ExportCode);
    answer_dialog(ui, dir + "/notes/lighting.c");
    EXPECT_TRUE(ui.app().status_is_error());
    EXPECT_NE(ui.app().status().find(dir + "/notes/lighting.c"), std::string::npos) << ui.app().status();
    EXPECT_EQ(ui.app().dialog_name(), "Export C file") << "the dialog stays open to try another path";
    ui.app().key(ui::Key::Escape);
    ui.key(kEscapeKey);
    ui.frames(2);
    EXPECT_EQ(ui.app().dialog_name(), "");
    EXPECT_FALSE(ui.app().take_requests().quit) << "Esc closed the dialog, it did not quit";
    EXPECT_TRUE(ui.scene() == before);
}

TEST(UiExport, AReadOnlyDirectoryShowsAnErrorAndChangesNothing) {
    if (::geteuid() == 0)
        GTEST_SKIP() << "running as root, which ignores the read-only directory's permissions";
    const std::string dir = test_dir("readonly");
    UiHarness ui(1280, 800);
    const Scene before = ui.scene();
    const std::string ro = dir + "/readonly";
    std::filesystem::create_directories(ro);
    ::chmod(ro.c_str(), 0555);
    {
        EXPECT_FALSE(ui.app().export_file(ro + "/a.c", ExportFormat::Snippet, 64, 64));
        EXPECT_NE(ui.app().status().find(ro), std::string::npos) << ui.app().status();
        EXPECT_FALSE(ui.app().save_session(ro + "/s.json"));
        EXPECT_NE(ui.app().status().find(ro + "/s.json"), std::string::npos) << ui.app().status();
        ui.app().save_png(ro + "/v.png", false);
        ui.frames(2);
        EXPECT_TRUE(ui.app().status_is_error());
        EXPECT_NE(ui.app().status().find(ro + "/v.png"), std::string::npos) << ui.app().status();
        EXPECT_TRUE(std::filesystem::is_empty(ro)) << "not even a temporary file is left";
        EXPECT_TRUE(ui.scene() == before);
    }
    ::chmod(ro.c_str(), 0755);
}

// ---- sessions ------------------------------------------------------------------------------

TEST(UiSession, SaveChangeOpenRestoresEverythingExactly) {
    const std::string dir = test_dir("session");
    UiHarness ui(1280, 800);
    ui.app().apply_preset("Jade");
    ui.drag(UiHarness::centre(ui.span("lights[0].position", 1).rect), 33, 0, 10, true);
    ui.app().key(ui::Key::S); // the spotlight page
    ui.app().set_tutor(Tutor::LightPosition);
    ui.frames(2);
    ui.drag(UiHarness::centre(ui.span("camera.eye", 0).rect), 51, 0);
    ui.app().key(ui::Key::S); // the light before gluLookAt
    ui.app().key(ui::Key::Light2);
    ui.app().key(ui::Key::LecturePanel);
    ui.app().set_lecture(true);
    ui.frames(3);
    const Session saved = ui.app().session();
    EXPECT_EQ(saved.selected_lights[1], 2);
    EXPECT_TRUE(saved.lecture_panel);
    EXPECT_EQ(saved.pages[0], "spotlight");
    EXPECT_EQ(saved.scenes[1].light_space, LightSpace::Eye);

    // The first Ctrl+S asks where.
    const std::string path = dir + "/lesson3.json";
    ui.app().key(ui::Key::SaveSession);
    answer_dialog(ui, path);
    ASSERT_TRUE(std::filesystem::exists(path)) << ui.app().status();
    EXPECT_TRUE(load_session_file(path) == saved);
    EXPECT_EQ(ui.app().session_path(), path);
    EXPECT_NE(ui.app().status().find(path), std::string::npos);

    // Change both tutors, the pages and lecture mode.
    ui.app().set_lecture(false);
    ui.app().key(ui::Key::ResetAll);
    ui.app().key(ui::Key::Light0);
    ui.app().key(ui::Key::LecturePanel);
    ui.app().set_tutor(Tutor::LightMaterial);
    ui.app().key(ui::Key::M);
    ui.app().apply_preset("Brass");
    ui.frames(2);
    const Scene changed_lm = ui.scene();
    ASSERT_FALSE(ui.app().session() == saved);

    ui.app().key(ui::Key::OpenFile);
    answer_dialog(ui, path);
    EXPECT_EQ(ui.app().dialog_name(), "") << ui.app().status();
    EXPECT_TRUE(ui.app().session() == saved) << ui.app().status();
    EXPECT_TRUE(ui.app().state(Tutor::LightMaterial).scene() == saved.scenes[0]);
    EXPECT_TRUE(ui.app().state(Tutor::LightPosition).scene() == saved.scenes[1]);
    EXPECT_EQ(ui.app().tutor(), Tutor::LightPosition);
    EXPECT_TRUE(ui.app().lecture());
    EXPECT_EQ(ui.app().state(Tutor::LightMaterial).page, ui::Page::Spotlight);
    EXPECT_EQ(ui.app().state(Tutor::LightPosition).light, 2);
    EXPECT_TRUE(ui.app().lecture_panel().panel_open);

    // Opening is one undo step per tutor.
    ui.app().set_tutor(Tutor::LightMaterial);
    ui.app().key(ui::Key::Undo);
    EXPECT_TRUE(ui.scene() == changed_lm);
    ui.app().key(ui::Key::Redo);
    EXPECT_TRUE(ui.scene() == saved.scenes[0]);

    // The next Ctrl+S writes the same file without asking.
    ui.app().apply_preset("Pearl");
    ui.app().key(ui::Key::SaveSession);
    ui.frames(2);
    EXPECT_EQ(ui.app().dialog_name(), "");
    EXPECT_EQ(load_session_file(path).scenes[0].front, *find_preset("Pearl"));
}

TEST(UiSession, BadFilesLeaveTheStateIntactAndSayWhichFileAndWhere) {
    const std::string dir = test_dir("bad-session");
    UiHarness ui(1280, 800);
    ui.app().apply_preset("Emerald");
    ui.frames();
    const Session before = ui.app().session();
    const size_t depth = ui.app().active().editor.undo_depth();

    auto expect_refused = [&](const std::string& path, const std::vector<std::string>& words) {
        SCOPED_TRACE(path);
        EXPECT_FALSE(ui.app().open_file(path));
        ui.frames(2);
        EXPECT_TRUE(ui.app().status_is_error());
        for (const std::string& w : words)
            EXPECT_NE(ui.app().status().find(w), std::string::npos) << ui.app().status();
        EXPECT_TRUE(ui.app().session() == before);
        EXPECT_EQ(ui.app().active().editor.undo_depth(), depth);
    };
    // Malformed JSON: the file and the line.
    std::string text = session_to_json(before);
    const size_t third = text.find('\n', text.find('\n', text.find('\n') + 1) + 1);
    text.insert(third, " ,,");
    write_text(dir + "/broken.json", text);
    expect_refused(dir + "/broken.json", {"broken.json:3:"});
    // A value out of range: the file, the line and the field.
    std::string range = session_to_json(before);
    const size_t at = range.find("\"shininess\": ");
    range.replace(at, range.find(',', at) - at, "\"shininess\": 500");
    write_text(dir + "/range.json", range);
    expect_refused(dir + "/range.json", {"range.json:", "material.back.shininess", "[0, 128]"});
    // A page the tutor does not have.
    std::string page = session_to_json(before);
    page.replace(page.find("\"page\": \"position\""), 18, "\"page\": \"teapots\"");
    write_text(dir + "/page.json", page);
    expect_refused(dir + "/page.json", {"page.json", "teapots", "lightposition"});
    // A state naming a model that does not load.
    write_text(dir + "/model.json",
               "{\"tutor\": \"lightmaterial\", \"model\": {\"name\": \"" + dir + "/none.obj\"}}");
    expect_refused(dir + "/model.json", {"model.json", "none.obj"});
    // No file at all; a directory.
    expect_refused(dir + "/missing.json", {"missing.json", "No such file"});
    expect_refused(dir, {dir, "directory"});
    // Through the dialog: the message is in it too, and it stays open.
    ui.app().key(ui::Key::OpenFile);
    answer_dialog(ui, dir + "/broken.json");
    EXPECT_EQ(ui.app().dialog_name(), "Open session or state");
    EXPECT_TRUE(ui.app().session() == before);
}

TEST(UiSession, AStateFileReplacesOnlyItsTutor) {
    const std::string dir = test_dir("state-file");
    UiHarness ui(1280, 800);
    ui.app().apply_preset("Copper");
    ui.frames();
    const Scene lm = ui.scene();
    Scene lp = default_scene(Tutor::LightPosition);
    lp.camera.eye = {3, 1, 2};
    lp.light_space = LightSpace::Eye;
    write_text(dir + "/lp.json", scene_to_json(lp));
    ASSERT_TRUE(ui.app().open_file(dir + "/lp.json")) << ui.app().status();
    ui.frames();
    EXPECT_EQ(ui.app().tutor(), Tutor::LightPosition);
    EXPECT_TRUE(ui.scene() == lp);
    EXPECT_TRUE(ui.app().state(Tutor::LightMaterial).scene() == lm);
    EXPECT_EQ(ui.app().state(Tutor::LightMaterial).editor.undo_depth(), 1u) << "the preset only";
    EXPECT_TRUE(ui.app().session_path().empty()) << "Ctrl+S still asks: a state file is not a session";
}

// ---- resets --------------------------------------------------------------------------------

TEST(UiReset, RResetsThePageShiftRResetsEverythingEachOneStep) {
    UiHarness ui(1280, 800);
    const Scene defaults = default_scene(Tutor::LightMaterial);
    ui.app().apply_preset("Chrome");
    ui.app().key(ui::Key::L);
    ui.frames(2);
    ui.drag(UiHarness::centre(ui.span("light_model.ambient", 0).rect), 40, 0);
    ui.app().key(ui::Key::M);
    ui.frames(2);
    ui.drag(UiHarness::centre(ui.app().layout().screen), 60, 0); // turns the model
    ui.drag(UiHarness::centre(ui.app().layout().world), 60, 0);  // orbits the world view
    const Scene edited = ui.scene();
    ASSERT_NE(edited.light_model.ambient, defaults.light_model.ambient);
    ASSERT_NE(edited.rotation, defaults.rotation);
    const size_t depth = ui.app().active().editor.undo_depth();

    // r on the material page: what the page shows (the light and the material), nothing else.
    ui.app().key(ui::Key::R);
    ui.frames();
    EXPECT_EQ(ui.scene().front, defaults.front);
    EXPECT_EQ(ui.scene().lights[0].position, defaults.lights[0].position);
    EXPECT_EQ(ui.scene().light_model.ambient, edited.light_model.ambient) << "another page's value";
    EXPECT_EQ(ui.scene().rotation, edited.rotation);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), depth + 1);
    ui.app().key(ui::Key::Undo);
    EXPECT_TRUE(ui.scene() == edited);
    ui.app().key(ui::Key::Redo);

    // Shift+R: everything, and the world view, as one step.
    ui.app().key(ui::Key::ResetAll);
    ui.frames();
    EXPECT_TRUE(ui.scene() == defaults);
    EXPECT_EQ(ui.app().active().world_camera.yaw, WorldCamera{}.yaw);
    ui.app().key(ui::Key::Undo);
    EXPECT_EQ(ui.scene().light_model.ambient, edited.light_model.ambient);
    EXPECT_EQ(ui.scene().front, defaults.front);

    // lightposition's page: the light, the camera and the order they are given in.
    ui.app().set_tutor(Tutor::LightPosition);
    ui.frames(2);
    const Scene lp = default_scene(Tutor::LightPosition);
    ui.drag(UiHarness::centre(ui.span("camera.eye", 0).rect), 40, 0);
    ui.app().key(ui::Key::S);
    ui.app().apply_preset("Ruby"); // not on this page
    ui.frames();
    ui.app().key(ui::Key::R);
    ui.frames();
    EXPECT_EQ(ui.scene().camera.eye, lp.camera.eye);
    EXPECT_EQ(ui.scene().light_space, lp.light_space);
    EXPECT_EQ(ui.scene().front, *find_preset("Ruby"));
}

// ---- PNGs ----------------------------------------------------------------------------------

TEST(UiPng, F12SavesTheScreenViewAtItsSizeShiftF12TheWindow) {
    const std::string dir = test_dir("png");
    InDirectory in(dir);
    UiHarness ui(1280, 800);
    ui.drag(UiHarness::centre(ui.app().layout().screen), 50, 20);
    ui.frames(70); // no highlight fading in the command window
    ui.app().key(ui::Key::SaveScreenPng);
    ui.frames(3);
    EXPECT_EQ(ui.app().dialog_name(), "Save screen view as PNG");
    ui.key(kEnterKey); // the default name
    const Image window = ui.pixels();
    ui.frames(2);
    const std::string first = dir + "/gltutor-screen-001.png";
    ASSERT_TRUE(std::filesystem::exists(first)) << ui.app().status();
    const Image shot = read_png(first);
    const ui::Rect r = ui.app().layout().screen;
    EXPECT_EQ(shot.width, static_cast<int>(std::lround(r.w)));
    EXPECT_EQ(shot.height, static_cast<int>(std::lround(r.h)));
    // The view's own pixels: those of the window there, except what ImGui draws on top.
    int differ = 0, label = 0;
    for (int y = 0; y < shot.height; ++y)
        for (int x = 0; x < shot.width; ++x) {
            const uint8_t* a = shot.at(x, y);
            const uint8_t* b = window.at(x + static_cast<int>(r.x), y + static_cast<int>(r.y));
            const bool d = a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
            // ImGui draws the label and the thin border over the view; the view itself is bare.
            const bool edge = x < 2 || y >= shot.height - 2 || x >= shot.width - 2;
            (y < 30 ? label : edge ? label : differ) += d;
            EXPECT_EQ(a[3], 255);
            if (a[3] != 255) return;
        }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(label, 0) << "the saved view has no label over it";
    EXPECT_NE(ui.app().status().find("gltutor-screen-001.png"), std::string::npos) << ui.app().status();
    // The next one does not overwrite it.
    ui.app().key(ui::Key::SaveScreenPng);
    ui.frames(3);
    ui.key(kEnterKey);
    ui.frames(2);
    EXPECT_TRUE(std::filesystem::exists(dir + "/gltutor-screen-002.png")) << ui.app().status();

    // The whole window, without the dialog that asked for it.
    ui.app().key(ui::Key::SaveWindowPng);
    ui.frames(3);
    EXPECT_EQ(ui.app().dialog_name(), "Save window as PNG");
    ui.key(kEnterKey);
    const Image drawn = ui.pixels(); // the frame it was read from
    ui.frames(2);
    const Image whole = read_png(dir + "/gltutor-window-001.png");
    ASSERT_EQ(whole.width, 1280);
    ASSERT_EQ(whole.height, 800);
    EXPECT_EQ(compare_images(whole, drawn, 3).max, 0);
    EXPECT_EQ(pixels_changed(whole, window, ui::Rect{r.x, r.y + 30, r.w, r.h - 30}), 0)
        << "no dialog over the view";
}

// The page shows the selected light (the lecture's 0..7 keys): r resets that light's numbers.
TEST(UiReset, RResetsTheSelectedLightsNumbers) {
    UiHarness ui(1280, 800);
    const Scene defaults = default_scene(Tutor::LightMaterial);
    ui.drag(UiHarness::centre(ui.span("lights[0].diffuse", 1).rect), -40, 0);
    ui.app().active().editor.set(*find_param("lights[1].enabled"), 0, 1);  // a disabled light has no code
    ui.app().key(ui::Key::Light1);
    ui.frames(2);
    ui.drag(UiHarness::centre(ui.span("lights[1].diffuse", 0).rect), 40, 0);
    ASSERT_NE(ui.scene().lights[1].diffuse, defaults.lights[1].diffuse);
    const Vec4 light0 = ui.scene().lights[0].diffuse;
    ASSERT_NE(light0, defaults.lights[0].diffuse);
    ui.app().key(ui::Key::R);
    ui.frames();
    EXPECT_EQ(ui.scene().lights[1].diffuse, defaults.lights[1].diffuse);
    // Its glEnable(GL_LIGHT1) is on the page too (the lecture's lines): back to off.
    EXPECT_EQ(ui.scene().lights[1].enabled, defaults.lights[1].enabled);
    EXPECT_EQ(ui.scene().lights[0].diffuse, light0) << "light 0 is not on the page now";
}
