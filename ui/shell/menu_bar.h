// menu_bar.h: the window's main menu bar: the two tutors as tabs, then the menus of the table
// of actions (ui/shell/actions.h: File, Edit, Export, Page, Material, Model, Lights, Lecture,
// Lesson, View, Help), and the light strip at the right end. Every item is a row of the table
// or an item of one of its lists (ui/shell/menu_lists.h); the bar draws nothing of its own.
// What does not fit in the bar (a small window, the classic tutors' 587x587, lecture fonts)
// folds into a last menu "More", so every menu is always reachable. F10 or Alt gives the bar
// the keyboard (ImGui's keyboard navigation walks it). It touches only the ActionContext it is
// given; it keeps where it drew what, for the layout JSON and tests that click.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ui/layout.h"
#include "ui/shell/actions.h"

struct ImGuiWindow;

namespace gt::ui {

// An item a menu drew last frame.
struct MenuItemDrawn {
    std::string menu;      // its menu: "File", or a submenu "Lecture/Polygons (w)" (not "More")
    std::string label;     // as drawn ("Undo drag material.front.shininess")
    std::string shortcut;  // as drawn beside it ("Ctrl+Z")
    std::optional<Key> action;  // the row of the table it is; none for a list's item or widget
    bool enabled = true;
    bool checked = false;
    Rect rect;
};

// How rows and lists draw their items: each one drawn is noted.
class MenuWriter {
  public:
    MenuWriter(ActionContext& c, std::vector<MenuItemDrawn>& out, std::string menu)
        : c_(c), out_(out), path_{std::move(menu)} {}
    ActionContext& context() { return c_; }
    // A list's item (a material, a model): whether it was chosen this frame.
    bool item(const std::string& label, bool checked = false, bool enabled = true);
    // A list's submenu: whether it is open (then end_menu() after its items).
    bool begin_menu(const std::string& label);
    void end_menu();
    // The last ImGui item was one of a list's widgets (a light's switch, a slider).
    void note_widget(const std::string& label);
    // A row of the table, as every menu draws it: its label, its key, enabled and checked.
    void row(const Action& a);

  private:
    void note(const std::string& label, const std::string& shortcut, std::optional<Key> action, bool enabled,
              bool checked);
    ActionContext& c_;
    std::vector<MenuItemDrawn>& out_;
    std::vector<std::string> path_;
};

// The items of menu `menu` (its rows and lists in their order), drawn with `w`.
void draw_menu_items(MenuWriter& w, const char* menu);

class MenuBar {
  public:
    struct MenuRect {
        std::string label;
        Rect rect;            // in the bar, or in the "More" menu when folded (empty when closed)
        bool folded = false;  // in "More"
        bool open = false;    // open this frame
        bool nav = false;     // the keyboard's highlight is on it (F10, then the arrows)
    };
    static constexpr const char* kMoreMenu = "More";

    void draw(ActionContext& c);

    // As the last frame drew them.
    const std::vector<MenuRect>& menus() const { return menus_; }
    const Rect& tutor_tab(int tutor) const { return tutor_tabs_[static_cast<size_t>(tutor)]; }
    // The Model menu's label ("Model") and, while it is open, each model's item.
    const std::map<std::string, Rect>& model_items() const { return model_items_; }
    // Every item of the menus open last frame.
    const std::vector<MenuItemDrawn>& items() const { return items_; }

    // F10 or Alt: the keyboard walks the bar (the arrows, Space opens, Esc leaves), or, when it
    // already does, leaves it. Takes effect in the next frame's draw.
    void toggle_keyboard_focus();
    // The keyboard walks the bar (its menus open are popups: ImGui::IsPopupOpen).
    bool keyboard_nav() const;

  private:
    std::array<Rect, 2> tutor_tabs_{};
    std::vector<MenuRect> menus_;
    std::map<std::string, Rect> model_items_;
    std::vector<MenuItemDrawn> items_;
    ImGuiWindow* bar_ = nullptr;  // ImGui's window of the bar, as last drawn
    bool take_keyboard_ = false;
};

}  // namespace gt::ui
