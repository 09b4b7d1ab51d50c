// menu_bar.cpp: see menu_bar.h.
#include "ui/shell/menu_bar.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cstring>

#include "ui/lecture_panel.h"
#include "ui/shell/menu_lists.h"

namespace gt::ui {

namespace {

Rect last_item_rect() {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    return {a.x, a.y, b.x - a.x, b.y - a.y};
}

std::string joined(const std::vector<std::string>& path) {
    std::string s;
    for (const std::string& p : path) s += (s.empty() ? "" : "/") + p;
    return s;
}

}  // namespace

// ---- the items ------------------------------------------------------------------------------

void MenuWriter::note(const std::string& label, const std::string& shortcut, std::optional<Key> action, bool enabled,
                      bool checked) {
    out_.push_back({joined(path_), label, shortcut, action, enabled, checked, last_item_rect()});
}

bool MenuWriter::item(const std::string& label, bool checked, bool enabled) {
    const bool chosen = ImGui::MenuItem(label.c_str(), nullptr, checked, enabled);
    note(label, "", std::nullopt, enabled, checked);
    return chosen;
}

bool MenuWriter::begin_menu(const std::string& label) {
    const bool open = ImGui::BeginMenu(label.c_str());
    note(label, "", std::nullopt, true, false);
    if (open) path_.push_back(label);
    return open;
}

void MenuWriter::end_menu() {
    ImGui::EndMenu();
    path_.pop_back();
}

void MenuWriter::note_widget(const std::string& label) { note(label, "", std::nullopt, true, false); }

void MenuWriter::row(const Action& a) {
    if (!in(a.tutors, c_.tutor)) return;
    const std::string label = a.label ? a.label(c_) : a.name;
    // The key the menu shows is the key that runs it here (m is lightposition's "Model in world view" only).
    const std::string shortcut = !a.keys.empty() && in(a.key_in, c_.tutor) ? chord_text(a.keys.front()) : "";
    const bool on = enabled(a, c_);
    if (a.kind == ActionKind::Submenu) {
        // Its key steps through the choices; the menu lists them (ImGui's submenus show no key).
        const std::string title = shortcut.empty() ? label : label + " (" + shortcut + ")";
        const bool open = ImGui::BeginMenu(title.c_str(), on);
        note(title, shortcut, a.id, on, false);
        if (open) {
            path_.push_back(title);
            if (a.items) a.items(c_, *this);
            ImGui::EndMenu();
            path_.pop_back();
        }
        return;
    }
    if (a.before) {
        a.before(c_, *this);
        ImGui::SameLine();
    }
    const bool checked = a.checked && a.checked(c_);
    const bool chosen = ImGui::MenuItem(label.c_str(), shortcut.empty() ? nullptr : shortcut.c_str(), checked, on);
    note(label, shortcut, a.id, on, checked);
    if (chosen) run(a, c_);
}

void draw_menu_items(MenuWriter& w, const char* menu) {
    struct Entry {
        int order;
        bool separator;
        const Action* row;
        const MenuList* list;
    };
    std::vector<Entry> entries;
    for (const Action& a : actions())
        for (const Place& p : a.places)
            if (!std::strcmp(p.menu, menu) && in(a.tutors, w.context().tutor)) entries.push_back({p.order, p.separator, &a, nullptr});
    for (const MenuList& l : menu_lists())
        if (!std::strcmp(l.menu, menu)) entries.push_back({l.order, l.separator, nullptr, &l});
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.order < b.order; });
    for (size_t i = 0; i < entries.size(); ++i) {
        if (entries[i].separator && i > 0) ImGui::Separator();
        if (entries[i].row)
            w.row(*entries[i].row);
        else
            entries[i].list->draw(w.context(), w);
    }
}

// ---- the bar --------------------------------------------------------------------------------

void MenuBar::toggle_keyboard_focus() {
    take_keyboard_ = true;
    // ImGui's own Alt would toggle the menu layer of whichever window it has focused as well.
    if (ImGuiContext* g = ImGui::GetCurrentContext()) g->NavWindowingToggleLayer = false;
}

bool MenuBar::keyboard_nav() const {
    const ImGuiContext* g = ImGui::GetCurrentContext();
    return g && bar_ && g->NavWindow == bar_ && g->NavLayer == ImGuiNavLayer_Menu && !g->NavDisableHighlight;
}

void MenuBar::draw(ActionContext& c) {
    // Transparent: frame() clears the bar's rectangle (see there).
    ImGui::PushStyleColor(ImGuiCol_MenuBarBg, ImVec4(0, 0, 0, 0));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
    const bool open = ImGui::BeginMainMenuBar();
    ImGui::PopStyleColor(2);
    if (!open) return;
    ImGuiContext& g = *GImGui;
    bar_ = ImGui::GetCurrentWindow();
    items_.clear();
    // F10 or Alt: ImGui's keyboard navigation, on the bar's layer, from its first menu (below).
    bool init_nav = false;
    if (take_keyboard_) {
        take_keyboard_ = false;
        if (keyboard_nav() || (g.NavWindow && (g.NavWindow->Flags & ImGuiWindowFlags_ChildMenu))) {
            ImGui::FocusWindow(nullptr);  // again: leave it (the menus open close)
        } else {
            ImGui::FocusWindow(bar_);
            g.NavLayer = ImGuiNavLayer_Menu;
            ImGui::NavInitWindow(bar_, true);
            g.NavDisableHighlight = false;
            g.NavDisableMouseHover = true;
            g.NavInputSource = ImGuiInputSource_Keyboard;
            init_nav = true;
        }
    }
    // The two tutors, as tabs: each keeps its own state.
    {
        MenuWriter tabs(c, items_, "tutors");
        for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
            if (tabs.item(tutor_name(t), c.tutor == t)) c.host.set_tutor(t);
            tutor_tabs_[static_cast<int>(t)] = last_item_rect();
        }
    }
    ImGui::TextDisabled("|");
    // A menu in the bar takes its label and the bar's spacing on both sides. What does not fit
    // (a small window, the classic tutors' 587x587, lecture fonts) folds into "More".
    const std::vector<const char*>& menus = top_menus();
    const ImGuiStyle& style = ImGui::GetStyle();
    auto width_of = [&](const char* label) { return ImGui::CalcTextSize(label).x + 2 * style.ItemSpacing.x; };
    const float bar_right = ImGui::GetWindowContentRegionMax().x;
    const float x = ImGui::GetCursorPosX();
    size_t in_bar = menus.size();
    {
        float total = 0;
        for (const char* m : menus) total += width_of(m);
        if (x + total > bar_right) {
            const float room = bar_right - x - width_of(kMoreMenu);
            float used = 0;
            in_bar = 0;
            while (in_bar < menus.size() && used + width_of(menus[in_bar]) <= room) used += width_of(menus[in_bar++]);
        }
    }
    menus_.clear();
    Rect model_label{};
    const bool walking = keyboard_nav();
    auto note = [&](const char* label, bool folded, bool open) {
        menus_.push_back({label, last_item_rect(), folded, open, walking && g.NavId == g.LastItemData.ID});
        if (!std::strcmp(label, "Lights") || !std::strcmp(label, "Lecture")) c.lecture_panel.note_menu(label);
        if (!std::strcmp(label, "Model")) model_label = last_item_rect();
    };
    auto menu = [&](const char* label, bool folded) {
        const bool open = ImGui::BeginMenu(label);
        if (init_nav) {
            // The first menu, as desktop toolkits start (the tabs before it are a step left).
            g.NavInitRequest = false;
            g.NavInitResultId = g.LastItemData.ID;
            g.NavInitResultRectRel = ImGui::WindowRectAbsToRel(ImGui::GetCurrentWindow(), g.LastItemData.Rect);
            init_nav = false;
        }
        note(label, folded, open);
        if (open) {
            MenuWriter w(c, items_, label);
            draw_menu_items(w, label);
            ImGui::EndMenu();
        }
    };
    for (size_t i = 0; i < in_bar; ++i) menu(menus[i], false);
    if (in_bar < menus.size()) {
        const bool more = ImGui::BeginMenu(kMoreMenu);
        note(kMoreMenu, false, more);
        if (more) {
            for (size_t i = in_bar; i < menus.size(); ++i) menu(menus[i], true);
            ImGui::EndMenu();
        } else {
            for (size_t i = in_bar; i < menus.size(); ++i) menus_.push_back({menus[i], Rect{}, true, false, false});
        }
    }
    model_items_.clear();
    model_items_["Model"] = model_label;
    for (const MenuItemDrawn& it : items_)
        if (it.menu == "Model" && !it.action) model_items_[it.label] = it.rect;
    c.lecture_panel.light_strip(c.panel);  // Light 0 1 ... 7 at the right end
    ImGui::EndMainMenuBar();
}

}  // namespace gt::ui
