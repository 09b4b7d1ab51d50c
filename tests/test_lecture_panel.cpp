// test_lecture_panel.cpp: the lecture's controls in the window (ImGui over OSMesa), driven as a
// lecturer drives them: pick a light and drag its numbers, switch lights on, flat shading,
// the wireframe overlay, Phong and the split with the shader window, the orbiting light and
// its undo, term isolation, GL_NORMALIZE with glScalef, and the pixel inspector checked
// against the pixel read back. Each check reads real pixels, the scene and the printed code.
// It also writes screenshots (build dir, lecture-shots/) to be looked at.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/render/offscreen.h"
#include "core/state/params.h"
#include "core/render/render.h"
#include "ui/lecture_panel.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

// The first lecture control used adds the lecture's lines to the pages, and the command window
// grows to fit them at their longest, once. Tests comparing pictures start from there.
void lecture_lines_on(UiHarness& ui) {
    ui.app().active().lecture_lines = true;
    ui.frames(3);
}

std::string code_of(UiHarness& ui) {
    return nlohmann::json::parse(ui.app().layout_json())["code"];
}
bool has(const std::string& text, const std::string& what) {
    return text.find(what) != std::string::npos;
}

ui::PanelContext ctx(UiHarness& ui) {
    return ui.app().panel_context();
}
// One of the panel's actions, with this frame's context.
template <class F> void act(UiHarness& ui, F f) {
    ui::PanelContext c = ctx(ui);
    f(ui.app().lecture_panel(), c);
}

// Replaces the active tutor's scene, as one step (a state file opened).
void set_scene(UiHarness& ui, const Scene& s) {
    ui.app().active().editor.replace(s, "test scene");
    ui.frames(2);
}

const ui::Rect& item(UiHarness& ui, const std::string& id) {
    const auto& items = ui.app().lecture_panel().items();
    const auto it = items.find(id);
    if (it == items.end()) throw std::runtime_error("the lecture panel drew no " + id);
    return it->second;
}

// Pixels of the screen view close to an RGB colour.
int count_near(const Image& img, const ui::Rect& r, int red, int green, int blue, int tol) {
    int n = 0;
    for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h); ++y)
        for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w); ++x) {
            const uint8_t* p = img.at(x, y);
            n += std::abs(p[0] - red) <= tol && std::abs(p[1] - green) <= tol && std::abs(p[2] - blue) <= tol;
        }
    return n;
}

void shot(UiHarness& ui, const std::string& name) {
    const std::string dir = std::string(GLTUTOR_BINARY_DIR) + "/lecture-shots";
    std::filesystem::create_directories(dir);
    write_png(dir + "/" + name + ".png", ui.pixels());
}

// A point of the model in the screen view, away from the edges: the model pixel nearest the
// view's centre along its middle row (the torus has a hole in the middle).
ImVec2 model_point(UiHarness& ui) {
    const Image img = ui.pixels();
    const ui::Rect r = ui.app().layout().screen;
    const int y = static_cast<int>(r.y + r.h / 2);
    const uint8_t* bg = img.at(static_cast<int>(r.x + 5), static_cast<int>(r.y + r.h - 5));
    for (int dx = 0; dx < r.w / 2 - 10; ++dx) {
        const int x = static_cast<int>(r.x + r.w / 2) + dx;
        // Well inside the surface: this pixel and its neighbours all differ from the clear colour.
        bool inside = true;
        for (int k = -4; k <= 4 && inside; ++k) {
            const uint8_t* p = img.at(x + k, y);
            inside = std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 12;
        }
        if (inside) return ImVec2(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
    }
    throw std::runtime_error("no model pixel on the middle row");
}

}  // namespace

TEST(LecturePanel, SelectingLight3ShowsAndEditsGlLight3) {
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::Light3);
    ui.frames(2);
    EXPECT_EQ(ui.app().active().light, 3);
    std::string code = code_of(ui);
    EXPECT_TRUE(has(code, "glDisable(GL_LIGHT3);")) << code;
    EXPECT_FALSE(has(code, "glLightfv(GL_LIGHT0")) << "the page shows the selected light only\n" << code;
    // Clicking glDisable switches it on (the word is a handle, as GL_TRUE is).
    ui.click(UiHarness::centre(ui.span("lights[3].enabled", 0).rect));
    ui.frames(2);
    EXPECT_TRUE(ui.scene().lights[3].enabled);
    code = code_of(ui);
    EXPECT_TRUE(has(code, "glEnable(GL_LIGHT3);")) << code;
    EXPECT_TRUE(has(code, "glLightfv(GL_LIGHT3, GL_DIFFUSE, light3_Kd);")) << code;
    EXPECT_TRUE(has(code, "glLightfv(GL_LIGHT3, GL_POSITION, light3_pos);")) << code;
    // Dragging its diffuse red edits lights[3], not lights[0].
    const Light l0 = ui.scene().lights[0];
    ui.drag(UiHarness::centre(ui.span("lights[3].diffuse", 0).rect), 60, 0);
    EXPECT_NEAR(ui.scene().lights[3].diffuse[0], 0.3f, 1e-4f);
    EXPECT_EQ(ui.scene().lights[0], l0);
    EXPECT_EQ(ui.span("lights[3].diffuse", 0).text, "0.30");
    // The spotlight page follows the selection too.
    ui.app().key(ui::Key::S);
    ui.frames(2);
    EXPECT_TRUE(has(code_of(ui), "glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, light3_spot_cutoff);")) << code_of(ui);
    // And 0 goes back.
    ui.app().key(ui::Key::Light0);
    ui.frames(2);
    EXPECT_TRUE(has(code_of(ui), "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, spot_cutoff);")) << code_of(ui);
}

TEST(LecturePanel, PanelLightButtonsSelectAndTheirBoxesEnable) {
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::LecturePanel);
    ui.frames(3);
    ASSERT_TRUE(ui.app().lecture_panel().panel_open);
    ui.click(UiHarness::centre(item(ui, "light 5")));
    ui.frames(2);
    EXPECT_EQ(ui.app().active().light, 5);
    EXPECT_FALSE(ui.scene().lights[5].enabled);
    ui.click(UiHarness::centre(item(ui, "enable 5")));
    ui.frames(2);
    EXPECT_TRUE(ui.scene().lights[5].enabled);
    EXPECT_TRUE(has(code_of(ui), "glEnable(GL_LIGHT5);"));
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 1u);
    // The menu bar's light strip selects as well.
    ui.click(UiHarness::centre(item(ui, "tab 2")));
    ui.frames(2);
    EXPECT_EQ(ui.app().active().light, 2);
}

TEST(LecturePanel, EnablingLight1ChangesTheScreenView) {
    UiHarness ui(1280, 800);
    lecture_lines_on(ui);
    act(ui,
        [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.apply_scene_preset(c, "two-lights-teapot"); });
    ui.frames(2);
    EXPECT_EQ(ui.scene().model.name, "teapot");
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_light_enabled(c, 1, false); });
    ui.frames(2);
    const Image one = ui.pixels();
    EXPECT_FALSE(has(code_of(ui), "GL_LIGHT1"));
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_light_enabled(c, 1, true); });
    ui.frames(2);
    const Image two = ui.pixels();
    EXPECT_GT(pixels_changed(one, two, ui.app().layout().screen), 300) << "light 1, from below";
    ui.app().key(ui::Key::Light1);
    ui.frames(2);
    EXPECT_TRUE(has(code_of(ui), "glLightfv(GL_LIGHT1, GL_SPECULAR, light1_Ks);")) << code_of(ui);
    EXPECT_TRUE(has(code_of(ui), "GLfloat light1_Ks[]  = { 0.00 , 0.50 , 1.00 , 1.00 };")) << code_of(ui);
    // The world view marks every enabled light, in its diffuse colour.
    EXPECT_GT(pixels_changed(one, two, ui.app().layout().world), 20);
}

TEST(LecturePanel, FlatShadingChangesPixelsAndCode) {
    UiHarness ui(1280, 800);
    lecture_lines_on(ui);
    const ui::Layout layout = ui.app().layout();
    const Image smooth = ui.pixels();
    ui.app().key(ui::Key::Flat);
    ui.frames(2);
    EXPECT_EQ(ui.scene().shade_model, ShadeModel::Flat);
    EXPECT_TRUE(has(code_of(ui), "glShadeModel(GL_FLAT);")) << code_of(ui);
    EXPECT_GT(pixels_changed(smooth, ui.pixels(), ui.app().layout().screen), 2000);
    ui.app().key(ui::Key::Flat);
    ui.frames(2);
    EXPECT_TRUE(has(code_of(ui), "glShadeModel(GL_SMOOTH);")) << "the line stays, with the new value";
    EXPECT_EQ(ui.app().layout().screen, layout.screen) << "toggling does not move the views";
    ui.app().key(ui::Key::Undo);
    ui.frames(2);
    EXPECT_EQ(ui.scene().shade_model, ShadeModel::Flat);
}

TEST(LecturePanel, WireframeAndOverlayDrawLines) {
    UiHarness ui(1280, 800);
    lecture_lines_on(ui);
    const ui::Rect sv = ui.app().layout().screen;
    const Image fill = ui.pixels();
    const int grey_fill = count_near(fill, sv, 230, 230, 230, 3);
    ui.app().key(ui::Key::Wireframe);  // fill -> line
    ui.frames(2);
    EXPECT_EQ(ui.scene().polygon_mode, PolygonMode::Line);
    EXPECT_TRUE(has(code_of(ui), "glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);")) << code_of(ui);
    ui.app().key(ui::Key::Wireframe);  // line -> fill + line
    ui.frames(2);
    EXPECT_EQ(ui.scene().polygon_mode, PolygonMode::FillAndLine);
    const std::string code = code_of(ui);
    EXPECT_TRUE(has(code, "glEnable(GL_POLYGON_OFFSET_FILL);")) << code;
    EXPECT_TRUE(has(code, "glPolygonOffset(1.0, 1.0);")) << code;
    const Image overlay = ui.pixels();
    // The overlay's lines are glColor3f(0.9, 0.9, 0.9): many such pixels now, few before.
    const int grey_overlay = count_near(overlay, sv, 230, 230, 230, 3);
    EXPECT_GT(grey_overlay, grey_fill + 2000) << grey_fill << " -> " << grey_overlay;
    shot(ui, "overlay");
    ui.app().key(ui::Key::Wireframe);
    ui.frames(2);
    EXPECT_EQ(ui.scene().polygon_mode, PolygonMode::Fill);
}

TEST(LecturePanel, PhongAndSplitChangePixelsAndTheShaderWindowShowsTheSource) {
    UiHarness ui(1280, 800);
    lecture_lines_on(ui);
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) {
        lp.set_tessellation(c, 8);
    });  // coarse: Gouraud misses the highlight
    ui.frames(2);
    const Image gouraud = ui.pixels();
    ui.app().key(ui::Key::Shading);
    ui.frames(2);
    EXPECT_EQ(ui.scene().shading, Shading::Phong);
    EXPECT_TRUE(has(code_of(ui), "glUseProgram(phong_program);")) << code_of(ui);
    const Image phong = ui.pixels();
    const ui::Rect sv = ui.app().layout().screen;
    EXPECT_GT(pixels_changed(gouraud, phong, sv), 1000);
    ui.app().key(ui::Key::Shading);
    ui.frames(2);
    EXPECT_EQ(ui.scene().shading, Shading::Split);
    EXPECT_TRUE(has(code_of(ui), "glUseProgram(phong_program);")) << code_of(ui);
    const Image split = ui.pixels();
    // Left half as Gouraud drew it, right half as Phong did (the view's label at the top, the
    // halves' names at the bottom and the seam aside).
    const float half = std::floor(sv.w / 2), strip = 30;
    const ui::Rect left{sv.x, sv.y + strip, half - 1, sv.h - 2 * strip};
    const ui::Rect right{sv.x + half + 2, sv.y + strip, sv.w - half - 2, sv.h - 2 * strip};
    EXPECT_EQ(pixels_changed(gouraud, split, left), 0);
    EXPECT_EQ(pixels_changed(phong, split, right), 0);
    EXPECT_GT(pixels_changed(phong, split, ui::Rect{sv.x, sv.y + sv.h - strip, sv.w, strip}), 100)
        << "the halves are named";
    // The shader window: the GLSL source in use, read from the renderer.
    ui.app().key(ui::Key::Shader);
    ui.frames(3);
    EXPECT_TRUE(ui.app().lecture_panel().shader_open);
    const std::string& src = ui.app().lecture_panel().shader_text();
    EXPECT_TRUE(has(src, "gl_LightSource")) << src;
    EXPECT_EQ(src, ctx(ui).renderer.phong_fragment_source());
    EXPECT_GT(ui.app().lecture_panel().shader_rect().w, 200);
    EXPECT_GT(pixels_changed(split, ui.pixels(), ui.app().lecture_panel().shader_rect()), 1000);
    shot(ui, "split_shader");
}

TEST(LecturePanel, ABrokenShaderFallsBackAndSaysSo) {
    UiHarness ui(1280, 800);
    lecture_lines_on(ui);
    const Image fixed = ui.pixels();
    ui::PanelContext c = ctx(ui);
    c.renderer.set_phong_sources(c.renderer.phong_vertex_source(),
                                 "#version 120\nvoid main() { gl_FragColor = oops; }\n");
    ui.app().key(ui::Key::Shading);
    ui.frames(3);
    EXPECT_NE(ui.app().status().find("did not compile"), std::string::npos) << ui.app().status();
    EXPECT_EQ(pixels_changed(fixed, ui.pixels(), ui.app().layout().screen), 0)
        << "fixed function drawn instead";
    ui.app().key(ui::Key::Shader);
    ui.frames(2);
    // The shader window opens on the compiler's messages.
    EXPECT_GT(ui.app().lecture_panel().shader_rect().w, 0);
    const std::string& log = ui.app().lecture_panel().shader_text();
    EXPECT_TRUE(has(log, "fragment shader")) << log;
    EXPECT_EQ(log, ctx(ui).renderer.phong_log());
}

TEST(LecturePanel, OrbitMovesTheLightRedrawsOnlyWhileRunningAndIsOneUndoStep) {
    UiHarness ui(1280, 800);
    lecture_lines_on(ui);
    ui.frames(70);  // the command window's change highlight has faded
    EXPECT_FALSE(ui.app().wants_more_frames());
    const Vec4 start = ui.scene().lights[0].position;
    const Image before = ui.pixels();
    ui.app().key(ui::Key::Animate);
    ASSERT_TRUE(ui.app().lecture_panel().animating());
    std::vector<float> xs;
    for (int i = 0; i < 6; ++i) {
        ui.frames(10);
        EXPECT_TRUE(ui.app().wants_more_frames()) << "frames keep coming while it orbits";
        xs.push_back(ui.scene().lights[0].position[0]);
    }
    const Vec4 moved = ui.scene().lights[0].position;
    // 60 frames of 1/60 s at 45 degrees a second: 45 degrees about y, height and radius kept.
    const float a0 = std::atan2(start[0], start[2]), a1 = std::atan2(moved[0], moved[2]);
    EXPECT_NEAR(std::abs(a1 - a0), 3.14159265f / 4, 0.03f);
    EXPECT_FLOAT_EQ(moved[1], start[1]);
    EXPECT_NEAR(std::hypot(moved[0], moved[2]), std::hypot(start[0], start[2]), 1e-3f);
    EXPECT_NE(xs.front(), xs.back());
    EXPECT_GT(pixels_changed(before, ui.pixels(), ui.app().layout().screen), 1000);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 0u) << "the running orbit is one open step";
    ui.app().key(ui::Key::Animate);
    EXPECT_FALSE(ui.app().lecture_panel().animating());
    ui.frames(70);  // the changed numbers' highlight fades for a second
    EXPECT_FALSE(ui.app().wants_more_frames()) << "idle again once stopped";
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 1u);
    EXPECT_EQ(ui.app().active().editor.undo_label(), "orbit light 0");
    // Ctrl+Z puts the light back where the orbit started.
    ui.app().key(ui::Key::Undo);
    ui.frames(2);
    EXPECT_EQ(ui.scene().lights[0].position, start);
    // Ctrl+Z while it runs stops it and takes the run back as well.
    ui.app().key(ui::Key::Animate);
    ui.frames(20);
    ui.app().key(ui::Key::Undo);
    EXPECT_FALSE(ui.app().lecture_panel().animating());
    ui.frames(70);
    EXPECT_EQ(ui.scene().lights[0].position, start);
    EXPECT_FALSE(ui.app().wants_more_frames());
    // A key pressed during the orbit is its own step, between the orbit's.
    ui.app().key(ui::Key::Animate);
    ui.frames(10);
    ui.app().key(ui::Key::Flat);
    ui.frames(10);
    ui.app().key(ui::Key::Animate);
    ui.frames(2);
    ui.app().key(ui::Key::Undo);  // the second part of the orbit
    EXPECT_EQ(ui.scene().shade_model, ShadeModel::Flat);
    ui.app().key(ui::Key::Undo);  // f
    EXPECT_EQ(ui.scene().shade_model, ShadeModel::Smooth);
    EXPECT_NE(ui.scene().lights[0].position, start);
    ui.app().key(ui::Key::Undo);  // the first part
    EXPECT_EQ(ui.scene().lights[0].position, start);
}

TEST(LecturePanel, TermIsolationShowsOnlyTheSpecularHighlight) {
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::LecturePanel);
    ui.app().lecture_panel().show_tab(2);
    ui.frames(3);
    const ui::Rect sv = ui.app().layout().screen;
    const int black_before = count_near(ui.pixels(), sv, 0, 0, 0, 6);
    // Right-click on a term's box: that term alone (one step); then the boxes show it.
    ui.click(UiHarness::centre(item(ui, "terms.specular")), 1);
    ui.frames(2);
    const Scene& s = ui.scene();
    EXPECT_TRUE(s.terms.specular);
    EXPECT_FALSE(s.terms.emission || s.terms.ambient || s.terms.diffuse);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 1u);
    const std::string code = code_of(ui);
    EXPECT_TRUE(has(code, "GLfloat material_Kd[] = { 0.00 , 0.00 , 0.00")) << code;
    const Image img = ui.pixels();
    shot(ui, "only_specular");
    // Away from the highlight the model is black now; the highlight stays bright.
    const int black = count_near(img, sv, 0, 0, 0, 6);
    EXPECT_GT(black, black_before + 5000) << black_before << " -> " << black;
    int bright = 0;
    for (int y = static_cast<int>(sv.y); y < sv.y + sv.h; ++y)
        for (int x = static_cast<int>(sv.x); x < sv.x + sv.w; ++x) bright += img.at(x, y)[2] > 120;
    EXPECT_GT(bright, 30) << "the highlight";
    // A left click on the diffuse box brings diffuse back.
    ui.click(UiHarness::centre(item(ui, "terms.diffuse")));
    ui.frames(2);
    EXPECT_TRUE(ui.scene().terms.diffuse);
}

TEST(LecturePanel, NormalizeAndScaleAsTheHeadlessTestExpects) {
    UiHarness ui(640, 480);
    lecture_lines_on(ui);
    Scene s = ui.scene();
    s.model = {"sphere", 16};
    s.lights[0].position = {0, 0, 1, 0};
    s.front.diffuse = {0.6f, 0.3f, 0.2f, 1};
    s.front.specular = {0, 0, 0, 1};
    s.light_model.ambient = {0, 0, 0, 1};
    set_scene(ui, s);
    const ui::Rect sv = ui.app().layout().screen;
    const int cx = static_cast<int>(sv.x + sv.w / 2), cy = static_cast<int>(sv.y + sv.h / 2);
    const uint8_t base = ui.pixels().at(cx, cy)[0];
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_uniform_scale(c, 0.5f); });
    ui.frames(2);
    EXPECT_TRUE(has(code_of(ui), "glScalef(0.50, 0.50, 0.50);")) << code_of(ui);
    const uint8_t shrunk = ui.pixels().at(cx, cy)[0];
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_normalize(c, true); });
    ui.frames(2);
    EXPECT_TRUE(has(code_of(ui), "glEnable(GL_NORMALIZE);")) << code_of(ui);
    const uint8_t fixed = ui.pixels().at(cx, cy)[0];
    EXPECT_GT(shrunk, base + 50) << "glScalef(0.5) doubles GL's normals, and the diffuse term";
    EXPECT_NEAR(fixed, base, 1);
    // The scale is clamped by the table.
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_uniform_scale(c, 50); });
    EXPECT_EQ(ui.scene().model_scale, (Vec3{4, 4, 4}));
}

// The three light motions, on lightposition's page (the viewing transform in the order it runs).
TEST(LecturePanel, LightMotionShowsItsCode) {
    ui::AppOptions ao;
    ao.tutor = Tutor::LightPosition;
    UiHarness ui(1280, 800, ao);
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_light_space(c, LightSpace::Object); });
    ui.frames(2);
    std::string code = code_of(ui);
    const size_t push = code.find("glPushMatrix();"),
                 pos = code.find("glLightfv(GL_LIGHT0, GL_POSITION, light_pos);");
    ASSERT_NE(push, std::string::npos) << code;
    EXPECT_LT(push, pos);
    EXPECT_LT(pos, code.find("glPopMatrix();"));
    ui.app().key(ui::Key::LecturePanel);
    ui.frames(3);
    shot(ui, "lightposition_object");
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.lamp_at_eye(c); });
    ui.frames(2);
    EXPECT_EQ(ui.scene().light_space, LightSpace::Eye);
    EXPECT_EQ(ui.scene().lights[0].position, (Vec4{0, 0, 0, 1}));
    code = code_of(ui);
    EXPECT_LT(code.find("glLightfv(GL_LIGHT0, GL_POSITION, light_pos);"), code.find("gluLookAt(")) << code;
    EXPECT_EQ(code.find("glPushMatrix();"), std::string::npos);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 2u);
    // Tessellation is clamped by the table as well.
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_tessellation(c, 1000); });
    EXPECT_EQ(ui.scene().model.tessellation, 64);
}

TEST(LecturePanel, ClickingTheModelInspectsItsPixel) {
    UiHarness ui(1280, 800);
    // A drag turns the model and inspects nothing.
    ui.drag(UiHarness::centre(ui.app().layout().screen), 40, 0);
    EXPECT_FALSE(ui.app().inspector().open());
    for (Shading sh : {Shading::Phong, Shading::FixedFunction}) {
        act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_shading(c, sh); });
        ui.app().inspector().close();  // its marker is not the model
        ui.frames(2);
        const ImVec2 at = model_point(ui);
        ui.frames(20);  // not a double-click
        ui.click(at);
        ui.frames(2);
        ASSERT_TRUE(ui.app().inspector().open());
        const auto& rd = ui.app().inspector().reading();
        ASSERT_TRUE(rd && rd->hit);
        // The pixel read back is the window's pixel under the click.
        const Image img = ui.pixels();
        const ui::Rect sv = ui.app().layout().screen;
        EXPECT_EQ(rd->pixel_x, static_cast<int>(at.x - sv.x));
        EXPECT_EQ(rd->pixel_y, static_cast<int>(at.y - sv.y));
        int worst_sum = 0, worst_expected = 0;
        for (int k = 0; k < 3; ++k) {
            const int screen = rd->screen[k];
            worst_sum = std::max(
                worst_sum,
                std::abs(static_cast<int>(std::lround(std::clamp(rd->sum[k], 0.0f, 1.0f) * 255)) - screen));
            worst_expected = std::max(
                worst_expected, std::abs(static_cast<int>(std::lround(rd->at.expected[k] * 255)) - screen));
        }
        std::cout << "[inspector panel] " << (sh == Shading::Phong ? "phong" : "gouraud") << " |sum - pixel| "
                  << worst_sum << "/255, |pipeline - pixel| " << worst_expected << "/255\n";
        if (sh == Shading::Phong) {
            EXPECT_LE(worst_sum, 2) << "per pixel, the sum is the pixel";
        }
        EXPECT_LE(worst_expected, 2);
        // The panel is open beside the views, and the point is marked.
        const ui::Rect pr = ui.app().inspector().panel_rect();
        EXPECT_GT(pr.w, 150);
        const auto mk = ui.app().inspector().marker(sv);
        ASSERT_TRUE(mk);
        int white = 0;
        for (int y = -8; y <= 8; ++y)
            for (int x = -14; x <= 14; ++x) {
                const uint8_t* p = img.at(static_cast<int>((*mk)[0]) + x, static_cast<int>((*mk)[1]) + y);
                white += p[0] > 245 && p[1] > 245 && p[2] > 245;
            }
        EXPECT_GT(white, 20) << "the marker";
    }
    shot(ui, "inspector");
    // Inspector mode: a drag inspects along its way and does not turn the model.
    const Vec3 rot = ui.scene().rotation;
    ui.app().key(ui::Key::Inspector);
    EXPECT_TRUE(ui.app().inspector().mode);
    const ImVec2 from = model_point(ui);
    ui.drag(from, 0, 6, 3);
    EXPECT_EQ(ui.scene().rotation, rot);
    EXPECT_EQ(ui.app().inspector().reading()->pixel_y,
              static_cast<int>(from.y + 6 - ui.app().layout().screen.y));
}

TEST(LecturePanel, ScreenshotsOfThePanelsAndLectureMode) {
    for (bool lecture : {false, true}) {
        ui::AppOptions ao;
        ao.lecture = lecture;
        const int w = lecture ? 1920 : 1280, h = lecture ? 1080 : 800;
        UiHarness ui(w, h, ao);
        act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) {
            lp.apply_scene_preset(c, "two-lights-teapot");
        });
        ui.app().key(ui::Key::LecturePanel);
        ui.frames(3);
        const std::string suffix = lecture ? "_lecture" : "";
        shot(ui, "panel" + suffix);
        // Every panel stays inside the window and the panel inside the world view.
        const ui::Rect pr = ui.app().lecture_panel().panel_rect(), wv = ui.app().layout().world;
        EXPECT_GE(pr.x, wv.x);
        EXPECT_LE(pr.x + pr.w, wv.x + wv.w + 1);
        EXPECT_LE(pr.y + pr.h, wv.y + wv.h + 1);
        ui.app().key(ui::Key::Shading);
        ui.app().key(ui::Key::Shading);  // split
        ui.app().key(ui::Key::Shader);
        ui.frames(3);
        shot(ui, "split" + suffix);
        ui.app().key(ui::Key::Shader);
        ui.frames(20);
        ui.click(model_point(ui));
        ui.frames(3);
        EXPECT_TRUE(ui.app().inspector().open());
        shot(ui, "inspector" + suffix);
        const ui::Rect ir = ui.app().inspector().panel_rect();
        EXPECT_LE(ir.x + ir.w, w);
        EXPECT_LE(ir.y + ir.h, h);
    }
}

// The render core marks every enabled light in the world view, in its diffuse colour.
TEST(LecturePanel, WorldViewMarksEachLightInItsColour) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.lights[1].enabled = true;
    s.lights[1].position = {2, 1, -1, 1};
    s.lights[1].diffuse = {0.1f, 0.2f, 1.0f, 1};
    OffscreenContext ctx(320, 240);
    Renderer r;
    WorldCamera cam;
    r.draw_world_view(s, {0, 0, 320, 240}, cam);
    const Image img = ctx.read_pixels();
    r.clear_cache();
    const glm::mat4 pv = cam.projection(320.0f / 240) * cam.view();
    const glm::vec4 p = pv * glm::vec4(2, 1, -1, 1);
    const int x = static_cast<int>((p.x / p.w * 0.5f + 0.5f) * 320),
              y = static_cast<int>((0.5f - p.y / p.w * 0.5f) * 240);
    const uint8_t* px = img.at(x, y);
    EXPECT_GT(px[2], 200) << "blue marker at " << x << "," << y;
    EXPECT_LT(px[0], 80);
}

// Screenshots of each tab of the panel, the split view and the numbered light markers, on the
// default torus with a second, blue light (lecture-shots/tab_*.png, torus_split.png).
TEST(LecturePanel, ScreenshotsOfEachTabAndTheSplitTorus) {
    UiHarness ui(1280, 800);
    Scene s = ui.scene();
    s.lights[1].enabled = true;
    s.lights[1].position = {2, -1, 1.5f, 1};
    s.lights[1].diffuse = {0.2f, 0.4f, 1, 1};
    s.lights[1].specular = {0.5f, 0.7f, 1, 1};
    s.front.specular = {0.8f, 0.8f, 0.8f, 1};
    s.front.shininess = 40;
    set_scene(ui, s);
    ui.app().key(ui::Key::LecturePanel);
    ui.app().key(ui::Key::Light1);
    for (int tab = 0; tab < 3; ++tab) {
        ui.app().lecture_panel().show_tab(tab);
        ui.frames(3);
        EXPECT_EQ(ui.app().lecture_panel().tab(), tab);
        shot(ui, "tab_" + std::to_string(tab));
    }
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_tessellation(c, 10); });
    act(ui, [&](ui::LecturePanel& lp, ui::PanelContext& c) { lp.set_shading(c, Shading::Split); });
    ui.frames(3);
    shot(ui, "torus_split");
}

// The Lecture and Lights menus open from the menu bar, and their items act (a screenshot of
// each to look at).
TEST(LecturePanel, MenusOpenAndTheirItemsAct) {
    UiHarness ui(1280, 800);
    ui.click(UiHarness::centre(item(ui, "menu Lecture")));
    ui.frames(3);
    shot(ui, "menu_lecture");
    // The Lecture menu's items are the table of actions' rows (ui/shell/actions.h), drawn by the bar.
    const auto& drawn = ui.app().menu_bar().items();
    const auto flat = std::find_if(drawn.begin(), drawn.end(), [](const ui::MenuItemDrawn& d) {
        return d.menu == "Lecture" && d.action == ui::Key::Flat;
    });
    ASSERT_NE(flat, drawn.end()) << "the Lecture menu drew no flat shading item";
    EXPECT_EQ(flat->shortcut, "f");
    ui.click(UiHarness::centre(flat->rect));
    ui.frames(3);
    EXPECT_EQ(ui.scene().shade_model, ShadeModel::Flat);
    EXPECT_TRUE(has(code_of(ui), "glShadeModel(GL_FLAT);"));
    ui.click(UiHarness::centre(item(ui, "menu Lights")));
    ui.frames(3);
    shot(ui, "menu_lights");
}
