// command_window_focus.cpp: the command window's keyboard focus (see command_window.h): Tab and
// Shift+Tab through the code's numbers, switches and colour swatches in reading order, a ring
// around the focused one and its help line, and the keys that edit it (Up/Down, Enter, Space),
// each through the tutor's Editor exactly as the mouse edits: clamped, one step per press, a
// locked number refused with the reason. The keys arrive from the table of actions
// (ui/shell/actions.h); this file touches only the CommandWindow and the Editor it is given.
#include "command_window.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ui/edit.h"

namespace gt::ui {

unsigned focus_ring_colour(const CodePalette& pal) { return pal.text; }

void CommandWindow::toggle(Editor& ed, const ParamDesc& p, const std::string& path, int component, int dir) {
    // GL_TRUE <-> GL_FALSE, glEnable <-> glDisable, GL_SMOOTH <-> GL_FLAT.
    const float v = param_value(ed.scene(), p, component);
    float next = 1 - v;
    if (p.kind == ParamKind::Choice) {
        const float n = static_cast<float>(p.choices.size());
        next = std::fmod(v + (dir > 0 ? 1 : n - 1), n);
    }
    ed.begin("toggle " + path);
    ed.set(p, component, next);
    ed.end();
}

void CommandWindow::update_focus(const Editor& ed, std::vector<FocusTarget> swatches) {
    targets_.clear();
    for (const SpanHit& h : hits_) {
        const ParamDesc* p = h.param_path.empty() ? nullptr : find_param(h.param_path);
        if (!p) continue;  // printed but not a parameter: nothing to edit
        const bool toggles = h.is_bool || p->kind == ParamKind::Bool || p->kind == ParamKind::Choice;
        targets_.push_back({h.param_path + "#" + std::to_string(h.component), toggles ? FocusKind::Toggle : FocusKind::Number,
                            h.param_path, h.component, h.rect});
    }
    for (FocusTarget& s : swatches) targets_.push_back(std::move(s));
    // Reading order: by line, then along it (a swatch ends its line).
    std::stable_sort(targets_.begin(), targets_.end(), [](const FocusTarget& a, const FocusTarget& b) {
        const float ya = a.rect.y + a.rect.h / 2, yb = b.rect.y + b.rect.h / 2;
        if (std::abs(ya - yb) > std::min(a.rect.h, b.rect.h) / 2) return ya < yb;
        return a.rect.x < b.rect.x;
    });
    // A click elsewhere (a view, a panel, the menu bar) takes the focus away; so does a code
    // without the focused number (a light switched off).
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) || ImGui::IsMouseClicked(ImGuiMouseButton_Right))
        // (A press on a number in the code is the code's: its span is the active item by now.)
        if (!ImGui::IsWindowHovered(ImGuiHoveredFlags_RootAndChildWindows | ImGuiHoveredFlags_AllowWhenBlockedByActiveItem) &&
            !picking_colour())
            focus_.clear();
    const FocusTarget* f = focused();
    if (!f) {
        focus_.clear();
        return;
    }
    if (focus_moved_) {
        // Scrolled into view, as a drag target under the mouse always is.
        focus_moved_ = false;
        ImGui::ScrollToRect(ImGui::GetCurrentWindow(), ImRect(f->rect.x, f->rect.y, f->rect.x + f->rect.w, f->rect.y + f->rect.h));
    }
    if (!help_.empty()) return;  // the mouse's, which was there last
    // As hover shows it (the keys are F1's: the line has room for two lines of help).
    const ParamDesc& p = *find_param(f->path);
    if (const auto why = ed.locked_reason(p, f->component))
        help_ = *why;
    else if (f->kind == FocusKind::Swatch)
        help_ = p.help + "  Space: colour picker.";
    else
        help_ = p.help + "  Legal: " + p.range_text() + ".";
}

void CommandWindow::draw_focus_ring(const CodeStyle& st) {
    const FocusTarget* f = focused();
    if (!f) return;
    // Outside the number's own padding, thick enough to see from the back row.
    const float grow = st.lecture ? 2.0f : 1.0f;
    const float thick = (st.lecture ? 3.0f : 2.0f) * st.content_scale;
    const Rect& r = f->rect;
    ImGui::GetWindowDrawList()->AddRect(ImVec2(r.x - grow, r.y - grow), ImVec2(r.x + r.w + grow, r.y + r.h + grow),
                                        focus_ring_colour(st.palette), st.lecture ? 4.0f : 2.0f, 0, thick);
}

const CommandWindow::FocusTarget* CommandWindow::focused() const {
    if (focus_.empty()) return nullptr;
    for (const FocusTarget& t : targets_)
        if (t.key == focus_) return &t;
    return nullptr;
}

FocusKind CommandWindow::focus_kind() const {
    const FocusTarget* f = focused();
    return f ? f->kind : FocusKind::None;
}

void CommandWindow::focus_next(bool back) {
    if (targets_.empty()) return;
    const int n = static_cast<int>(targets_.size());
    int i = -1;
    for (int k = 0; k < n; ++k)
        if (targets_[static_cast<size_t>(k)].key == focus_) i = k;
    i = i < 0 ? (back ? n - 1 : 0) : (i + (back ? n - 1 : 1)) % n;
    focus_ = targets_[static_cast<size_t>(i)].key;
    focus_moved_ = true;
    // ImGui's own navigation lets go (of a panel, the code's child): the arrows, Space and Enter
    // are the code's alone now.
    ImGui::FocusWindow(nullptr);
}

bool CommandWindow::focus_key(const std::string& key) {
    for (const FocusTarget& t : targets_)
        if (t.key == key) {
            if (focus_ != key) focus_moved_ = true;
            focus_ = key;
            return true;
        }
    return false;
}

bool CommandWindow::type_value(Editor& ed, const ParamDesc& p, int component, const std::string& text) {
    if (const auto why = ed.locked_reason(p, component)) {
        error_ = *why;
        return false;
    }
    char* end = nullptr;
    const float v = std::strtof(text.c_str(), &end);
    while (end && std::isspace(static_cast<unsigned char>(*end))) ++end;
    if (end == text.c_str() || (end && *end) || std::isnan(v) || std::isinf(v)) {
        error_ = "'" + text + "' is not a number for " + p.path + "; legal: " + p.range_text();
        return false;
    }
    ed.begin("type " + p.path);
    ed.set(p, component, v);
    ed.end();
    error_.clear();
    return true;
}

void CommandWindow::step_focused(Editor& ed, float steps) {
    const FocusTarget* f = focused();
    if (!f || f->kind == FocusKind::Swatch) return;
    const ParamDesc* p = find_param(f->path);
    if (!p) return;
    ImGui::FocusWindow(nullptr);
    if (const auto why = ed.locked_reason(*p, f->component)) {
        error_ = *why;  // as a press on it says
        return;
    }
    if (f->kind == FocusKind::Toggle) {
        toggle(ed, *p, f->path, f->component, steps > 0 ? +1 : -1);
        error_.clear();
        return;
    }
    // In drag space, as a drag of `steps` pixels: the spot cutoff goes from 90 to 180 (off).
    const float v = param_value(ed.scene(), *p, f->component);
    const float acc = drag_clamp(*p, drag_start(*p, v) + steps * p->step);
    ed.begin("step " + f->path);
    ed.set(*p, f->component, drag_to_value(*p, acc));
    ed.end();
    error_.clear();
}

void CommandWindow::activate_focused(Editor& ed, bool enter) {
    const FocusTarget* f = focused();
    if (!f) return;
    const ParamDesc* p = find_param(f->path);
    if (!p) return;
    if (const auto why = ed.locked_reason(*p, f->component)) {
        error_ = *why;
        return;
    }
    if (f->kind == FocusKind::Swatch) {
        picker_path_ = f->path;
        picker_open_requested_ = true;
    } else if (f->kind == FocusKind::Toggle) {
        ImGui::FocusWindow(nullptr);
        toggle(ed, *p, f->path, f->component, +1);
    } else if (enter) {
        // The field a double-click opens, in place of the number (draw() focuses it).
        type_path_ = f->key;
        type_component_ = f->component;
        type_focus_ = true;
        std::snprintf(type_buf_, sizeof type_buf_, "%g", static_cast<double>(param_value(ed.scene(), *p, f->component)));
    }
    error_.clear();
}

}  // namespace gt::ui
