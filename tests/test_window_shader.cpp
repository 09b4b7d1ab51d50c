// test_window_shader.cpp: the Shader page in the real window (Xvfb, xdotool), as a student uses
// it: a GLSL literal dragged changes the picture and the state in one undo step; a typed error is
// marked at its line while the last program that built keeps drawing.
#include <gtest/gtest.h>

#include "core/shader/shader_starts.h"
#include "running_tutor.h"

using namespace gt;
using namespace gt::test;

namespace {

// A flat colour from literals, so the picture says which value ran.
const char* kFlatFragment = "// one colour\nvoid main()\n{\n    gl_FragColor = vec4(0.50, 0.20, 0.10, 1.0);\n}\n";

std::string write_shader(const std::string& name, const std::string& text) {
    const std::string path = temp_dir() + "/" + name;
    write_text(path, text);
    return path;
}

json literal(const json& layout, const std::string& text) {
    for (const json& l : layout["shader_page"]["literals"])
        if (l["text"] == text) return l;
    return json();
}

// The red of the screen view's centre.
int centre_red(const Image& img, const json& layout) {
    const json& s = layout["screen"];
    const int x = static_cast<int>(s[0].get<float>() + s[2].get<float>() / 2);
    const int y = static_cast<int>(s[1].get<float>() + s[3].get<float>() / 2);
    return img.at(x, y)[0];
}

}  // namespace

TEST(WindowShader, DraggingAGlslLiteralChangesThePictureInOneUndoStep) {
    REQUIRE_X();
    const std::string frag = write_shader("flat.frag", kFlatFragment);
    RunningTutor t(xserver, "--fresh --model sphere --fragment-shader " + frag, "shader-drag");
    ASSERT_TRUE(t.started()) << t.err();
    // The shader named on the command line opens the Shader page; switch it to dragging numbers.
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j.contains("shader_page"); }))
        << t.err() << t.layout().value("page", "") << " " << t.layout().value("status", "");
    const json controls = t.layout()["shader_page"]["controls"];
    ASSERT_TRUE(controls.contains("Drag numbers"));
    const json& mode = controls["Drag numbers"];
    t.mouse(mode[0].get<float>() + mode[2].get<float>() / 2, mode[1].get<float>() + mode[3].get<float>() / 2);
    t.xdo("click 1");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return !literal(j, "0.50").is_null(); })) << t.layout().dump();
    const json before = t.layout();
    const Image first = t.screenshot_when("before", [&](const Image& img) { return std::abs(centre_red(img, before) - 128) <= 2; });
    EXPECT_NEAR(centre_red(first, before), 128, 2);  // 0.50 * 255
    const int undo_before = before["undo_depth"].get<int>();
    // Press on 0.50 and move right 30 pixels: 0.01 a pixel, 0.80.
    const json r = literal(before, "0.50")["rect"];
    const float x = r[0].get<float>() + r[2].get<float>() / 2, y = r[1].get<float>() + r[3].get<float>() / 2;
    t.mouse(x, y);
    t.xdo("mousedown 1");
    for (int i = 1; i <= 6; ++i) {
        t.mouse(x + 5.0f * static_cast<float>(i), y);
        pause_ms(30);
    }
    ASSERT_TRUE(t.wait_layout([](const json& j) { return !literal(j, "0.80").is_null(); })) << t.layout()["shader_page"].dump();
    t.xdo("mouseup 1");
    const json after = t.layout();
    const Image dragged = t.screenshot_when("after", [&](const Image& img) { return std::abs(centre_red(img, after) - 204) <= 2; });
    EXPECT_NEAR(centre_red(dragged, after), 204, 2);  // 0.80 * 255
    EXPECT_TRUE(t.wait_layout([&](const json& j) { return j["undo_depth"].get<int>() == undo_before + 1; }))
        << "one drag, one undo step";
    // Ctrl+Z takes the whole drag back.
    EXPECT_TRUE(t.hold_key_until("ctrl+z", [&] { return !literal(t.layout(), "0.50").is_null(); }));
    EXPECT_EQ(t.quit(), 0);
    EXPECT_NE(t.saved_state()["shader"]["fragment"].get<std::string>().find("vec4(0.50, 0.20"), std::string::npos);
}

TEST(WindowShader, ATypedErrorIsMarkedAtItsLineAndTheLastGoodShaderKeepsDrawing) {
    REQUIRE_X();
    const std::string frag = write_shader("typed.frag", kFlatFragment);
    RunningTutor t(xserver, "--fresh --model sphere --fragment-shader " + frag, "shader-type");
    ASSERT_TRUE(t.started()) << t.err();
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j.contains("shader_page"); }))
        << t.err() << t.layout().value("page", "") << " " << t.layout().value("status", "");
    const json before = t.layout();
    const Image first = t.screenshot_when("before", [&](const Image& img) { return std::abs(centre_red(img, before) - 128) <= 2; });
    // Click at the end of line 4 and type a stray word into it.
    const json ed = before["shader_page"]["editor"];
    const float line_h = before["code_font_px"].get<float>();
    t.mouse(ed[0].get<float>() + ed[2].get<float>() - 8, ed[1].get<float>() + 4 + 3.5f * line_h);
    t.xdo("click 1");
    // Typed once the editor has the keyboard (the click lands a frame later on a busy machine).
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["text_input"] == true; })) << t.layout().dump();
    t.xdo("type --delay 40 ' oops;'");  // 'oops' undeclared, on line 4
    ASSERT_TRUE(t.wait_layout([](const json& j) {
        const json& d = j["shader_page"]["diagnostics"];
        return !d.empty() && d[0]["line"] == 4 && j["shader_page"]["last_good"] == true;
    })) << t.layout()["shader_page"].dump();
    // The picture is still the last shader that built: not black, not fixed function.
    const Image still = t.screenshot("still");
    EXPECT_NEAR(centre_red(still, t.layout()), 128, 2);
    (void)first;
}
