// theme.h: fonts and colours for the two ways the tutor is used: at a desk and on a projector.
//
// Demonstrates building every font size once at start-up (normal and lecture, times the
// monitor's content scale) so that toggling lecture mode is instant, and a high-contrast
// style whose sizes (padding, drag targets) grow with the text.
#pragma once

#include <string>

struct ImFont;

namespace gt::ui {

struct Fonts {
    ImFont* ui = nullptr;            // menus and labels, normal size
    ImFont* code = nullptr;          // the command window, monospaced
    ImFont* ui_lecture = nullptr;
    ImFont* code_lecture = nullptr;
    bool monospaced_ttf = false;     // false: the TTF was missing, ImGui's built-in font is used
    float scale = 1;                 // the content scale they were built for
    bool lecture = false;            // which pair was built (the other pair points at it)
};

// Pixel heights at content scale 1. Lecture code is 34 px so that it stays at least 32 px
// tall on a 1920x1080 projector even when scaled to fit.
constexpr float kUiFontPx = 15, kCodeFontPx = 16, kUiLecturePx = 26, kCodeLecturePx = 34;

// Rebuilds the current ImGui context's font atlas. `mono_path` is the monospaced TTF; the
// proportional UI font is looked for beside it (DejaVuSans.ttf), else the monospaced one is
// used for both. The renderer backend's font texture must be recreated afterwards.
Fonts build_fonts(float content_scale, const std::string& mono_path, bool lecture);

// The colours and sizes of normal and lecture mode, scaled for the content scale.
void apply_style(bool lecture, float content_scale);

// Colours the command window draws with, per mode.
struct CodePalette {
    unsigned text, number, number_hover_bg, number_active_bg, bool_word, help, error, background;
    unsigned comment;  // /* ... */ and // ...: the Shader version's fixed-function calls, GLSL notes
};
CodePalette code_palette(bool lecture);
// A locked number is drawn as the text colour at this opacity over the code's background:
// dimmed, but still 3:1 against it (WCAG's ratio for what is not to be read as body text), so the
// back row reads it in lecture mode too.
float locked_number_alpha(bool lecture);

}  // namespace gt::ui
