// actions.cpp: the table of actions (see actions.h) and the lookups the keys and the F1 list
// make in it. The menus' lists are drawn in menu_lists.cpp.
#include "ui/shell/actions.h"

#include <imgui.h>

#include <cctype>
#include <map>

#include "core/state/params.h"
#include "ui/command_window.h"
#include "ui/authoring/authoring_panel.h"
#include "ui/escape_order.h"
#include "ui/inspector_panel.h"
#include "ui/lessons/lesson_panel.h"
#include "ui/shell/keyboard_walk.h"
#include "ui/shell/menu_bar.h"
#include "ui/shell/menu_lists.h"
#include "ui/tutor_app.h"
#include "ui/ui_params.h"

namespace gt::ui {

namespace {

Chord key(int k, int mods = 0) { return {k, mods}; }

Action row(Key id, std::string name, std::vector<Chord> keys = {}, std::vector<Place> places = {},
           Tutors tutors = kBothTutors) {
    Action a;
    a.id = id;
    a.name = std::move(name);
    a.keys = std::move(keys);
    a.places = std::move(places);
    a.tutors = tutors;
    return a;
}
bool popup_open() { return ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId); }

// c, v and h: the whole program's pages, and back to the page before.
void whole_page(ActionContext& c, Page whole) {
    if (c.ts.page == whole)
        c.host.set_page(is_whole_program(c.ts.page_before_all_code) ? tutor_pages(c.tutor).front()
                                                                    : c.ts.page_before_all_code);
    else
        c.host.set_page(whole);
}

Action page_row(Key id, Page p, std::vector<Chord> keys, int order, Tutors tutors) {
    Action a = row(id, page_title(p), std::move(keys), {{"Page", order}}, tutors);
    if (p == Page::Shader) a.f1 = "your own GLSL (Ctrl+Enter: compile now); and back";
    if (p == Page::AllCode) a.f1 = "all the code, in the order it runs; and back";
    a.checked = [p](const ActionContext& c) { return c.ts.page == p; };
    if (is_whole_program(p))
        a.run = [p](ActionContext& c) { whole_page(c, p); };
    else
        a.run = [p](ActionContext& c) { c.host.set_page(p); };
    return a;
}

// One of the lecture panel's keys (ui/lecture_panel.h): the panel keeps their meaning.
std::function<void(ActionContext&)> lecture_key(Key k) {
    return [k](ActionContext& c) { c.lecture_panel.key(k, c.panel); };
}

bool focus_editable(const ActionContext& c) {
    const FocusKind k = c.command.focus_kind();
    return (k == FocusKind::Number || k == FocusKind::Toggle) && !c.command.dragging() && !c.command.picking_colour();
}

Action step_row(Key id, const char* name, std::vector<Chord> keys, float steps, const char* f1) {
    Action a = row(id, name, std::move(keys));
    a.repeats = true;
    a.f1 = f1;
    a.enabled = focus_editable;
    a.run = [steps](ActionContext& c) { c.command.step_focused(c.ts.editor, steps); };
    return a;
}

std::vector<Action> build_table() {
    std::vector<Action> t;
    const auto add = [&](Action a) -> Action& { return t.emplace_back(std::move(a)); };
    // ---- File ----
    // Rows side by side with the same f1 words share one line of the F1 list.
    const auto f1 = [](Action& a, const char* words) -> Action& {
        a.f1 = words;
        return a;
    };
    f1(add(row(Key::OpenFile, "Open session or state...", {key('o', kCtrl)}, {{"File", 10}})),
       "open a session or state file / save the session")
        .run = [](ActionContext& c) { c.host.ask_file_to_open(); };
    f1(add(row(Key::SaveSession, "Save session", {key('s', kCtrl)}, {{"File", 20}})),
       "open a session or state file / save the session")
        .run = [](ActionContext& c) { c.host.save_session(); };
    add(row(Key::SaveSessionAs, "Save session as...", {}, {{"File", 30}})).run =
        [](ActionContext& c) { c.host.open_dialog(FileDialog::SaveSession); };
    add(row(Key::OpenObj, "Open OBJ...", {}, {{"File", 40, true}, {"Model", 90}})).run =
        [](ActionContext& c) { c.host.ask_obj_to_open(); };
    f1(add(row(Key::SaveScreenPng, "Save screen view as PNG...", {key(kKeyF12)}, {{"File", 50, true}})),
       "save the screen view / the whole window as PNG")
        .run = [](ActionContext& c) { c.host.open_dialog(FileDialog::ScreenPng); };
    f1(add(row(Key::SaveWindowPng, "Save window as PNG...", {key(kKeyF12, kShift)}, {{"File", 60}})),
       "save the screen view / the whole window as PNG")
        .run = [](ActionContext& c) { c.host.open_dialog(FileDialog::WindowPng); };
    f1(add(row(Key::R, "Reset this page", {key('r')}, {{"File", 70, true}})), "reset the page / the whole tutor").run =
        [](ActionContext& c) { c.host.reset_page(); };
    f1(add(row(Key::ResetAll, "Reset everything", {key('r', kShift)}, {{"File", 80}})), "reset the page / the whole tutor")
        .run = [](ActionContext& c) { c.host.reset_all(); };
    add(row(Key::Quit, "Quit", {key('q', kCtrl)}, {{"File", 90, true}})).run = [](ActionContext& c) { c.requests.quit = true; };

    // ---- Edit, Export ----
    {
        Action& a = add(row(Key::Undo, "Undo", {key('z', kCtrl)}, {{"Edit", 10}}));
        a.repeats = true;
        a.f1 = "undo / redo";
        a.label = [](const ActionContext& c) { return "Undo " + c.authoring.undo_label(c.ts); };
        // An open step (the orbit running) is one to take back too: undo ends it first. While
        // a lesson is written, its changes are steps of the same history.
        a.enabled = [](const ActionContext& c) {
            return c.ts.editor.can_undo() || c.ts.editor.in_transaction() ||
                   (c.authoring.authoring() && !c.authoring.trying() && c.authoring.authoring()->can_undo(c.ts.editor));
        };
        a.run = [](ActionContext& c) { c.host.undo(false); };
    }
    {
        Action& a = add(row(Key::Redo, "Redo", {key('y', kCtrl), key('z', kCtrl | kShift)}, {{"Edit", 20}}));
        a.repeats = true;
        a.f1 = "undo / redo";
        a.label = [](const ActionContext& c) { return "Redo " + c.authoring.redo_label(c.ts); };
        a.enabled = [](const ActionContext& c) {
            return c.ts.editor.can_redo() ||
                   (c.authoring.authoring() && !c.authoring.trying() && c.authoring.authoring()->can_redo(c.ts.editor));
        };
        a.run = [](ActionContext& c) { c.host.undo(true); };
    }
    f1(add(row(Key::CopyCode, "Copy code", {key('c', kCtrl)}, {{"Export", 10}})), "copy the code / export a .c file").run =
        [](ActionContext& c) { c.host.copy_code(); };
    f1(add(row(Key::ExportCode, "Export C file...", {key('e', kCtrl)}, {{"Export", 20}})), "copy the code / export a .c file")
        .run = [](ActionContext& c) { c.host.open_dialog(FileDialog::Export); };
    {
        // The web page's: an address that opens this state and lesson step (app/web/lesson_site.h).
        Action& a = add(row(Key::CopyLink, "Copy link", {}, {{"Export", 30, true}}));
        a.enabled = [](const ActionContext& c) { return static_cast<bool>(c.host.copy_link); };
        a.run = [](ActionContext& c) { c.host.copy_link(); };
    }

    // ---- Page (in tutor_pages' order) ----
    for (const Action& a : {page_row(Key::M, Page::Material, {key('m')}, 10, kLightMaterial),
                      page_row(Key::L, Page::LightModel, {key('l')}, 20, kLightMaterial),
                      page_row(Key::S, Page::Spotlight, {key('s')}, 30, kLightMaterial)})
        f1(add(a), "pages: material, light model, spotlight");
    add(page_row(Key::PositionPage, Page::Position, {}, 35, kLightPosition));
    add(page_row(Key::C, Page::AllCode, {key('c')}, 40, kBothTutors));
    add(page_row(Key::V, Page::ShaderVersion, {key('v')}, 50, kBothTutors)).f1 =
        "the same code in OpenGL 3.3 core and GLSL; and back";
    add(page_row(Key::H, Page::Shader, {key('h')}, 60, kBothTutors));
    {
        // The lesson of lightposition: the same numbers, given before gluLookAt, are in eye
        // coordinates and the light moves with the eye.
        Action& a = add(row(Key::SwapLightSpace, "Swap gluLookAt and glLightfv: the light moves with the eye", {key('s')}, {},
                         kLightPosition));
        a.run = [](ActionContext& c) {
            c.command.cancel(c.ts.editor);
            const LightSpace next = c.ts.scene().light_space == LightSpace::World ? LightSpace::Eye : LightSpace::World;
            c.ts.editor.set(param("light_space"), 0, static_cast<float>(next));
        };
    }
    add(row(Key::T, "The other tutor", {key('t')})).run = [](ActionContext& c) {
        c.host.set_tutor(c.tutor == Tutor::LightMaterial ? Tutor::LightPosition : Tutor::LightMaterial);
    };

    // ---- Lights ----
    for (int i = 0; i < kMaxLights; ++i) {
        const Key id = static_cast<Key>(static_cast<int>(Key::Light0) + i);
        Action& a = add(row(id, "GL_LIGHT" + std::to_string(i), {key('0' + i)}, {{"Lights", 10 + i}}));
        a.f1 = "select GL_LIGHT0 .. GL_LIGHT7";
        a.checked = [i](const ActionContext& c) { return c.ts.light == i; };
        a.run = lecture_key(id);
        a.before = [i](ActionContext& c, MenuWriter& w) { light_switch(c, w, i); };
    }
    {
        Action& a = add(row(Key::Animate, "Orbit the selected light", {key('a')}, {{"Lights", 100, true}}));
        a.checked = [](const ActionContext& c) { return c.lecture_panel.animating(); };
        a.run = lecture_key(Key::Animate);
    }

    // ---- Lecture ----
    {
        Action& a = add(row(Key::Flat, "Flat shading (GL_FLAT)", {key('f')}, {{"Lecture", 20, true}}));
        a.checked = [](const ActionContext& c) { return c.ts.scene().shade_model == ShadeModel::Flat; };
        a.run = lecture_key(Key::Flat);
    }
    {
        Action& a = add(row(Key::Wireframe, "Polygons", {key('w')}, {{"Lecture", 30}}));
        a.kind = ActionKind::Submenu;
        a.f1 = "polygons: fill, wireframe, both, in turn";
        a.run = lecture_key(Key::Wireframe);
        a.items = polygon_choices;
    }
    {
        Action& a = add(row(Key::Shading, "Shading", {key('p')}, {{"Lecture", 40}}));
        a.kind = ActionKind::Submenu;
        a.f1 = "Gouraud, Phong, split Gouraud | Phong";
        a.run = lecture_key(Key::Shading);
        a.items = shading_choices;
    }
    {
        Action& a = add(row(Key::Normalize, "glEnable(GL_NORMALIZE)", {}, {{"Lecture", 70}}));
        a.checked = [](const ActionContext& c) { return c.ts.scene().normalize; };
        a.run = [](ActionContext& c) { c.lecture_panel.set_normalize(c.panel, !c.ts.scene().normalize); };
    }
    {
        Action& a = add(row(Key::Inspector, "Inspect a pixel on click", {key('i')}, {{"Lecture", 90, true}}));
        a.f1 = "inspector mode: a click inspects a pixel";
        a.checked = [](const ActionContext& c) { return c.inspector.mode; };
        a.run = [](ActionContext& c) { c.inspector.key(Key::Inspector); };
    }
    {
        Action& a = add(row(Key::Shader, "Shader source", {key('g')}, {{"Lecture", 100}}));
        a.checked = [](const ActionContext& c) { return c.lecture_panel.shader_open; };
        a.run = lecture_key(Key::Shader);
    }
    {
        Action& a = add(row(Key::LecturePanel, "Lecture panel", {key(kKeyF1 + 5)}, {{"Lecture", 110}}));
        a.checked = [](const ActionContext& c) { return c.lecture_panel.panel_open; };
        a.run = lecture_key(Key::LecturePanel);
    }

    // ---- Lesson ----
    const auto lesson_open = [](const ActionContext& c) { return c.lesson.is_open(); };
    add(row(Key::OpenLesson, "Open lesson...", {}, {{"Lesson", 20}})).run =
        [](ActionContext& c) { c.host.open_dialog(FileDialog::OpenLesson); };
    {
        Action& a = add(row(Key::LessonPanelToggle, "Lesson panel", {}, {{"Lesson", 30, true}}));
        a.enabled = lesson_open;
        a.checked = [](const ActionContext& c) { return c.lesson.panel_open && c.lesson.is_open(); };
        a.run = [](ActionContext& c) { c.lesson.panel_open = !c.lesson.panel_open; };
    }
    {
        Action& a = add(row(Key::PageDown, "Next step", {key(kKeyPageDown)}, {{"Lesson", 40}}));
        a.f1 = "a lesson's next / previous step";
        a.enabled = [](const ActionContext& c) { return c.lesson.is_open() && c.lesson.step() < c.lesson.steps(); };
        a.run = [](ActionContext& c) { c.lesson.key(Key::PageDown, c.panel); };
    }
    {
        Action& a = add(row(Key::PageUp, "Previous step", {key(kKeyPageUp)}, {{"Lesson", 50}}));
        a.f1 = "a lesson's next / previous step";
        a.enabled = [](const ActionContext& c) { return c.lesson.is_open() && c.lesson.step() > 1; };
        a.run = [](ActionContext& c) { c.lesson.key(Key::PageUp, c.panel); };
    }
    {
        Action& a = add(row(Key::LessonReset, "Reset step", {}, {{"Lesson", 60}}));
        a.enabled = lesson_open;
        a.run = [](ActionContext& c) { c.lesson.reset_step(); };
    }
    {
        Action& a = add(row(Key::LessonResetProgress, "Reset progress", {}, {{"Lesson", 65}}));
        a.enabled = lesson_open;
        a.run = [](ActionContext& c) {  // the panel asks first
            c.lesson.panel_open = true;
            c.lesson.ask_reset_progress();
        };
    }
    {
        Action& a = add(row(Key::LessonCheck, "Check", {}, {{"Lesson", 70}}));
        a.enabled = [](const ActionContext& c) { return c.lesson.in_exercise(); };
        a.run = [](ActionContext& c) { c.lesson.check(c.panel); };
    }
    {
        Action& a = add(row(Key::LessonSaveAnswers, "Save answers...", {}, {{"Lesson", 80}}));
        a.enabled = lesson_open;
        a.run = [](ActionContext& c) { c.host.open_dialog(FileDialog::SaveAnswers); };
    }
    {
        Action& a = add(row(Key::LessonClose, "Close lesson", {}, {{"Lesson", 90}}));
        a.enabled = lesson_open;
        a.run = [](ActionContext& c) { c.lesson.close(); };
    }

    // ---- Lesson: writing one (ui/authoring/authoring_panel.h) ----
    const auto writing = [](const ActionContext& c) { return c.authoring.shown() && !c.authoring.trying(); };
    add(row(Key::AuthorNew, "New lesson", {}, {{"Lesson", 100, true}})).run = [](ActionContext& c) {
        c.authoring.back();  // from a Try it first
        c.lesson.close();
        c.authoring.start_new();
    };
    {
        Action& a = add(row(Key::AuthorEditOpen, "Edit this lesson", {}, {{"Lesson", 110}}));
        a.enabled = [](const ActionContext& c) { return c.lesson.is_open() && !c.authoring.trying(); };
        a.run = [](ActionContext& c) { c.authoring.edit_open_lesson(); };
    }
    add(row(Key::AuthorEditFile, "Edit lesson...", {}, {{"Lesson", 120}})).run = [](ActionContext& c) {
        c.host.open_dialog(FileDialog::EditLesson);
    };
    {
        Action& a = add(row(Key::AuthorAddStep, "Add step", {}, {{"Lesson", 130}}));
        a.enabled = writing;
        a.run = [](ActionContext& c) { c.authoring.add_step(); };
    }
    {
        Action& a = add(row(Key::AuthorAddExercise, "Add exercise here", {}, {{"Lesson", 140}}));
        a.enabled = writing;
        a.run = [](ActionContext& c) { c.authoring.add_exercise(); };
    }
    {
        Action& a = add(row(Key::AuthorSetTarget, "Set target here", {}, {{"Lesson", 150}}));
        a.enabled = [writing](const ActionContext& c) { return writing(c) && c.authoring.authoring()->selected_step(); };
        a.run = [](ActionContext& c) { c.authoring.set_target(); };
    }
    {
        Action& a = add(row(Key::AuthorTry, "Try it", {}, {{"Lesson", 160}}));
        a.enabled = [](const ActionContext& c) {
            return c.authoring.shown() && (c.authoring.trying() || c.authoring.authoring()->selected_step());
        };
        a.checked = [](const ActionContext& c) { return c.authoring.trying(); };
        a.run = [](ActionContext& c) {
            if (c.authoring.trying()) c.authoring.back();
            else c.authoring.try_step();
        };
    }
    {
        Action& a = add(row(Key::AuthorSave, "Save lesson...", {}, {{"Lesson", 170}}));
        a.enabled = [writing](const ActionContext& c) { return writing(c) && !c.authoring.authoring()->draft().steps.empty(); };
        a.run = [](ActionContext& c) { c.host.open_dialog(FileDialog::SaveLesson); };
    }
    {
        Action& a = add(row(Key::AuthorStop, "Stop writing the lesson", {}, {{"Lesson", 180}}));
        a.enabled = [](const ActionContext& c) { return c.authoring.active(); };
        a.run = [](ActionContext& c) { c.authoring.stop(); };
    }

    // ---- View, Help ----
    {
        Action& a = add(row(Key::Lecture, "Lecture mode", {key(kKeyF1 + 4)}, {{"View", 10}}));
        a.f1 = "lecture mode / fullscreen";
        a.checked = [](const ActionContext& c) { return c.lecture; };
        a.run = [](ActionContext& c) { c.host.set_lecture(!c.lecture); };
    }
    f1(add(row(Key::Fullscreen, "Fullscreen", {key(kKeyF1 + 10)}, {{"View", 20}})),
       "lecture mode / fullscreen")
        .run = [](ActionContext& c) { c.requests.toggle_fullscreen = true; };
    {
        Action& a = add(row(Key::ModelInWorld, "Model in world view", {key('m')}, {{"View", 30}}));
        a.key_in = kLightPosition;  // m is lightmaterial's Material page
        a.checked = [](const ActionContext& c) { return c.ts.show_model_in_world; };
        a.run = [](ActionContext& c) { c.ts.show_model_in_world = !c.ts.show_model_in_world; };
    }
    add(row(Key::ResetWorldView, "Reset world view", {}, {{"View", 40}})).run =
        [](ActionContext& c) { c.ts.world_camera = WorldCamera{}; };
    {
        Action& a = add(row(Key::Help, "Keyboard shortcuts", {key(kKeyF1)}, {{"Help", 10}}));
        a.f1 = "this list";
        a.checked = [](const ActionContext& c) { return c.shortcuts_open; };
        a.run = [](ActionContext& c) { c.shortcuts_open = !c.shortcuts_open; };
    }

    // ---- the keyboard alone ----
    {
        Action& a = add(row(Key::MenuBar, "The menu bar from the keyboard", {key(kKeyF1 + 9), key(kKeyAlt)}));
        a.f1 = "the menu bar (arrows walk it, Space opens, Esc leaves)";
        a.run = [](ActionContext& c) {
            c.command.clear_focus();  // the arrows are the menus' now
            c.menu_bar.toggle_keyboard_focus();
        };
    }
    const auto can_focus = [](const ActionContext& c) {
        return c.ts.page != Page::Shader && !popup_open() && !c.menu_bar.keyboard_nav() && !c.command.dragging();
    };
    for (const bool back : {false, true}) {
        Action& a = add(row(back ? Key::FocusPrev : Key::FocusNext, back ? "The previous number" : "The next number",
                            {back ? key(kKeyTab, kShift) : key(kKeyTab)}));
        a.repeats = true;
        a.f1 = "the next / previous number, switch or colour in the code, then the open panels";
        a.enabled = can_focus;
        a.run = [back](ActionContext& c) { c.walk.walk(c.command, back); };
    }
    const char* by_step = "the focused number up / down by its step";
    const char* by_tenth = "... by a tenth of its step";
    const char* by_ten = "... by ten steps";
    add(step_row(Key::StepUp, "Up one step", {key(kKeyUp)}, 1, by_step));
    add(step_row(Key::StepDown, "Down one step", {key(kKeyDown)}, -1, by_step));
    add(step_row(Key::StepUpFine, "Up a tenth of a step", {key(kKeyUp, kShift)}, 0.1f, by_tenth));
    add(step_row(Key::StepDownFine, "Down a tenth of a step", {key(kKeyDown, kShift)}, -0.1f, by_tenth));
    add(step_row(Key::StepUpTen, "Up ten steps", {key(kKeyUp, kCtrl), key(kKeyUp, kAlt)}, 10, by_ten));
    add(step_row(Key::StepDownTen, "Down ten steps", {key(kKeyDown, kCtrl), key(kKeyDown, kAlt)}, -10, by_ten));
    {
        Action& a = add(row(Key::TypeValue, "Type the focused number", {key(kKeyEnter)}));
        a.f1 = "type the focused number (Enter: set, Esc: cancel)";
        a.enabled = [](const ActionContext& c) { return c.command.focus_kind() != FocusKind::None && !c.command.dragging(); };
        a.run = [](ActionContext& c) { c.command.activate_focused(c.ts.editor, true); };
    }
    {
        Action& a = add(row(Key::Toggle, "Toggle the focused switch", {key(kKeySpace)}));
        a.f1 = "toggle the focused GL_TRUE / GL_FALSE; a colour: its picker";
        a.enabled = [](const ActionContext& c) {
            const FocusKind k = c.command.focus_kind();
            return (k == FocusKind::Toggle || k == FocusKind::Swatch) && !c.command.dragging();
        };
        a.run = [](ActionContext& c) { c.command.activate_focused(c.ts.editor, false); };
    }
    {
        Action& a = add(row(Key::Escape, "Close what is in front", {key(kKeyEscape)}));
        a.f1 = "leave the focus, close the panel in front; with none: quit";
        a.run = [](ActionContext& c) {
            // A dialog, a popup, the colour picker or the menu bar's keyboard walk is in front of
            // every panel: Esc is theirs (ImGui sees the key too) and does not quit.
            if (c.command.picking_colour() || c.dialog_asking || popup_open() || c.menu_bar.keyboard_nav()) return;
            // A load in progress is in front of everything else: its progress bar's Cancel.
            if (c.host.cancel_load && c.host.cancel_load()) return;
            if (c.command.has_focus()) {
                c.command.clear_focus();
                return;
            }
            // Then the panel in front, one per press (ui/escape_order.h); quit only with none open.
            InspectorPanel& inspector = c.inspector;
            LecturePanel& lecture = c.lecture_panel;
            bool& help = c.shortcuts_open;
            const bool closed = close_frontmost({
                {"Inspector (i)", inspector.open(), [&] { inspector.close(); }},
                {"Keyboard shortcuts", help, [&] { help = false; }},
                {"Lecture (F6)", lecture.panel_open, [&] { lecture.panel_open = false; }},
                {"###shader", lecture.shader_open, [&] { lecture.shader_open = false; }},
            });
            if (!closed) c.requests.quit = true;
        };
    }
    return t;
}

}  // namespace

std::string chord_text(const Chord& c) {
    std::string s;
    if (c.mods & kCtrl) s += "Ctrl+";
    if (c.mods & kAlt) s += "Alt+";
    if (c.mods & kShift) s += "Shift+";
    if (c.key >= kKeyF1 && c.key <= kKeyF12) return s + "F" + std::to_string(c.key - kKeyF1 + 1);
    switch (c.key) {
    case kKeyEscape: return s + "Esc";
    case kKeyEnter: return s + "Enter";
    case kKeySpace: return s + "Space";
    case kKeyTab: return s + "Tab";
    case kKeyUp: return s + "Up";
    case kKeyDown: return s + "Down";
    case kKeyPageUp: return s + "PageUp";
    case kKeyPageDown: return s + "PageDown";
    case kKeyAlt: return s + "Alt";
    default: break;
    }
    // A letter alone is the letter typed; with a modifier it is named as the key caps print it.
    const char ch = static_cast<char>(c.key);
    return s + static_cast<char>(c.mods ? std::toupper(static_cast<unsigned char>(ch)) : ch);
}

const std::vector<Action>& actions() {
    static const std::vector<Action> table = build_table();
    return table;
}

const std::vector<const char*>& top_menus() {
    static const std::vector<const char*> menus = {"File",   "Edit",    "Export", "Page", "Material", "Model",
                                                   "Lights", "Lecture", "Lesson", "View", "Help"};
    return menus;
}

const std::vector<MenuList>& menu_lists() {
    static const std::vector<MenuList> lists = {
        {"Material", 10, false, material_list},   {"Model", 10, false, model_list},
        {"Lecture", 10, false, scene_preset_list}, {"Lecture", 50, false, light_motion_list},
        {"Lecture", 60, false, terms_list},        {"Lecture", 80, false, scale_list},
        {"Lesson", 10, false, lesson_list},
    };
    return lists;
}

const Action* find_action(Key k) {
    static const std::map<Key, const Action*> by_id = [] {
        std::map<Key, const Action*> m;
        for (const Action& a : actions()) m[a.id] = &a;
        return m;
    }();
    const auto it = by_id.find(k);
    return it == by_id.end() ? nullptr : it->second;
}

const Action* action_for(const Chord& c, Tutor t) {
    for (const Action& a : actions())
        if (in(a.tutors, t) && in(a.key_in, t))
            for (const Chord& k : a.keys)
                if (k == c) return &a;
    return nullptr;
}

std::optional<Key> key_for_chord(const Chord& c) {
    for (const Chord& tried : {c, Chord{c.key, c.mods & ~kShift}}) {
        for (const Action& a : actions())
            for (const Chord& k : a.keys)
                if (k == tried) return a.id;
        if (!(c.mods & kShift)) break;
    }
    return std::nullopt;
}

const Action* action_in(Key k, Tutor t) {
    const Action* a = find_action(k);
    if (!a) return nullptr;
    if (in(a->tutors, t) && (a->keys.empty() || in(a->key_in, t))) return a;
    for (const Chord& c : a->keys)
        if (const Action* b = action_for(c, t)) return b;
    return nullptr;
}

std::string keys_text(const Action& a) {
    std::string s;
    for (const Chord& c : a.keys) s += (s.empty() ? "" : ", ") + chord_text(c);
    return s;
}

bool enabled(const Action& a, const ActionContext& c) {
    return a.run && in(a.tutors, c.tutor) && (!a.enabled || a.enabled(c));
}

bool run(const Action& a, ActionContext& c) {
    if (!enabled(a, c)) return false;
    a.run(c);
    return true;
}

std::vector<ShortcutLine> shortcut_lines() {
    std::vector<ShortcutLine> lines;
    for (const Action& a : actions()) {
        if (a.keys.empty()) continue;
        std::string what = a.f1.empty() ? a.name : a.f1;
        const Tutors only = static_cast<Tutors>(a.tutors & a.key_in);
        if (only == kLightMaterial) what += "  (lightmaterial)";
        if (only == kLightPosition) what += "  (lightposition)";
        // Rows in a row with the same words (the lights, the arrows) share a line.
        if (!a.f1.empty() && !lines.empty() && lines.back().what == what) {
            lines.back().keys += " / " + keys_text(a);
            lines.back().actions.push_back(a.id);
            continue;
        }
        lines.push_back({keys_text(a), what, {a.id}});
    }
    return lines;
}

}  // namespace gt::ui
