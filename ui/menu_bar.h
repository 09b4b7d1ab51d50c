// menu_bar.h: the window's main menu bar: the two tutors as tabs, then File, Edit, Export,
// Page, Material, Model, Lights, Lecture, View and Help, and the light strip at the right end.
// What does not fit in the bar (a small window, the classic tutors' 587x587, lecture fonts)
// folds into a last menu "More", so every menu is always reachable. Every item calls one of
// TutorApp's actions (the same the keys call) or the lecture panel's; the bar keeps only where
// it drew what, for the layout JSON and tests that click.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "ui/layout.h"

namespace gt::ui {

class TutorApp;

class MenuBar {
  public:
    struct MenuRect {
        std::string label;
        Rect rect;            // in the bar, or in the "More" menu when folded (empty when closed)
        bool folded = false;  // in "More"
        bool open = false;    // open this frame
    };
    static constexpr const char* kMoreMenu = "More";

    void draw(TutorApp& app);

    // As the last frame drew them.
    const std::vector<MenuRect>& menus() const { return menus_; }
    const Rect& tutor_tab(int tutor) const { return tutor_tabs_[static_cast<size_t>(tutor)]; }
    // The Model menu's label ("Model") and, while it is open, each model's item.
    const std::map<std::string, Rect>& model_items() const { return model_items_; }

  private:
    std::array<Rect, 2> tutor_tabs_{};
    std::vector<MenuRect> menus_;
    std::map<std::string, Rect> model_items_;
};

}  // namespace gt::ui
