// test_shader_page.cpp: the Shader page drawn offscreen (ImGui over OSMesa), driven as a
// student would: typing is taken into the state after the pause, as one undo step; a start and
// Reset replace both stages in one step; a session whose shader does not build here opens with
// it off and says why, and one undo brings it back to be fixed.
#include <gtest/gtest.h>

#include "core/shader/shader_starts.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

ui::AppOptions with_shader(const StudentShader& sh) {
    ui::AppOptions ao;
    Scene s = default_scene(Tutor::LightMaterial);
    s.model = ModelChoice{"sphere", 16};
    s.shader = sh;
    ao.state = s;
    ao.shader = sh;  // the Shader page opens
    return ao;
}

// Frames with ImGui's clock moving `seconds` each.
void wait(UiHarness& ui, double seconds) {
    for (double t = 0; t < seconds; t += 0.05) {
        ImGui::GetIO().DeltaTime = 0.05f;
        ui.app().frame(800, 600);
    }
}

}  // namespace

TEST(ShaderPage, TypingIsTakenAfterThePauseAsOneUndoStep) {
    const StudentShader start = shader_start(ShaderStart::LecturePhong);
    UiHarness ui(800, 600, with_shader(start));
    ui.settle();
    ASSERT_EQ(ui.app().active().page, ui::Page::Shader);
    const ui::Rect ed = ui.app().active().shader_page.editor_rect();
    ASSERT_GT(ed.h, 0);
    // Into the first line (a comment), a few words.
    ui.click(ImVec2(ed.x + 40, ed.y + 8));  // inside the comment on line 1
    ui.frames(2);
    const size_t depth = ui.app().active().editor.undo_depth();
    ui.type(" more");
    ui.frames(2);
    EXPECT_TRUE(ui.app().active().shader_page.pending());
    EXPECT_EQ(ui.scene().shader.fragment, start.fragment) << "not before the pause";
    wait(ui, ui::ShaderPage::kRecompileDelay + 0.2);
    EXPECT_FALSE(ui.app().active().shader_page.pending());
    EXPECT_NE(ui.scene().shader.fragment.find("more"), std::string::npos);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), depth + 1);
    ui.app().undo(false);
    ui.frames(2);
    EXPECT_EQ(ui.scene().shader.fragment, start.fragment);
}

TEST(ShaderPage, AStartAndResetReplaceBothStagesInOneStepAndOffTurnsItOff) {
    UiHarness ui(800, 600, with_shader(shader_start(ShaderStart::LecturePhong)));
    ui.settle();
    ui::TutorState& ts = ui.app().active();
    const size_t depth = ts.editor.undo_depth();
    ts.shader_page.start_from(ts.editor, ShaderStart::GlEquation);
    EXPECT_EQ(ui.scene().shader, shader_start(ShaderStart::GlEquation));
    EXPECT_EQ(ts.editor.undo_depth(), depth + 1);
    Scene edited = ui.scene();
    edited.shader.fragment += "// mine\n";
    ts.editor.replace(edited, "edit");
    ui.app().reset_page();  // r on the Shader page: the start chosen last
    EXPECT_EQ(ui.scene().shader, shader_start(ShaderStart::GlEquation));
    ts.shader_page.turn_off(ts.editor);
    EXPECT_FALSE(ui.scene().shader.active());
}

TEST(ShaderPage, ASessionWhoseShaderDoesNotBuildOpensWithItOffAndSaysWhy) {
    Session ses;
    ses.scenes[0].shader = shader_start(ShaderStart::LecturePhong);
    ses.scenes[0].shader.fragment = "void main()\n{\n    gl_FragColor = vec4(not_here, 1.0);\n}\n";
    ui::AppOptions ao;
    ao.session = ses;
    UiHarness ui(800, 600, ao);
    ui.settle();
    EXPECT_FALSE(ui.scene().shader.active());
    EXPECT_NE(ui.app().status().find("shader did not build"), std::string::npos) << ui.app().status();
    EXPECT_NE(ui.app().status().find("line 3"), std::string::npos) << ui.app().status();
    ui.app().undo(false);  // back, to be fixed
    EXPECT_EQ(ui.scene().shader.fragment, ses.scenes[0].shader.fragment);
}

TEST(ShaderPage, ALoopThatNeverEndsNeitherFreezesTheWindowNorGoesUnsaid) {
    StudentShader sh = shader_start(ShaderStart::LecturePhong);
    // A loop with no end, and one bounded by a number a drag can make huge: both cut.
    sh.fragment = "void main()\n{\n    float s = 0.0;\n    for (;;) { s += 1.0; }\n"
                  "    for (int i = 0; i < int(gl_FrontMaterial.shininess) * 100000; ++i) { s += 1.0; }\n"
                  "    gl_FragColor = vec4(0.0, s * 0.0, 0.0, 1.0);\n}\n";
    UiHarness ui(640, 480, with_shader(sh));
    ui.settle();  // returns: every frame finished
    const Image img = ui.pixels();
    const ui::Rect r = ui.app().layout().screen;
    const auto px = img.at(static_cast<int>(r.x + r.w / 2), static_cast<int>(r.y + r.h / 2));
    EXPECT_EQ(px[0], 255);  // the model's pixels, whose loops were cut, are magenta
    EXPECT_EQ(px[1], 0);
    EXPECT_EQ(px[2], 255);
    bool said = false;
    for (const GlslDiagnostic& d : ui.app().active().shader_page.diagnostics())
        said |= d.line == 4 && d.message.find("never ends") != std::string::npos;
    EXPECT_TRUE(said) << "the loop at line 4 is named";
}
