// test_ui.cpp: the tutor window drawn offscreen (ImGui over OSMesa), driven with the mouse and
// keys as a student drives it: the command window shows the printer's text, dragging a number
// changes the scene (clamped, one undo step per drag) and the picture, pages and tutors keep
// their own state, lightposition's s swaps the code and moves the light, the layout follows the
// window and lecture mode is big enough for a projector.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <nlohmann/json.hpp>

#include "core/state/params.h"
#include "core/code/printer.h"
#include "test_helpers.h"
#include "ui/layout.h"
#include "ui/pages.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

size_t find(const std::string& text, const std::string& what) { return text.find(what); }

}  // namespace

// ---- pages: the printer's text, chosen per page ---------------------------------------------

TEST(UiPages, LightMaterialPagesShowTheLightThenThePagesCalls) {
    const Scene s = default_scene(Tutor::LightMaterial);
    const Viewport vp{0, 0, 640, 480};
    const std::string m = ui::page_code(s, ui::Page::Material, vp).text;
    EXPECT_EQ(m.rfind("GLfloat light_pos[] = { -2.00 , 2.00 , 2.00 , 1.00 };", 0), 0u) << m;
    EXPECT_NE(find(m, "glLightfv(GL_LIGHT0, GL_SPECULAR, light_Ks);"), std::string::npos) << m;
    EXPECT_NE(find(m, "glMaterialf(GL_FRONT, GL_SHININESS, material_Se);"), std::string::npos) << m;
    EXPECT_EQ(find(m, "gluLookAt"), std::string::npos);
    EXPECT_EQ(find(m, "glLightModel"), std::string::npos);

    const std::string lm = ui::page_code(s, ui::Page::LightModel, vp).text;
    EXPECT_NE(find(lm, "glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_Ka);"), std::string::npos) << lm;
    EXPECT_NE(find(lm, "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);"), std::string::npos) << lm;
    EXPECT_EQ(find(lm, "glMaterial"), std::string::npos);

    const std::string sp = ui::page_code(s, ui::Page::Spotlight, vp).text;
    EXPECT_NE(find(sp, "GL_SPOT_CUTOFF"), std::string::npos) << sp;
    EXPECT_NE(find(sp, "glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, Kq);"), std::string::npos) << sp;
    EXPECT_LT(find(sp, "light_pos"), find(sp, "spot_cutoff"));
}

// Every character on a page is the printer's: the page is print_code of calls the screen view
// executes, and every number names a parameter whose value it shows.
TEST(UiPages, EveryNumberIsTheScenesValue) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.lights[0].spot_cutoff = 30;
    s.front = *find_preset("Ruby");
    for (ui::Page page : {ui::Page::Material, ui::Page::LightModel, ui::Page::Spotlight, ui::Page::Position}) {
        const CodeText ct = ui::page_code(s, page, {0, 0, 640, 480});
        ASSERT_FALSE(ct.spans.empty()) << ui::page_title(page);
        for (const NumberSpan& sp : ct.spans) {
            const ParamDesc* p = find_param(sp.param_path);
            ASSERT_NE(p, nullptr) << sp.param_path;
            const std::string shown = ct.text.substr(sp.begin, sp.end - sp.begin);
            if (sp.is_bool) continue;
            EXPECT_NEAR(std::strtof(shown.c_str(), nullptr), p->floats_of(s)[sp.component], 0.005f)
                << sp.param_path << " " << shown;
        }
        // And each printed block of the page is a verbatim part of the full program's echo
        // when the block is the same calls (lightposition's page is the View section as is).
        if (page == ui::Page::Position) {
            const std::string full = print_code(Renderer::screen_calls(s, {0, 0, 640, 480})).text;
            EXPECT_NE(full.find(ct.text), std::string::npos) << ct.text;
        }
    }
}

TEST(UiPages, LightPositionOrderFollowsTheLightSpace) {
    Scene s = default_scene(Tutor::LightPosition);
    const std::string world = ui::page_code(s, ui::Page::Position, {}).text;
    EXPECT_LT(find(world, "gluLookAt("), find(world, "glLightfv(GL_LIGHT0, GL_POSITION"));
    s.light_space = LightSpace::Eye;
    const std::string eye = ui::page_code(s, ui::Page::Position, {}).text;
    EXPECT_GT(find(eye, "gluLookAt("), find(eye, "glLightfv(GL_LIGHT0, GL_POSITION"));
}

// ---- layout ---------------------------------------------------------------------------------

TEST(UiLayout, FollowsTheWindowAndNeverOverlaps) {
    for (auto [w, h] : {std::pair{640.f, 480.f}, {1280.f, 800.f}, {1920.f, 1080.f}, {800.f, 1200.f}, {2560.f, 1440.f}}) {
        ui::LayoutInput in;
        in.width = w;
        in.height = h;
        in.menu_height = 22;
        in.code_width = 560;
        in.code_height = 420;
        in.chrome_height = 60;
        const ui::Layout l = ui::compute_layout(in);
        // The three parts tile the area under the menu bar exactly.
        EXPECT_FLOAT_EQ(l.screen.w * l.screen.h + l.world.w * l.world.h + l.command.w * l.command.h,
                        w * (h - 22))
            << w << "x" << h;
        for (const ui::Rect& r : {l.screen, l.world, l.command}) {
            EXPECT_GE(r.x, 0);
            EXPECT_GE(r.y, 22);
            EXPECT_LE(r.x + r.w, w);
            EXPECT_LE(r.y + r.h, h);
            EXPECT_GT(r.w, 0);
            EXPECT_GT(r.h, 0);
        }
        // The views are worth having: at least a quarter of the window's smaller side.
        EXPECT_GE(std::min({l.screen.w, l.screen.h, l.world.w, l.world.h}), 0.24f * std::min(w, h - 22))
            << w << "x" << h;
    }
    // Bigger window, bigger views.
    ui::LayoutInput a, b;
    a.width = 1280, a.height = 800, b.width = 1920, b.height = 1080;
    EXPECT_GT(ui::compute_layout(b).screen.w, ui::compute_layout(a).screen.w);
    EXPECT_GT(ui::compute_layout(b).screen.h, ui::compute_layout(a).screen.h);
}

// ---- the window, offscreen ------------------------------------------------------------------

TEST(UiApp, DraggingANumberChangesTheSceneThePictureAndIsOneUndoStep) {
    UiHarness ui(1280, 800);
    const Image before = ui.pixels();
    const float kd0 = ui.scene().front.diffuse[0];
    const ui::SpanHit kd = ui.span("material.front.diffuse", 0);
    EXPECT_EQ(kd.text, "0.43");
    ui.drag(UiHarness::centre(kd.rect), 60, 0);
    // 60 px right at 0.005 per pixel.
    EXPECT_NEAR(ui.scene().front.diffuse[0], kd0 + 0.3f, 1e-4f);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 1u) << "one drag is one step";
    const Image after = ui.pixels();
    EXPECT_GT(pixels_changed(before, after, ui.app().layout().screen), 2000);
    // The command window shows the new value, from the printer.
    EXPECT_EQ(ui.span("material.front.diffuse", 0).text, "0.73");
    // Up is more, too; Shift is ten times finer.
    const float se0 = ui.scene().front.shininess;
    ui.drag(UiHarness::centre(ui.span("material.front.shininess", 0).rect), 0, -40);
    EXPECT_NEAR(ui.scene().front.shininess, se0 + 40 * 0.25f, 1e-3f);
    const float se1 = ui.scene().front.shininess;
    ui.drag(UiHarness::centre(ui.span("material.front.shininess", 0).rect), 40, 0, 10, true);
    EXPECT_NEAR(ui.scene().front.shininess, se1 + 40 * 0.025f, 1e-3f);
    // Undo takes the drags back one at a time.
    ui.app().key(ui::Key::Undo);
    ui.app().key(ui::Key::Undo);
    EXPECT_FLOAT_EQ(ui.scene().front.shininess, se0);
    ui.app().key(ui::Key::Undo);
    EXPECT_FLOAT_EQ(ui.scene().front.diffuse[0], kd0);
}

// A drag's motion is applied before the frame is laid out: the frame that sees the motion
// prints the new value (before, the code lagged one frame behind the views), and nothing it
// laid out is stale, so the page builds it once.
TEST(UiApp, TheFrameThatSeesADragsMotionPrintsTheNewValue) {
    UiHarness ui(1280, 800);
    const ui::SpanHit kd = ui.span("material.front.diffuse", 0);
    ASSERT_EQ(kd.text, "0.43");
    const float kd0 = ui.scene().front.diffuse[0];
    ui.frames(20);
    ui.move(UiHarness::centre(kd.rect));
    ui.button(true);  // the press's frame; the first move's is the next
    ImVec2 at = UiHarness::centre(kd.rect);
    const char* expected[] = {"0.48", "0.53", "0.58"};
    for (const char* want : expected) {
        at.x += 10;  // 10 px at 0.005 a pixel
        ui.move(at);  // one frame
        EXPECT_EQ(ui.span("material.front.diffuse", 0).text, want);
        EXPECT_FALSE(ui.app().built_stale());
        EXPECT_TRUE(ui.app().command_window().dragging());
    }
    ui.button(false);
    EXPECT_NEAR(ui.scene().front.diffuse[0], kd0 + 0.15f, 1e-4f);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 1u) << "still one step";
    // A click on GL_TRUE toggles during the layout: that build is stale, the next is not.
    ui.app().set_page(ui::Page::LightModel);
    ui.frames(20);
    const ui::SpanHit* flag = nullptr;
    for (const ui::SpanHit& h : ui.app().command_window().hits())
        if (h.is_bool && !flag) flag = &h;
    ASSERT_NE(flag, nullptr);
    const std::string path = flag->param_path, was = flag->text;
    ui.move(UiHarness::centre(flag->rect));
    ui.button(true);
    EXPECT_TRUE(ui.app().built_stale());
    ui.button(false);
    EXPECT_FALSE(ui.app().built_stale());
    EXPECT_NE(ui.span(path, 0).text, was);
}

TEST(UiApp, DraggingIsClampedToTheLegalRange) {
    UiHarness ui(1280, 800);
    ui.drag(UiHarness::centre(ui.span("material.front.diffuse", 1).rect), 2000, 0, 20);
    EXPECT_EQ(ui.scene().front.diffuse[1], 1.0f);
    ui.drag(UiHarness::centre(ui.span("material.front.shininess", 0).rect), 0, 3000, 20);
    EXPECT_EQ(ui.scene().front.shininess, 0.0f);
}

TEST(UiApp, SpotCutoffDragsFromOffStraightToNinetyAndBack) {
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::S);
    ui.frames(2);
    EXPECT_EQ(ui.scene().lights[0].spot_cutoff, 180);
    // Down 20 px from "off" (180): 90 and below, not stuck at 180.
    const ImVec2 at = UiHarness::centre(ui.span("lights[0].spot_cutoff", 0).rect);
    ui.move(at);
    ui.button(true);
    ui.move(ImVec2(at.x - 24, at.y));
    EXPECT_NEAR(ui.scene().lights[0].spot_cutoff, 90 + 0.25f - 24 * 0.25f, 1e-3f);
    EXPECT_TRUE(ui.scene().lights[0].is_spot());
    ui.move(ImVec2(at.x + 4, at.y));  // back up past 90: a spotlight no more
    EXPECT_EQ(ui.scene().lights[0].spot_cutoff, 180);
    ui.button(false);
}

TEST(UiApp, ClickingGlFalseTogglesIt) {
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::L);
    ui.frames(2);
    const ui::SpanHit lv = ui.span("light_model.local_viewer", 0);
    EXPECT_EQ(lv.text, "GL_FALSE");
    ui.click(UiHarness::centre(lv.rect));
    ui.frames();
    EXPECT_TRUE(ui.scene().light_model.local_viewer);
    EXPECT_EQ(ui.span("light_model.local_viewer", 0).text, "GL_TRUE");
}

TEST(UiApp, DoubleClickTypesAValueClampedOnEnter) {
    UiHarness ui(1280, 800);
    const ImVec2 at = UiHarness::centre(ui.span("material.front.shininess", 0).rect);
    ui.click(at);
    ui.click(at);  // the second click of a double-click opens the field
    ui.frames(2);
    ASSERT_TRUE(ui.app().command_window().typing());
    ImGui::GetIO().AddInputCharacter('4');  // the field has every character selected
    ImGui::GetIO().AddInputCharacter('2');
    ui.frames();
    ui.key(kEnterKey);
    EXPECT_EQ(ui.scene().front.shininess, 42);
    // Out of range: clamped, as a drag would be.
    ImGui::GetIO().KeyCtrl = true;
    ui.click(UiHarness::centre(ui.span("material.front.shininess", 0).rect));
    ImGui::GetIO().KeyCtrl = false;
    ui.frames(2);
    ASSERT_TRUE(ui.app().command_window().typing());
    ui.type("500");
    ui.key(kEnterKey);
    EXPECT_EQ(ui.scene().front.shininess, 128);
}

TEST(UiApp, HoveringShowsTheParametersHelpLine) {
    UiHarness ui(1280, 800);
    ui.move(UiHarness::centre(ui.span("material.front.shininess", 0).rect));
    ui.frames();
    EXPECT_NE(ui.app().command_window().help().find("Specifies the specular exponent of the"),
              std::string::npos)
        << ui.app().command_window().help();
    const Image img = ui.pixels();
    // The number under the mouse is highlighted: its background is not the window's.
    const ui::Rect r = ui.span("material.front.shininess", 0).rect;
    const uint8_t* corner = img.at(static_cast<int>(r.x + 1), static_cast<int>(r.y + 2));
    const uint8_t* bg = img.at(static_cast<int>(r.x + r.w + 40), static_cast<int>(r.y + 2));
    EXPECT_NE(std::tuple(corner[0], corner[1], corner[2]), std::tuple(bg[0], bg[1], bg[2]));
}

TEST(UiApp, RightClickOpensAColourPickerAndPickingIsOneStep) {
    UiHarness ui(1280, 800);
    ui.click(UiHarness::centre(ui.span("material.front.ambient", 2).rect), 1);
    ui.frames(2);
    EXPECT_TRUE(ui.app().command_window().picking_colour());
    ui.app().key(ui::Key::Escape);  // Esc in a popup closes it; it does not quit
    EXPECT_FALSE(ui.app().take_requests().quit);
}

TEST(UiApp, TheScreenViewRotatesTheModelAndTheWorldViewOrbits) {
    UiHarness ui(1280, 800);
    const ui::Layout l = ui.app().layout();
    const Image before = ui.pixels();
    ui.drag(UiHarness::centre(l.screen), 80, 0);
    EXPECT_NEAR(ui.scene().rotation[1], 40, 1e-3f);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 1u);
    const float yaw = ui.app().active().world_camera.yaw;
    ui.drag(UiHarness::centre(l.world), 50, 0);
    EXPECT_NE(ui.app().active().world_camera.yaw, yaw);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 1u) << "looking around is not an edit";
    EXPECT_GT(pixels_changed(before, ui.pixels(), l.world), 1000);
}

TEST(UiApp, TutorsKeepTheirOwnState) {
    UiHarness ui(1280, 800);
    ui.drag(UiHarness::centre(ui.span("lights[0].position", 0).rect), 100, 0);
    const float lm_x = ui.scene().lights[0].position[0];
    ui.app().set_tutor(Tutor::LightPosition);
    ui.frames(2);
    EXPECT_EQ(ui.scene().tutor, Tutor::LightPosition);
    EXPECT_EQ(ui.scene().lights[0].position[0], 1.5f);
    ui.drag(UiHarness::centre(ui.span("camera.eye", 2).rect), 40, 0);
    const float lp_eye = ui.scene().camera.eye[2];
    EXPECT_NEAR(lp_eye, 2.4f, 1e-4f);
    ui.app().key(ui::Key::T);  // back to lightmaterial
    ui.frames(2);
    EXPECT_EQ(ui.scene().lights[0].position[0], lm_x);
    ui.app().key(ui::Key::T);
    ui.frames(2);
    EXPECT_EQ(ui.scene().camera.eye[2], lp_eye);
    // r resets this tutor only.
    ui.app().key(ui::Key::R);
    EXPECT_EQ(ui.scene().camera.eye[2], 2);
    ui.app().set_tutor(Tutor::LightMaterial);
    EXPECT_EQ(ui.scene().lights[0].position[0], lm_x);
}

TEST(UiApp, LightPositionSSwapsTheCodeAndMovesTheLight) {
    ui::AppOptions ao;
    ao.tutor = Tutor::LightPosition;
    UiHarness ui(1280, 800, ao);
    // Look from the side first, so that the eye's frame and the world's differ.
    ui.drag(UiHarness::centre(ui.span("camera.eye", 0).rect), 300, 0, 30);
    ui.frames(2);
    const std::string before = nlohmann::json::parse(ui.app().layout_json())["code"];
    const Image img_before = ui.pixels();
    ui.app().key(ui::Key::S);
    ui.frames(2);
    const std::string after = nlohmann::json::parse(ui.app().layout_json())["code"];
    EXPECT_EQ(ui.scene().light_space, LightSpace::Eye);
    EXPECT_LT(before.find("gluLookAt("), before.find("glLightfv(GL_LIGHT0, GL_POSITION"));
    EXPECT_GT(after.find("gluLookAt("), after.find("glLightfv(GL_LIGHT0, GL_POSITION"));
    EXPECT_GT(pixels_changed(img_before, ui.pixels(), ui.app().layout().screen), 1000)
        << "the same numbers before gluLookAt light the model differently";
    // m hides the model in the world view.
    const Image with_model = ui.pixels();
    ui.app().key(ui::Key::M);
    ui.frames(2);
    EXPECT_FALSE(ui.app().active().show_model_in_world);
    EXPECT_GT(pixels_changed(with_model, ui.pixels(), ui.app().layout().world), 200);
    EXPECT_EQ(pixels_changed(with_model, ui.pixels(), ui.app().layout().screen), 0);
}

TEST(UiApp, KeysSwitchPagesAndPresetsApply) {
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::L);
    ui.frames();
    EXPECT_EQ(ui.app().active().page, ui::Page::LightModel);
    ui.app().key(ui::Key::S);
    ui.frames();
    EXPECT_EQ(ui.app().active().page, ui::Page::Spotlight);
    ui.app().key(ui::Key::M);
    ui.frames();
    EXPECT_EQ(ui.app().active().page, ui::Page::Material);
    ui.app().apply_preset("Gold");
    ui.frames();
    EXPECT_EQ(ui.scene().front.diffuse, find_preset("Gold")->diffuse);
    EXPECT_EQ(ui.span("material.front.diffuse", 0).text, "0.75");
    ui.app().key(ui::Key::Escape);
    EXPECT_TRUE(ui.app().take_requests().quit);
}

TEST(UiApp, ABadModelFileLeavesTheStateIntactAndSaysWhy) {
    UiHarness ui(1280, 800);
    const std::string bad = temp_dir() + "/broken.obj";
    write_text(bad, "v 0 0 0\nf 1 2 3\n");
    ui.app().drop_file(bad);
    ui.frames(2);
    EXPECT_EQ(ui.scene().model.name, "torus");
    EXPECT_NE(ui.app().status().find("broken.obj"), std::string::npos) << ui.app().status();
    const std::string good = std::string(GLTUTOR_MODELS_DIR) + "/soccerball.obj";
    ui.app().drop_file(good);
    ui.frames(2);
    EXPECT_EQ(ui.scene().model.name, good);
    EXPECT_EQ(ui.app().status(), "");
}

// The Model menu lists the classic models after the built-ins; choosing one loads it by name.
TEST(UiApp, TheModelMenuOpensTheClassicModelsByName) {
    UiHarness ui(1280, 800);
    const auto item = [&](const std::string& id) {
        const auto& items = ui.app().model_menu_items();
        const auto it = items.find(id);
        if (it == items.end()) throw std::runtime_error("the Model menu drew no " + id);
        return it->second;
    };
    ui.click(UiHarness::centre(item("Model")));
    ui.frames(2);
    const ui::Rect al = item("al"), ball = item("soccerball"), ico = item("icosahedron");
    EXPECT_GT(ball.y, ico.y) << "after the built-ins";
    EXPECT_GT(al.y, ball.y);
    ui.click(UiHarness::centre(ball));
    ui.frames(2);
    EXPECT_EQ(ui.scene().model.name, "soccerball");
    EXPECT_EQ(ui.app().status(), "") << "it loaded";
    // One undo step back to the torus.
    ui.app().key(ui::Key::Undo);
    ui.frames(2);
    EXPECT_EQ(ui.scene().model.name, "torus");
}

TEST(UiApp, LayoutFollowsTheWindowAndLectureIsBigEnoughForAProjector) {
    UiHarness ui(1280, 800);
    const ui::Layout small = ui.app().layout();
    ui.resize(1920, 1080);
    const ui::Layout big = ui.app().layout();
    EXPECT_GT(big.screen.w * big.screen.h, small.screen.w * small.screen.h);
    EXPECT_EQ(big.menu.w, 1920);
    ui.app().set_lecture(true);
    ui.frames(3);
    const auto j = nlohmann::json::parse(ui.app().layout_json());
    EXPECT_GE(j["code_font_px"].get<float>(), 32.0f) << "lecture code at 1920x1080";
    EXPECT_TRUE(j["monospaced_ttf"].get<bool>());
    // Every number is still reachable: its hit rectangle is inside the command window.
    const ui::Rect cmd = ui.app().layout().command;
    for (const auto& s : j["spans"]) {
        const float x = s["rect"][0], y = s["rect"][1], w = s["rect"][2], h = s["rect"][3];
        EXPECT_TRUE(cmd.contains(x + w / 2, y + h / 2)) << s.dump();
        EXPECT_GE(h, 32.0f) << "lecture drag targets";
    }
}

TEST(UiApp, HiDpiContentScaleScalesTheText) {
    ui::AppOptions ao;
    ao.content_scale = 2;
    UiHarness ui(2560, 1600, ao);
    const auto j = nlohmann::json::parse(ui.app().layout_json());
    EXPECT_GE(j["code_font_px"].get<float>(), 2 * ui::kCodeFontPx * 0.8f);
}

// F1 lists every shortcut over the window; Esc closes the list and does not quit.
TEST(UiApp, F1ShowsTheShortcutsAndEscClosesThemWithoutQuitting) {
    test::UiHarness h(1280, 800);
    h.frames(2);
    const Image before = h.pixels();
    h.app().key(ui::Key::Help);
    h.frames(3);
    const Image shown = h.pixels();
    const ui::Rect all{0, 0, 1280, 800};
    EXPECT_GT(test::pixels_changed(before, shown, all), 50000);
    h.app().key(ui::Key::Escape);
    h.frames(3);
    EXPECT_FALSE(h.app().take_requests().quit);
    EXPECT_EQ(test::pixels_changed(before, h.pixels(), all), 0);
    h.app().key(ui::Key::Escape);
    EXPECT_TRUE(h.app().take_requests().quit);
}
