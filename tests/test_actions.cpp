// test_actions.cpp: the one table of actions (ui/shell/actions.h) is what the menus, the keys
// and the F1 list are drawn from, so they cannot disagree: no two actions share a key in a
// tutor; every key a row has is in the F1 list with its text, and the F1 window draws that list;
// every item the menu bar draws is a row of the table (with the row's label and key) or an
// item of one of its lists, and every row placed in a menu is drawn there; the GLFW mapping
// (app/glfw_keys.cpp) reaches every row's keys; and pressing a row's key does exactly what
// clicking its menu item does, compared on the whole visible state of two fresh tutors
// (offscreen, tests/ui_harness.h).
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <nlohmann/json.hpp>

#include "core/lessons/lesson.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "test_lesson_data.h"
#include "ui_harness.h"

// The GLFW mapping belongs to the executables (app/), which the tests do not link: its one file
// is compiled here (it needs GLFW's header only, for the key codes).
#include "app/glfw_keys.cpp"

using namespace gt;
using namespace gt::test;
using nlohmann::json;

namespace {

constexpr Tutor kTutors[] = {Tutor::LightMaterial, Tutor::LightPosition};

// GLFW's code for a key as the table names it (-1: Alt alone, which AltTap reports).
int glfw_key_of(int k) {
    if (k >= 'a' && k <= 'z') return GLFW_KEY_A + (k - 'a');
    if (k >= '0' && k <= '9') return GLFW_KEY_0 + (k - '0');
    if (k >= ui::kKeyF1 && k <= ui::kKeyF12) return GLFW_KEY_F1 + (k - ui::kKeyF1);
    switch (k) {
    case ui::kKeyEscape: return GLFW_KEY_ESCAPE;
    case ui::kKeyEnter: return GLFW_KEY_ENTER;
    case ui::kKeySpace: return GLFW_KEY_SPACE;
    case ui::kKeyTab: return GLFW_KEY_TAB;
    case ui::kKeyUp: return GLFW_KEY_UP;
    case ui::kKeyDown: return GLFW_KEY_DOWN;
    case ui::kKeyPageUp: return GLFW_KEY_PAGE_UP;
    case ui::kKeyPageDown: return GLFW_KEY_PAGE_DOWN;
    default: return -1;
    }
}
int glfw_mods_of(int m) {
    return (m & ui::kShift ? GLFW_MOD_SHIFT : 0) | (m & ui::kCtrl ? GLFW_MOD_CONTROL : 0) | (m & ui::kAlt ? GLFW_MOD_ALT : 0);
}

bool has_place_in(const ui::Action& a, const std::string& menu) {
    for (const ui::Place& p : a.places)
        if (menu == p.menu) return true;
    return false;
}

bool menu_has_list(const std::string& menu) {
    for (const ui::MenuList& l : ui::menu_lists())
        if (menu == l.menu) return true;
    return false;
}

// What a student could see change: the scene, the page, the panels, the dialogs, the requests
// to the platform, the clipboard.
json visible_state(UiHarness& ui) {
    ui::TutorApp& app = ui.app();
    const ui::Requests rq = app.take_requests();
    const ui::TutorState& ts = app.active();
    const char* clip = ImGui::GetClipboardText();
    json j;
    j["scene"] = json::parse(scene_to_json(ts.scene()));
    j["tutor"] = tutor_name(app.tutor());
    j["page"] = page_title(ts.page);
    j["lecture"] = app.lecture();
    j["light"] = ts.light;
    j["undo"] = {ts.editor.undo_depth(), ts.editor.undo_label(), ts.editor.can_redo(), ts.editor.redo_label()};
    j["dialog"] = {app.dialog_name(), app.files().asking()};
    j["requests"] = {rq.quit, rq.toggle_fullscreen};
    j["panels"] = {app.shortcuts().open, app.lecture_panel().panel_open, app.lecture_panel().shader_open,
                   app.lecture_panel().animating(), app.inspector().mode};
    j["lesson"] = {app.lesson_panel().is_open(), app.lesson_panel().step(), app.lesson_panel().panel_open};
    j["model_in_world"] = ts.show_model_in_world;
    j["status"] = app.status();
    j["clipboard"] = clip ? clip : "";
    return j;
}

ui::AppOptions options_for(ui::Key id) {
    ui::AppOptions o;
    const bool lesson_row = id == ui::Key::PageUp || id == ui::Key::PageDown || id == ui::Key::LessonPanelToggle ||
                            id == ui::Key::LessonReset || id == ui::Key::LessonCheck || id == ui::Key::LessonClose ||
                            id == ui::Key::LessonSaveAnswers;
    if (lesson_row) o.lesson = LessonOpen{parse_lesson(kTestLesson, "test-lesson.json"), 2};
    return o;
}

// The same start for the key and the click, from which the row has something to do.
void set_up(UiHarness& ui, const ui::Action& a, Tutor t) {
    ui::TutorApp& app = ui.app();
    app.set_tutor(t);
    ui.frames(2);
    if (app.lesson_panel().is_open()) return;  // the lesson's step is the start
    // An edit on every page (something to undo and to reset).
    app.active().editor.set(*find_param("lights[0].position"), 0, 1.5f);
    if (a.id == ui::Key::Redo) app.undo(false);
    if (a.id == ui::Key::Light0) app.key(ui::Key::Light1);
    // A page row starts from another page, one that is not a whole program's.
    for (const ui::Place& p : a.places)
        if (!std::strcmp(p.menu, "Page")) {
            for (ui::Page pg : ui::tutor_pages(t))
                if (!ui::is_whole_program(pg) && page_title(pg) != a.name) {
                    app.set_page(pg);
                    break;
                }
            if (!ui::is_whole_program(app.active().page)) break;
            app.set_page(ui::Page::AllCode);  // lightposition's page itself: from All code
        }
    ui.frames(3);
}

const ui::MenuBar::MenuRect& menu_rect(UiHarness& ui, const std::string& label) {
    for (const ui::MenuBar::MenuRect& m : ui.app().menu_bar().menus())
        if (m.label == label) return m;
    throw std::runtime_error("no menu " + label);
}

// Opens a menu of the bar (through "More" when it is folded there).
void open_menu(UiHarness& ui, const std::string& label) {
    if (menu_rect(ui, label).folded) {
        ui.click(UiHarness::centre(menu_rect(ui, ui::MenuBar::kMoreMenu).rect));
        ui.frames(2);
        ui.move(UiHarness::centre(menu_rect(ui, label).rect));
    } else {
        ui.click(UiHarness::centre(menu_rect(ui, label).rect));
    }
    ui.frames(2);
    ASSERT_TRUE(menu_rect(ui, label).open) << label;
}

const ui::MenuItemDrawn* drawn_item(UiHarness& ui, ui::Key id) {
    for (const ui::MenuItemDrawn& d : ui.app().menu_bar().items())
        if (d.action == id) return &d;
    return nullptr;
}

// The state after pressing `chord` (through GLFW's mapping and TutorApp::key).
json by_key(const ui::Action& a, Tutor t, const ui::Chord& chord, json* before) {
    UiHarness ui(1280, 800, options_for(a.id));
    set_up(ui, a, t);
    *before = visible_state(ui);
    const std::optional<ui::Key> k = tutor_key(glfw_key_of(chord.key), GLFW_PRESS, glfw_mods_of(chord.mods));
    EXPECT_TRUE(k) << a.name;
    if (k) ui.app().key(*k);
    ui.frames(3);
    return visible_state(ui);
}

// The state after clicking the row's menu item (for a submenu row: the choice after the one
// checked, which is what its key steps to).
json by_click(const ui::Action& a, Tutor t) {
    UiHarness ui(1280, 800, options_for(a.id));
    set_up(ui, a, t);
    (void)visible_state(ui);  // the same requests taken as by_key's
    open_menu(ui, a.places.front().menu);
    const ui::MenuItemDrawn* item = drawn_item(ui, a.id);
    EXPECT_TRUE(item) << a.name << " is not in its menu";
    if (!item) return {};
    EXPECT_TRUE(item->enabled) << a.name;
    if (a.kind == ui::ActionKind::Submenu) {
        const std::string sub = item->menu + "/" + item->label;
        ui.move(UiHarness::centre(item->rect));
        ui.frames(3);
        std::vector<ui::MenuItemDrawn> choices;
        for (const ui::MenuItemDrawn& d : ui.app().menu_bar().items())
            if (d.menu == sub) choices.push_back(d);
        EXPECT_GE(choices.size(), 2u) << sub;
        size_t checked = 0;
        for (size_t i = 0; i < choices.size(); ++i)
            if (choices[i].checked) checked = i;
        const ui::Rect r = choices[(checked + 1) % choices.size()].rect;
        // Along the submenu's row first, so that the pointer does not cross another item.
        ui.move(ImVec2(r.x + 4, UiHarness::centre(item->rect).y));
        ui.click(UiHarness::centre(r));
    } else {
        ui.click(UiHarness::centre(item->rect));
    }
    ui.frames(3);
    return visible_state(ui);
}

}  // namespace

TEST(Actions, NoTwoActionsShareAKeyInATutor) {
    for (Tutor t : kTutors) {
        std::vector<std::pair<ui::Chord, const ui::Action*>> seen;
        for (const ui::Action& a : ui::actions()) {
            if (!ui::in(a.tutors, t) || !ui::in(a.key_in, t)) continue;
            for (const ui::Chord& c : a.keys) {
                for (const auto& [c2, other] : seen)
                    EXPECT_FALSE(c == c2) << ui::chord_text(c) << " is both " << other->name << " and " << a.name << " in "
                                          << tutor_name(t);
                seen.emplace_back(c, &a);
            }
        }
        EXPECT_GT(seen.size(), 40u);
    }
    // Every row runs something, names a menu of the bar where it is placed, and is found by its id.
    for (const ui::Action& a : ui::actions()) {
        EXPECT_TRUE(a.run) << a.name;
        EXPECT_EQ(ui::find_action(a.id), &a) << a.name;
        for (const ui::Place& p : a.places) {
            const auto& menus = ui::top_menus();
            EXPECT_TRUE(std::any_of(menus.begin(), menus.end(), [&](const char* m) { return !std::strcmp(m, p.menu); }))
                << a.name << " in " << p.menu;
        }
        if (a.kind == ui::ActionKind::Submenu) {
            EXPECT_TRUE(a.items) << a.name;
        }
    }
}

TEST(Actions, EveryKeyIsInTheF1ListWithItsTextAndTheWindowDrawsThatList) {
    const std::vector<ui::ShortcutLine> lines = ui::shortcut_lines();
    for (const ui::Action& a : ui::actions()) {
        if (a.keys.empty()) continue;
        const auto line = std::find_if(lines.begin(), lines.end(), [&](const ui::ShortcutLine& l) {
            return std::find(l.actions.begin(), l.actions.end(), a.id) != l.actions.end();
        });
        ASSERT_NE(line, lines.end()) << a.name << " is not in the F1 list";
        for (const ui::Chord& c : a.keys)
            EXPECT_NE(line->keys.find(ui::chord_text(c)), std::string::npos)
                << a.name << ": " << ui::chord_text(c) << " not in \"" << line->keys << "\"";
        EXPECT_NE(line->what.find(a.f1.empty() ? a.name : a.f1), std::string::npos) << a.name;
    }
    // The familiar texts, as the menus print them.
    EXPECT_EQ(ui::chord_text({'z', ui::kCtrl | ui::kShift}), "Ctrl+Shift+Z");
    EXPECT_EQ(ui::chord_text({'r', ui::kShift}), "Shift+R");
    EXPECT_EQ(ui::chord_text({'m', 0}), "m");
    EXPECT_EQ(ui::chord_text({ui::kKeyF1 + 4, 0}), "F5");
    EXPECT_EQ(ui::chord_text({ui::kKeyEscape, 0}), "Esc");
    // F1 draws exactly these lines.
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::Help);
    ui.frames(3);
    const std::vector<ui::ShortcutLine>& drawn = ui.app().shortcuts().drawn();
    ASSERT_EQ(drawn.size(), lines.size());
    for (size_t i = 0; i < lines.size(); ++i) {
        EXPECT_EQ(drawn[i].keys, lines[i].keys);
        EXPECT_EQ(drawn[i].what, lines[i].what);
    }
}

TEST(Actions, EveryMenuItemTheBarDrawsIsARowOrAListsItem) {
    for (Tutor t : kTutors) {
        UiHarness ui(1280, 800);
        ui.app().set_tutor(t);
        ui.frames(3);
        for (const char* menu : ui::top_menus()) {
            open_menu(ui, menu);
            std::set<ui::Key> drawn;
            for (const ui::MenuItemDrawn& d : ui.app().menu_bar().items()) {
                if (d.menu == "tutors") continue;  // the two tabs before the menus
                if (!d.action) {
                    // A list's item (a material, a model), a widget (a light's switch), or a
                    // submenu of lists (Scene preset) and its items.
                    EXPECT_TRUE(menu_has_list(d.menu) || d.menu.find('/') != std::string::npos ||
                                d.label.rfind("glEnable(GL_LIGHT", 0) == 0 || menu_has_list(menu))
                        << d.label << " in " << d.menu << " is neither a row nor a list's";
                    continue;
                }
                const ui::Action* a = ui::find_action(*d.action);
                ASSERT_TRUE(a) << d.label;
                drawn.insert(a->id);
                EXPECT_EQ(d.menu, menu) << a->name;
                EXPECT_TRUE(has_place_in(*a, menu)) << a->name << " drawn in " << menu;
                EXPECT_TRUE(ui::in(a->tutors, t)) << a->name << " in " << tutor_name(t);
                ui::ActionContext c = ui.app().action_context();
                const std::string label = a->label ? a->label(c) : a->name;
                const std::string key = !a->keys.empty() && ui::in(a->key_in, t) ? ui::chord_text(a->keys.front()) : "";
                if (a->kind == ui::ActionKind::Submenu)
                    EXPECT_EQ(d.label, label + " (" + key + ")");
                else
                    EXPECT_EQ(d.label, label);
                EXPECT_EQ(d.shortcut, key) << a->name;
            }
            // And every row placed in this menu (for this tutor) is drawn there.
            for (const ui::Action& a : ui::actions()) {
                if (has_place_in(a, menu) && ui::in(a.tutors, t)) {
                    EXPECT_TRUE(drawn.count(a.id)) << a.name << " is not drawn in " << menu << " (" << tutor_name(t) << ")";
                }
            }
            ui.click(UiHarness::centre(menu_rect(ui, menu).rect));  // closed again
            ui.frames(2);
        }
    }
}

TEST(Actions, TheGlfwMappingReachesEveryRowsKeys) {
    for (const ui::Action& a : ui::actions())
        for (const ui::Chord& c : a.keys) {
            if (c.key == ui::kKeyAlt) continue;  // AltTap's, below
            const int key = glfw_key_of(c.key), mods = glfw_mods_of(c.mods);
            ASSERT_GE(key, 0) << ui::chord_text(c);
            EXPECT_EQ(glfw_chord(key, mods), c) << ui::chord_text(c);
            const std::optional<ui::Key> k = tutor_key(key, GLFW_PRESS, mods);
            ASSERT_TRUE(k) << ui::chord_text(c);
            for (Tutor t : kTutors) {
                if (ui::in(a.tutors, t) && ui::in(a.key_in, t)) {
                    EXPECT_EQ(ui::action_in(*k, t), &a) << ui::chord_text(c) << " in " << tutor_name(t);
                }
            }
            // Held, it repeats only a row that repeats (undo, the arrows, Tab).
            EXPECT_EQ(tutor_key(key, GLFW_REPEAT, mods).has_value(), a.repeats) << a.name;
        }
    // The keypad's digits select lights too; Shift+m is m; Super is the desktop's.
    EXPECT_EQ(tutor_key(GLFW_KEY_KP_3, GLFW_PRESS, 0), ui::Key::Light3);
    EXPECT_EQ(tutor_key(GLFW_KEY_M, GLFW_PRESS, GLFW_MOD_SHIFT), ui::Key::M);
    EXPECT_FALSE(tutor_key(GLFW_KEY_M, GLFW_PRESS, GLFW_MOD_SUPER));
    EXPECT_FALSE(tutor_key(GLFW_KEY_M, GLFW_PRESS, GLFW_MOD_ALT));
    EXPECT_FALSE(tutor_key(GLFW_KEY_M, GLFW_RELEASE, 0));
    // Alt alone is a tap; Alt with a key between is a chord.
    AltTap tap;
    EXPECT_FALSE(tap.on_key(GLFW_KEY_LEFT_ALT, GLFW_PRESS));
    EXPECT_TRUE(tap.on_key(GLFW_KEY_LEFT_ALT, GLFW_RELEASE));
    EXPECT_FALSE(tap.on_key(GLFW_KEY_LEFT_ALT, GLFW_PRESS));
    EXPECT_FALSE(tap.on_key(GLFW_KEY_UP, GLFW_PRESS));
    EXPECT_FALSE(tap.on_key(GLFW_KEY_LEFT_ALT, GLFW_RELEASE));
}

TEST(Actions, PressingARowsKeyDoesWhatClickingItsMenuItemDoes) {
    int compared = 0;
    for (Tutor t : kTutors)
        for (const ui::Action& a : ui::actions()) {
            if (a.places.empty() || a.keys.empty() || !ui::in(a.tutors, t) || !ui::in(a.key_in, t)) continue;
            // lightposition: the rows that are its own, or mean something else there.
            if (t == Tutor::LightPosition && a.tutors == ui::kBothTutors && a.key_in == ui::kBothTutors &&
                a.id != ui::Key::C && a.id != ui::Key::V && a.id != ui::Key::H)
                continue;
            SCOPED_TRACE(a.name + " in " + tutor_name(t));
            json before;
            const json key = by_key(a, t, a.keys.front(), &before);
            const json click = by_click(a, t);
            EXPECT_EQ(key, click);
            EXPECT_NE(key, before) << "the action did nothing to compare";
            ++compared;
        }
    EXPECT_GE(compared, 40);
}
