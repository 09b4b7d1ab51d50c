// test_contrast.cpp: every text colour of both themes against the background it is drawn on, by
// WCAG 2.1's contrast ratio (relative luminance of sRGB), from the theme's own colours
// (ui/theme.h): at least 4.5:1 for text, 3:1 for the dimmed locked numbers. A colour with alpha
// is composited over the background it lies on first, as ImGui draws it.
#include <gtest/gtest.h>

#include <imgui.h>

#include <cmath>
#include <string>

#include "ui/theme.h"

using namespace gt::ui;

namespace {

struct Rgb {
    double r, g, b;
};

double channel(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double luminance(const Rgb& c) { return 0.2126 * channel(c.r) + 0.7152 * channel(c.g) + 0.0722 * channel(c.b); }
double ratio(const Rgb& a, const Rgb& b) {
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}
Rgb over(const ImVec4& top, const Rgb& under) {
    return {top.x * top.w + under.r * (1 - top.w), top.y * top.w + under.g * (1 - top.w),
            top.z * top.w + under.b * (1 - top.w)};
}
Rgb opaque(const ImVec4& c) { return {c.x, c.y, c.z}; }
Rgb of32(unsigned c, float alpha, const Rgb& under) {
    const ImVec4 v = ImGui::ColorConvertU32ToFloat4(c);
    return over(ImVec4(v.x, v.y, v.z, v.w * alpha), under);
}

class Theme : public ::testing::TestWithParam<bool> {
protected:
    void SetUp() override { ImGui::CreateContext(); }
    void TearDown() override { ImGui::DestroyContext(); }
};

}  // namespace

TEST_P(Theme, EveryTextColourIsAtLeast4_5To1OnItsBackground) {
    const bool lecture = GetParam();
    apply_style(lecture, 1);
    const ImVec4* c = ImGui::GetStyle().Colors;
    const Rgb window = opaque(c[ImGuiCol_WindowBg]);
    struct Pair {
        const char* what;
        Rgb text, background;
    };
    const Pair pairs[] = {
        {"text on the window", opaque(c[ImGuiCol_Text]), window},
        {"text on a popup", opaque(c[ImGuiCol_Text]), opaque(c[ImGuiCol_PopupBg])},
        {"text on the menu bar", opaque(c[ImGuiCol_Text]), opaque(c[ImGuiCol_MenuBarBg])},
        {"text on a field", opaque(c[ImGuiCol_Text]), over(c[ImGuiCol_FrameBg], window)},
        {"text on a hovered field", opaque(c[ImGuiCol_Text]), over(c[ImGuiCol_FrameBgHovered], window)},
        {"text on a button", opaque(c[ImGuiCol_Text]), over(c[ImGuiCol_Button], window)},
        {"text on a hovered button", opaque(c[ImGuiCol_Text]), over(c[ImGuiCol_ButtonHovered], window)},
        {"text on a selected item", opaque(c[ImGuiCol_Text]), over(c[ImGuiCol_Header], window)},
        {"text on a hovered item", opaque(c[ImGuiCol_Text]), over(c[ImGuiCol_HeaderHovered], window)},
        {"dimmed text on the window", opaque(c[ImGuiCol_TextDisabled]), window},
        {"dimmed text on the menu bar", opaque(c[ImGuiCol_TextDisabled]), opaque(c[ImGuiCol_MenuBarBg])},
    };
    for (const Pair& p : pairs) EXPECT_GE(ratio(p.text, p.background), 4.5) << (lecture ? "lecture: " : "") << p.what;

    const CodePalette pal = code_palette(lecture);
    const Rgb code_bg = of32(pal.background, 1, window);
    const struct {
        const char* what;
        unsigned colour;
        unsigned background;
    } code[] = {
        {"code", pal.text, pal.background},           {"a number", pal.number, pal.background},
        {"GL_TRUE", pal.bool_word, pal.background},   {"the help line", pal.help, pal.background},
        {"an error", pal.error, pal.background},      {"a comment", pal.comment, pal.background},
        {"a hovered number", pal.number, pal.number_hover_bg},
    };
    for (const auto& p : code)
        EXPECT_GE(ratio(of32(p.colour, 1, code_bg), of32(p.background, 1, code_bg)), 4.5)
            << (lecture ? "lecture: " : "") << p.what;
    // The number being dragged: on its highlight, in the text colour the command window puts on it.
    EXPECT_GE(ratio(of32(pal.number, 1, code_bg), of32(pal.number_active_bg, 1, code_bg)), 3.0)
        << (lecture ? "lecture: " : "") << "a dragged number";
    // A locked number, dimmed: 3:1.
    EXPECT_GE(ratio(of32(pal.text, locked_number_alpha(lecture), code_bg), code_bg), 3.0)
        << (lecture ? "lecture: " : "") << "a locked number";
    EXPECT_LT(ratio(of32(pal.text, locked_number_alpha(lecture), code_bg), code_bg), ratio(of32(pal.text, 1, code_bg), code_bg))
        << "still dimmer than the free ones";
}

INSTANTIATE_TEST_SUITE_P(BothThemes, Theme, ::testing::Values(false, true),
                         [](const auto& info) { return std::string(info.param ? "Lecture" : "Desk"); });
