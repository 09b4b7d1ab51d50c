// command_panel.cpp: see command_panel.h.
#include "command_panel.h"

#include <imgui.h>

#include <algorithm>
#include <string>

#include "ui/tutor_app.h"

namespace gt::ui {

void CommandPanel::draw(TutorApp& app) {
    TutorState& ts = app.active();
    const Layout& layout = app.layout();
    const bool lecture = app.lecture();
    const Rect& r = layout.command;
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
    // No background: frame() clears the rectangle, which is far cheaper on software GL.
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    ImGui::Begin("##command", nullptr, fixed);
    // Page tabs (lightmaterial) or what the page teaches (lightposition).
    auto page_tab = [&](Page p, const char* key) {
        const std::string label = std::string(page_title(p)) + key;
        if (ImGui::Selectable(label.c_str(), ts.page == p, 0, ImVec2(ImGui::CalcTextSize(label.c_str()).x, 0)))
            app.set_page(p);
    };
    auto tab_key = [&](Page p, int i) {
        static const char* keys[] = {" (m)", " (l)", " (s)"};
        if (p == Page::AllCode) return " (c)";
        if (p == Page::ShaderVersion) return " (v)";
        return app.tutor() == Tutor::LightMaterial && i < 3 ? keys[i] : "";
    };
    if (app.tutor() == Tutor::LightMaterial || is_whole_program(ts.page)) {
        int i = 0;
        for (Page p : tutor_pages(app.tutor())) {
            if (i) ImGui::SameLine();
            page_tab(p, tab_key(p, i));
            ++i;
        }
    } else {
        const char* what = "";
        switch (ts.scene().light_space) {
        case LightSpace::World: what = "The light is given after gluLookAt: it stays put in the world. (s: swap)"; break;
        case LightSpace::Eye: what = "The light is given before gluLookAt: it moves with the eye. (s: swap)"; break;
        case LightSpace::Object: what = "The light is given with the model's rotation: it turns with the model. (s: swap)"; break;
        }
        ImGui::TextUnformatted(what);
        ImGui::SameLine();
        ImGui::TextDisabled("|");
        ImGui::SameLine();
        page_tab(Page::AllCode, " (c)");
        ImGui::SameLine();
        page_tab(Page::ShaderVersion, " (v)");
    }
    const float help_h = 2 * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
    ImGui::BeginChild("##code", ImVec2(0, -help_h), false, ImGuiWindowFlags_HorizontalScrollbar);
    shown_ = page_code(ts.scene(), ts.page, app.screen_viewport(), {ts.light, ts.lecture_lines});
    float scale = layout.code_scale;
    if (is_whole_program(ts.page)) {
        // The whole program is taller than any page the layout was measured for: shrink it to
        // fit, but not below a readable size (then the child scrolls).
        const CodeSize full = measure_code(shown_.text, app.code_style(1.0f));
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        const float fit = std::min(avail.x / std::max(full.width, 1.0f), avail.y / std::max(full.height, 1.0f));
        const float smallest = (lecture ? 20.0f : 11.0f) * app.content_scale() / app.code_style(1.0f).font_px;
        scale = std::clamp(fit, std::min(smallest, layout.code_scale), layout.code_scale);
    }
    app.command_window().draw(shown_, ts.editor, app.code_style(scale),
                  std::string(tutor_name(app.tutor())) + "/" + page_key(ts.page) + "/light" +
                      std::to_string(ts.light) + (ts.lecture_lines ? "/lecture" : ""));
    ImGui::EndChild();
    ImGui::Separator();
    ImGui::PushTextWrapPos(0);
    const CodePalette pal = code_palette(lecture);
    if (!app.command_window().error().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, pal.error);
        ImGui::TextUnformatted(app.command_window().error().c_str());
        ImGui::PopStyleColor();
    } else if (!app.status().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, app.status_is_error() ? pal.error : pal.help);
        ImGui::TextUnformatted(app.status().c_str());
        ImGui::PopStyleColor();
    } else if (!app.command_window().help().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, pal.help);
        ImGui::TextUnformatted(app.command_window().help().c_str());
        ImGui::PopStyleColor();
    } else {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[lecture ? ImGuiCol_Text : ImGuiCol_TextDisabled]);
        ImGui::TextUnformatted(app.tutor() == Tutor::LightMaterial
                                   ? "Drag a number (Shift: fine), double-click: type it, right-click a colour: "
                                     "picker. m l s c v: pages, r: reset page, Ctrl+Z: undo, F1: all keys."
                                   : "Drag a number (Shift: fine), double-click: type it. s: swap the order, "
                                     "m: model in world view, c: all code, v: shader version, r: reset page, F1: all keys.");
        ImGui::PopStyleColor();
    }
    ImGui::PopTextWrapPos();
    ImGui::End();
}

}  // namespace gt::ui
