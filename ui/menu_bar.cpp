// menu_bar.cpp: see menu_bar.h.
#include "menu_bar.h"

#include <imgui.h>

#include <cstring>
#include <functional>

#include "core/models/mesh.h"
#include "ui/tutor_app.h"

namespace gt::ui {

void MenuBar::draw(TutorApp& app) {
    TutorState& ts = app.active();
    LecturePanel& lecture_panel = app.lecture_panel();
    // Transparent: frame() clears the bar's rectangle (see there).
    ImGui::PushStyleColor(ImGuiCol_MenuBarBg, ImVec4(0, 0, 0, 0));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
    const bool open = ImGui::BeginMainMenuBar();
    ImGui::PopStyleColor(2);
    if (!open) return;
    // The two tutors, as tabs: each keeps its own state.
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        const bool selected = app.tutor() == t;
        if (ImGui::MenuItem(tutor_name(t), nullptr, selected)) app.set_tutor(t);
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        tutor_tabs_[static_cast<int>(t)] = {a.x, a.y, b.x - a.x, b.y - a.y};
    }
    ImGui::TextDisabled("|");
    // The menus, each a label and its items. What does not fit in the bar (a small window, the
    // classic tutors' 587x587, lecture fonts) folds into a last menu "More", so every menu is
    // always reachable.
    struct TopMenu {
        const char* label;
        std::function<void()> items;
    };
    const std::vector<TopMenu> menus = {
        {"File", [&] {
             if (ImGui::MenuItem("Open session or state...", "Ctrl+O")) app.files().ask_for_file_to_open(app);
             if (ImGui::MenuItem("Save session", "Ctrl+S")) app.key(Key::SaveSession);
             if (ImGui::MenuItem("Save session as...")) app.files().open_dialog(app, FileDialog::SaveSession);
             ImGui::Separator();
             if (ImGui::MenuItem("Open OBJ...")) app.files().ask_for_obj_to_open();
             ImGui::Separator();
             if (ImGui::MenuItem("Save screen view as PNG...", "F12")) app.files().open_dialog(app, FileDialog::ScreenPng);
             if (ImGui::MenuItem("Save window as PNG...", "Shift+F12")) app.files().open_dialog(app, FileDialog::WindowPng);
             ImGui::Separator();
             if (ImGui::MenuItem("Reset this page", "r")) app.reset_page();
             if (ImGui::MenuItem("Reset everything", "Shift+R")) app.reset_all();
             ImGui::Separator();
             if (ImGui::MenuItem("Quit", "Esc")) app.requests().quit = true;
         }},
        {"Edit", [&] {
             const std::string u = "Undo " + ts.editor.undo_label(), r = "Redo " + ts.editor.redo_label();
             if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, ts.editor.can_undo())) app.undo(false);
             if (ImGui::MenuItem(r.c_str(), "Ctrl+Y", false, ts.editor.can_redo())) app.undo(true);
         }},
        {"Export", [&] {
             if (ImGui::MenuItem("Copy code", "Ctrl+C")) app.copy_code();
             if (ImGui::MenuItem("Export C file...", "Ctrl+E")) app.files().open_dialog(app, FileDialog::Export);
         }},
        {"Page", [&] {
             for (Page p : tutor_pages(app.tutor())) {
                 const char* shortcut = p == Page::Material ? "m" : p == Page::LightModel ? "l"
                                      : p == Page::Spotlight ? "s" : p == Page::AllCode ? "c"
                                      : p == Page::ShaderVersion ? "v" : p == Page::Shader ? "h" : nullptr;
                 if (ImGui::MenuItem(page_title(p), shortcut, ts.page == p)) app.set_page(p);
             }
         }},
        {"Material", [&] {
             for (const MaterialPreset& m : material_presets())
                 if (ImGui::MenuItem(m.name)) app.apply_preset(m.name);
         }},
        {"Model", [&] {
             const auto model_item = [&](const std::string& n) {
                 const bool chosen = ImGui::MenuItem(n.c_str(), nullptr, ts.scene().model.name == n);
                 const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
                 model_items_[n] = {a.x, a.y, b.x - a.x, b.y - a.y};
                 if (chosen) app.open_model(n);
             };
             for (const std::string& n : builtin_model_names()) model_item(n);
             ImGui::Separator();  // the classic tutors' OBJ models, shipped in the data folder
             for (const std::string& n : classic_model_names()) model_item(n);
             ImGui::Separator();
             if (!is_builtin_model(ts.scene().model.name) && !is_classic_model(ts.scene().model.name))
                 ImGui::MenuItem(ts.scene().model.name.c_str(), nullptr, true, false);
             if (ImGui::MenuItem("Open OBJ...")) app.files().ask_for_obj_to_open();
         }},
        {"Lights", [&] {
             PanelContext pc = app.panel_context();
             lecture_panel.lights_menu_items(pc);
         }},
        {"Lecture", [&] {
             PanelContext pc = app.panel_context();
             lecture_panel.lecture_menu_items(pc);
         }},
        {"Lesson", [&] {
             PanelContext pc = app.panel_context();
             app.lesson_panel().menu_items(pc);
         }},
        {"View", [&] {
             if (ImGui::MenuItem("Lecture mode", "F5", app.lecture())) app.set_lecture(!app.lecture());
             if (ImGui::MenuItem("Fullscreen", "F11")) app.requests().toggle_fullscreen = true;
             ImGui::MenuItem("Model in world view", app.tutor() == Tutor::LightPosition ? "m" : nullptr,
                             &ts.show_model_in_world);
             if (ImGui::MenuItem("Reset world view")) ts.world_camera = WorldCamera{};
         }},
        {"Help", [&] {
             if (ImGui::MenuItem("Keyboard shortcuts", "F1", app.shortcuts().open)) app.shortcuts().open = !app.shortcuts().open;
         }},
    };
    // A menu in the bar takes its label and the bar's spacing on both sides.
    const ImGuiStyle& style = ImGui::GetStyle();
    auto width_of = [&](const char* label) { return ImGui::CalcTextSize(label).x + 2 * style.ItemSpacing.x; };
    const float bar_right = ImGui::GetWindowContentRegionMax().x;
    float x = ImGui::GetCursorPosX();
    size_t in_bar = menus.size();
    {
        float total = 0;
        for (const TopMenu& m : menus) total += width_of(m.label);
        if (x + total > bar_right) {
            const float room = bar_right - x - width_of(kMoreMenu);
            float used = 0;
            in_bar = 0;
            while (in_bar < menus.size() && used + width_of(menus[in_bar].label) <= room)
                used += width_of(menus[in_bar++].label);
        }
    }
    menus_.clear();
    auto note = [&](const char* label, bool folded, bool open) {
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        menus_.push_back({label, Rect{a.x, a.y, b.x - a.x, b.y - a.y}, folded, open});
        if (!std::strcmp(label, "Lights") || !std::strcmp(label, "Lecture")) lecture_panel.note_menu(label);
        if (!std::strcmp(label, "Model") && !open) {  // once open, its items note themselves
            model_items_.clear();
            model_items_["Model"] = {a.x, a.y, b.x - a.x, b.y - a.y};
        }
    };
    for (size_t i = 0; i < in_bar; ++i) {
        const bool open = ImGui::BeginMenu(menus[i].label);
        note(menus[i].label, false, open);
        if (open) {
            menus[i].items();
            ImGui::EndMenu();
        }
    }
    if (in_bar < menus.size()) {
        const bool open = ImGui::BeginMenu(kMoreMenu);
        note(kMoreMenu, false, open);
        if (open) {
            for (size_t i = in_bar; i < menus.size(); ++i) {
                const bool sub = ImGui::BeginMenu(menus[i].label);
                note(menus[i].label, true, sub);
                if (sub) {
                    menus[i].items();
                    ImGui::EndMenu();
                }
            }
            ImGui::EndMenu();
        } else {
            for (size_t i = in_bar; i < menus.size(); ++i) menus_.push_back({menus[i].label, Rect{}, true, false});
        }
    }
    {
        PanelContext pc = app.panel_context();
        lecture_panel.light_strip(pc);  // Light 0 1 ... 7 at the right end
    }
    ImGui::EndMainMenuBar();
}

}  // namespace gt::ui
