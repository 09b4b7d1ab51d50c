// theme.cpp: font atlas and styles.
#include "theme.h"

#include <imgui.h>

#include <filesystem>

namespace gt::ui {

namespace {

ImFont* add_font(ImFontAtlas* atlas, const std::string& path, float px, bool& ok) {
    ImFontConfig cfg;
    cfg.OversampleH = 2;  // crisp enough, half the atlas of the default 3
    cfg.OversampleV = 1;
    cfg.PixelSnapH = true;
    if (!path.empty() && std::filesystem::exists(path)) {
        if (ImFont* f = atlas->AddFontFromFileTTF(path.c_str(), px, &cfg)) return f;
    }
    ok = false;
    // ImGui's own ProggyClean: monospaced too, so the command window still lines up.
    cfg.SizePixels = px;
    return atlas->AddFontDefault(&cfg);
}

}  // namespace

Fonts build_fonts(float content_scale, const std::string& mono_path, bool lecture) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    Fonts f;
    f.scale = content_scale;
    bool mono_ok = true, ui_ok = true;
    std::string sans;
    if (!mono_path.empty()) {
        const auto p = std::filesystem::path(mono_path).parent_path() / "DejaVuSans.ttf";
        sans = std::filesystem::exists(p) ? p.string() : mono_path;
    }
    const float s = content_scale;
    // Only the sizes in use: rasterising the lecture sizes too would double the start-up's
    // atlas work. Switching lecture mode rebuilds the atlas (a few milliseconds, once).
    f.lecture = lecture;
    if (lecture) {
        f.ui_lecture = add_font(io.Fonts, sans, kUiLecturePx * s, ui_ok);  // the first is ImGui's default
        f.code_lecture = add_font(io.Fonts, mono_path, kCodeLecturePx * s, mono_ok);
        f.ui = f.ui_lecture;
        f.code = f.code_lecture;
    } else {
        f.ui = add_font(io.Fonts, sans, kUiFontPx * s, ui_ok);
        f.code = add_font(io.Fonts, mono_path, kCodeFontPx * s, mono_ok);
        f.ui_lecture = f.ui;
        f.code_lecture = f.code;
    }
    f.monospaced_ttf = mono_ok;
    io.Fonts->Build();
    return f;
}

void apply_style(bool lecture, float content_scale) {
    ImGuiStyle& st = ImGui::GetStyle();
    st = ImGuiStyle();
    if (lecture) {
        // High contrast for a projector in a lit room: black on white, strong accents.
        ImGui::StyleColorsLight(&st);
        ImVec4* c = st.Colors;
        c[ImGuiCol_Text] = ImVec4(0, 0, 0, 1);
        c[ImGuiCol_WindowBg] = ImVec4(1, 1, 1, 1);
        c[ImGuiCol_PopupBg] = ImVec4(1, 1, 1, 1);
        c[ImGuiCol_MenuBarBg] = ImVec4(0.85f, 0.85f, 0.85f, 1);
        c[ImGuiCol_Border] = ImVec4(0, 0, 0, 1);
        c[ImGuiCol_Header] = ImVec4(1.0f, 0.85f, 0.0f, 1);
        c[ImGuiCol_HeaderHovered] = ImVec4(1.0f, 0.85f, 0.0f, 1);
        c[ImGuiCol_Tab] = ImVec4(0.75f, 0.75f, 0.75f, 1);
        c[ImGuiCol_TabActive] = ImVec4(1, 1, 1, 1);
        c[ImGuiCol_TabHovered] = ImVec4(1.0f, 0.85f, 0.0f, 1);
        c[ImGuiCol_TextDisabled] = ImVec4(0.35f, 0.35f, 0.35f, 1);  // 4.5:1 on the menu bar too
        st.WindowBorderSize = 2;
        st.FrameBorderSize = 1;
        st.FramePadding = ImVec2(8, 5);
        st.ItemSpacing = ImVec2(12, 8);
    } else {
        ImGui::StyleColorsDark(&st);
        ImVec4* c = st.Colors;
        c[ImGuiCol_WindowBg] = ImVec4(0.09f, 0.10f, 0.12f, 1);
        c[ImGuiCol_PopupBg] = ImVec4(0.12f, 0.13f, 0.15f, 1);
        c[ImGuiCol_MenuBarBg] = ImVec4(0.16f, 0.17f, 0.20f, 1);
        // ImGui's dark defaults, darkened or lightened to WCAG's 4.5:1 for the text on them
        // (tests/test_contrast.cpp).
        c[ImGuiCol_TextDisabled] = ImVec4(0.60f, 0.60f, 0.62f, 1);
        c[ImGuiCol_ButtonHovered] = ImVec4(0.18f, 0.40f, 0.70f, 1);
        c[ImGuiCol_HeaderHovered] = ImVec4(0.18f, 0.40f, 0.70f, 0.80f);
        st.WindowBorderSize = 0;
    }
    st.WindowRounding = 0;
    st.ScrollbarSize = lecture ? 22 : 14;
    st.ScaleAllSizes(content_scale);
}

CodePalette code_palette(bool lecture) {
    if (lecture)
        return {IM_COL32(0, 0, 0, 255),       IM_COL32(0, 40, 200, 255),  IM_COL32(255, 225, 0, 255),
                IM_COL32(255, 170, 0, 255),   IM_COL32(150, 0, 120, 255), IM_COL32(0, 0, 0, 255),
                IM_COL32(200, 0, 0, 255),     IM_COL32(255, 255, 255, 255), IM_COL32(40, 110, 40, 255)};
    return {IM_COL32(205, 210, 220, 255), IM_COL32(120, 200, 255, 255), IM_COL32(55, 62, 88, 255),
            IM_COL32(30, 75, 135, 255),  IM_COL32(230, 160, 255, 255), IM_COL32(240, 220, 150, 255),
            IM_COL32(255, 110, 100, 255), IM_COL32(23, 25, 31, 255),   IM_COL32(130, 175, 130, 255)};
}

}  // namespace gt::ui

namespace gt::ui {

float locked_number_alpha(bool lecture) { return lecture ? 0.55f : 0.45f; }

}  // namespace gt::ui
