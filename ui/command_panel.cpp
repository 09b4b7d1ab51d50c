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
    auto tab_key = [&](Page p, int i) {
        static const char* keys[] = {" (m)", " (l)", " (s)"};
        if (p == Page::AllCode) return " (c)";
        if (p == Page::ShaderVersion) return " (v)";
        if (p == Page::Shader) return " (h)";
        return app.tutor() == Tutor::LightMaterial && i < 3 ? keys[i] : "";
    };
    std::vector<std::pair<Page, std::string>> tabs;
    if (app.tutor() == Tutor::LightMaterial || is_whole_program(ts.page)) {
        int i = 0;
        for (Page p : tutor_pages(app.tutor())) {
            tabs.emplace_back(p, std::string(page_title(p)) + tab_key(p, i));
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
        for (Page p : {Page::AllCode, Page::ShaderVersion, Page::Shader}) tabs.emplace_back(p, std::string(page_title(p)) + tab_key(p, 0));
    }
    draw_page_tabs(app, tabs);
    const float help_h = 2 * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
    if (ts.page == Page::Shader) {
        // The student's GLSL: an editor, not printed code (ui/shader/shader_page.h).
        ImGui::BeginChild("##shader_page", ImVec2(0, -help_h), false, ImGuiWindowFlags_NoScrollbar);
        shown_ = {};
        // The renderers that can draw a dragged literal through a uniform (the desktop's).
        const auto live = [&app](std::optional<StudentPrograms::LiveLiteral> l) {
            auto& r = app.renderer();
            if constexpr (requires { r.set_student_live_literal(l); }) r.set_student_live_literal(std::move(l));
        };
        ShaderPageContext ctx{ts.editor,
                              [&app](const StudentShader& sh) { return app.renderer().student_program(sh); },
                              app.code_style(layout.code_scale), ImGui::GetTime(), &app.renderer(),
                              app.lesson_panel().in_exercise(), live};
        ts.shader_page.draw(ctx);
        ImGui::EndChild();
    } else {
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
    }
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

void CommandPanel::draw_page_tabs(TutorApp& app, const std::vector<std::pair<Page, std::string>>& tabs) {
    const Page current = app.active().page;
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    const float start = ImGui::GetCursorScreenPos().x;
    const auto width = [](const std::string& label) { return ImGui::CalcTextSize(label.c_str()).x; };
    float total = 0;
    for (size_t i = 0; i < tabs.size(); ++i) total += width(tabs[i].second) + (i ? spacing : 0);
    size_t shown = tabs.size();
    if (start + total > right) {
        const float room = right - start - width(kMoreTab) - spacing;
        float used = 0;
        shown = 0;
        for (float next = 0; shown < tabs.size(); ++shown, used += next) {
            next = (shown ? spacing : 0) + width(tabs[shown].second);
            if (used + next > room) break;
        }
    }
    page_tabs_.clear();
    const auto note = [&](const std::string& label, bool folded) {
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        page_tabs_.push_back({label, Rect{a.x, a.y, b.x - a.x, b.y - a.y}, folded});
    };
    for (size_t i = 0; i < shown; ++i) {
        if (i) ImGui::SameLine();
        const std::string& label = tabs[i].second;
        if (ImGui::Selectable(label.c_str(), current == tabs[i].first, 0, ImVec2(width(label), 0)))
            app.set_page(tabs[i].first);
        note(label, false);
    }
    if (shown == tabs.size()) return;
    if (shown) ImGui::SameLine();
    bool folded_current = false;
    for (size_t i = shown; i < tabs.size(); ++i) folded_current |= tabs[i].first == current;
    if (ImGui::Selectable(kMoreTab, folded_current, 0, ImVec2(width(kMoreTab), 0))) ImGui::OpenPopup("##more_pages");
    note(kMoreTab, false);
    if (ImGui::BeginPopup("##more_pages")) {
        for (size_t i = shown; i < tabs.size(); ++i) {
            if (ImGui::Selectable(tabs[i].second.c_str(), current == tabs[i].first)) app.set_page(tabs[i].first);
            note(tabs[i].second, true);
        }
        ImGui::EndPopup();
    } else {
        for (size_t i = shown; i < tabs.size(); ++i) page_tabs_.push_back({tabs[i].second, Rect{}, true});
    }
}

}  // namespace gt::ui
