// shortcuts.cpp: see shortcuts.h.
#include "shortcuts.h"

#include <imgui.h>

#include "core/state/params.h"
#include "ui/escape_order.h"
#include "ui/tutor_app.h"
#include "ui/ui_params.h"

namespace gt::ui {

void Shortcuts::key(TutorApp& app, Key k) {
    const ImGuiIO& io = ImGui::GetIO();
    CommandWindow& command = app.command_window();
    if (io.WantTextInput || command.typing()) return;  // the key is text for a field
    // While a dialog asks for something, only Esc (which closes it) is not for the dialog.
    if (app.files().asking() && k != Key::Escape) return;
    TutorState& ts = app.active();
    const bool lm = app.tutor() == Tutor::LightMaterial;
    app.more_frames();
    switch (k) {
    case Key::M:
        if (lm)
            app.set_page(Page::Material);
        else
            ts.show_model_in_world = !ts.show_model_in_world;
        break;
    case Key::L:
        if (lm) app.set_page(Page::LightModel);
        break;
    case Key::S:
        if (lm) {
            app.set_page(Page::Spotlight);
        } else {
            // The lesson of lightposition: the same numbers, given before gluLookAt, are in
            // eye coordinates and the light moves with the eye.
            command.cancel(ts.editor);
            const LightSpace next = ts.scene().light_space == LightSpace::World ? LightSpace::Eye : LightSpace::World;
            ts.editor.set(param("light_space"), 0, static_cast<float>(next));
        }
        break;
    case Key::R: app.reset_page(); break;
    case Key::T: app.set_tutor(lm ? Tutor::LightPosition : Tutor::LightMaterial); break;
    case Key::Escape: {
        // A dialog, a popup or the colour picker is in front of every panel: Esc is theirs
        // (ImGui sees the key too) and does not quit.
        if (command.picking_colour() || app.files().asking() || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId))
            break;
        // Then the panel in front, one per press (ui/escape_order.h); quit only with none open.
        InspectorPanel& inspector = app.inspector();
        LecturePanel& lecture = app.lecture_panel();
        const bool closed = close_frontmost({
            {"Inspector (i)", inspector.open(), [&] { inspector.close(); }},
            {"Keyboard shortcuts", open, [&] { open = false; }},
            {"Lecture (F6)", lecture.panel_open, [&] { lecture.panel_open = false; }},
            {"###shader", lecture.shader_open, [&] { lecture.shader_open = false; }},
        });
        if (!closed) app.requests().quit = true;
        break;
    }
    case Key::Lecture: app.set_lecture(!app.lecture()); break;
    case Key::Fullscreen: app.requests().toggle_fullscreen = true; break;
    case Key::Undo: app.undo(false); break;
    case Key::Redo: app.undo(true); break;
    case Key::C:
    case Key::V:
    case Key::H: {
        const Page whole = k == Key::C ? Page::AllCode : k == Key::V ? Page::ShaderVersion : Page::Shader;
        if (ts.page == whole)
            app.set_page(is_whole_program(ts.page_before_all_code) ? tutor_pages(app.tutor()).front()
                                                                   : ts.page_before_all_code);
        else
            app.set_page(whole);
        break;
    }
    case Key::ResetAll: app.reset_all(); break;
    case Key::Help: open = !open; break;
    case Key::SaveSession:
        if (app.session_path().empty())
            app.files().open_dialog(app, FileDialog::SaveSession);  // the first save asks where
        else
            app.save_session(app.session_path());
        break;
    case Key::OpenFile: app.files().ask_for_file_to_open(app); break;
    case Key::CopyCode: app.copy_code(); break;
    case Key::ExportCode: app.files().open_dialog(app, FileDialog::Export); break;
    case Key::SaveScreenPng: app.files().open_dialog(app, FileDialog::ScreenPng); break;
    case Key::SaveWindowPng: app.files().open_dialog(app, FileDialog::WindowPng); break;
    default: {
        PanelContext pc = app.panel_context();  // the lecture's keys (ui/lecture_panel.h)
        if (!app.lesson_panel().key(k, pc) && !app.lecture_panel().key(k, pc)) app.inspector().key(k);
        break;
    }
    }
}

// Every shortcut in one table, over the middle of the window: the help line has room for a few.
void Shortcuts::window() {
    if (!open) return;
    static constexpr const char* kShortcuts[][2] = {
        {"drag a number", "change it (Shift: fine steps)"},
        {"double-click / Ctrl-click", "type a value (Enter: set, Esc: cancel)"},
        {"right-click a colour", "colour picker"},
        {"drag in the screen view", "rotate the model; a click inspects the pixel"},
        {"drag / wheel in the world view", "orbit / zoom"},
        {"m  l  s  c", "lightmaterial pages: material, light model, spotlight, all code"},
        {"v", "the shader version: the same code in OpenGL 3.3 core and GLSL, line by line"},
        {"h", "the Shader page: write your own GLSL (Ctrl+Enter: compile now)"},
        {"s  (lightposition)", "swap gluLookAt and glLightfv: the light moves with the eye"},
        {"m  (lightposition)", "the model in the world view on or off"},
        {"t", "the other tutor"},
        {"r  /  Shift+R", "reset the page / the whole tutor"},
        {"Ctrl+Z  /  Ctrl+Shift+Z, Ctrl+Y", "undo / redo"},
        {"Ctrl+C  /  Ctrl+E", "copy the code / export a .c file"},
        {"Ctrl+S  /  Ctrl+O", "save the session / open a session or state file"},
        {"F12  /  Shift+F12", "save the screen view / the window as PNG"},
        {"0 .. 7", "select a light"},
        {"f  w  p", "flat or smooth, wireframe, Gouraud / Phong / split"},
        {"a  i  g  F6", "orbit the light, inspector mode, shader source, lecture panel"},
        {"F5  /  F11", "lecture mode / fullscreen"},
        {"PageDown  /  PageUp", "a lesson's next / previous step"},
        {"F1  /  Esc", "this list / close it (Esc otherwise quits)"},
    };
    // Centred on the window: the command window alone is too narrow for the table.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x - 16, display.y - 16));
    if (ImGui::Begin("Keyboard shortcuts", &open,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::BeginTable("##shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
            for (const auto& row : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextUnformatted(row[0]);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(row[1]);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace gt::ui
