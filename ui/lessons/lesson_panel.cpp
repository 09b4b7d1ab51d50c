// lesson_panel.cpp: the lesson panel's ImGui side: the Lesson menu, the panel, the keys and,
// in an exercise, the compare overlay over the screen view (labels, the slider's handle).
// The actions are in lesson_actions.cpp.
#include "ui/lessons/lesson_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "ui/tutor_app.h"

namespace gt::ui {

void LessonPanel::note_item(const std::string& id) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    items_[id] = {a.x, a.y, b.x - a.x, b.y - a.y};
}

void LessonPanel::update(PanelContext& c) {
    // A key or menu the lock refused says why, once (the Editor keeps why its last edit was refused).
    const std::string& refusal = c.ts.editor.refusal();
    if (!refusal.empty() && refusal != last_refusal_ && host_.status) host_.status(refusal);
    last_refusal_ = refusal;
    // The live score: on each edit, not each frame.
    const LessonStep* s = current();
    if (!s || !s->is_exercise() || !host_.state) return;
    const TutorState& ts = host_.state(tutor_);
    const Scene& now = ts.scene();
    // One drag is one edit (one undo step): it is scored when it ends, not each frame of it.
    if (ts.editor.in_transaction() || (scored_for_ && *scored_for_ == now)) return;
    scored_for_ = now;
    try {
        live_mean_ = scorer_.live_mean(c.renderer, *s, now);
        ++live_scores_;
    } catch (const std::exception& e) {
        live_mean_.reset();
        if (host_.status) host_.status(e.what());
    }
}

void LessonPanel::menu_items(PanelContext& c) {
    for (const std::string& name : builtin_lesson_names()) {
        const bool shown = lesson_ && lesson_->source == name;
        if (ImGui::MenuItem(name.c_str(), nullptr, shown)) open_named(name);
        note_item("menu " + name);
    }
    if (ImGui::MenuItem("Open lesson...") && host_.ask_path) host_.ask_path(false);
    ImGui::Separator();
    const bool open = is_open();
    if (ImGui::MenuItem("Lesson panel", nullptr, panel_open && open, open)) panel_open = !panel_open;
    if (ImGui::MenuItem("Next step", "PageDown", false, open && step_ < steps())) next();
    if (ImGui::MenuItem("Previous step", "PageUp", false, open && step_ > 1)) prev();
    if (ImGui::MenuItem("Reset step", nullptr, false, open)) reset_step();
    if (ImGui::MenuItem("Check", nullptr, false, in_exercise())) check(c);
    if (ImGui::MenuItem("Save answers...", nullptr, false, open) && host_.ask_path) host_.ask_path(true);
    if (ImGui::MenuItem("Close lesson", nullptr, false, open)) close();
}

bool LessonPanel::key(Key k, PanelContext&) {
    if (k == Key::PageDown) {
        next();
        return true;
    }
    if (k == Key::PageUp) {
        prev();
        return true;
    }
    return false;
}

void LessonPanel::compare_overlay(PanelContext& c) {
    const std::optional<CompareKey> key = compare_key();
    if (!key) return;
    const Rect& r = c.screen;
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const auto label = [&](float x, float y, const char* text) {
        dl->AddText(ImVec2(x + 1, y + 1), IM_COL32(0, 0, 0, 220), text);
        dl->AddText(ImVec2(x, y), IM_COL32(255, 255, 255, 240), text);
    };
    const float line_h = ImGui::GetTextLineHeight();
    const float y = r.y + r.h - line_h - 6;
    const float lw = c.lecture ? 3.0f : 2.0f;
    switch (key->mode) {
    case CompareMode::SideBySide:
        dl->AddLine(ImVec2(r.x + r.w / 2, r.y), ImVec2(r.x + r.w / 2, r.y + r.h), IM_COL32(255, 255, 255, 200), lw);
        label(r.x + 8, y, "yours");
        label(r.x + r.w / 2 + 8, y, "target");
        break;
    case CompareMode::Slider: {
        const float x = r.x + slider_ * r.w;
        dl->AddLine(ImVec2(x, r.y), ImVec2(x, r.y + r.h), IM_COL32(255, 255, 255, 230), lw);
        const float knob = c.lecture ? 14.0f : 9.0f;
        dl->AddCircleFilled(ImVec2(x, r.y + r.h / 2), knob, IM_COL32(255, 255, 255, 230));
        label(r.x + 8, y, "< yours");
        label(r.x + r.w - ImGui::CalcTextSize("target >").x - 8, y, "target >");
        // The handle: a strip the student drags across the view (its own window, above the view's).
        const float hw = std::max(2 * knob, 16.0f);
        ImGui::SetNextWindowPos(ImVec2(x - hw / 2, r.y));
        ImGui::SetNextWindowSize(ImVec2(hw, r.h));
        ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
        ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
        ImGui::Begin("##compare_slider", nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
        ImGui::InvisibleButton("##handle", ImVec2(hw, std::max(r.h, 1.0f)));
        note_item("slider");
        if (ImGui::IsItemActive() && !ImGui::IsItemActivated() && r.w > 0)
            set_slider((ImGui::GetIO().MousePos.x - r.x) / r.w);
        if (ImGui::IsItemHovered() || ImGui::IsItemActive()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
        ImGui::End();
        ImGui::PopStyleVar(2);
        break;
    }
    case CompareMode::Onion: {
        char text[64];
        std::snprintf(text, sizeof text, "onion skin: %d%% target", static_cast<int>(blend_ * 100 + 0.5f));
        label(r.x + 8, y, text);
        break;
    }
    case CompareMode::Difference: {
        char text[64];
        std::snprintf(text, sizeof text, "difference x%g: black is a match", static_cast<double>(kDifferenceGain));
        label(r.x + 8, y, text);
        break;
    }
    }
}

namespace {

// The next item on this line if it fits in the panel, else at the start of the next (a narrow
// window, a phone held upright): no button or score is cut at the panel's edge.
void same_line_if_fits(float next_width, float spacing = -1) {
    const float sp = spacing < 0 ? ImGui::GetStyle().ItemSpacing.x : spacing;
    if (ImGui::GetItemRectMax().x + sp + next_width <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x)
        ImGui::SameLine(0, spacing);
}
float button_width(const char* label) { return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x; }

}  // namespace

std::string LessonPanel::score_text() const {
    if (!live_mean_ || !current()) return "";
    const double pass = current()->pass;
    char score[128];
    std::snprintf(score, sizeof score, "difference %.1f/255, passes at %.1f%s", *live_mean_, pass,
                  *live_mean_ <= pass ? ": Check it" : "");
    return score;
}

void LessonPanel::draw(PanelContext& c) {
    items_.clear();
    if (!is_open()) return;
    compare_overlay(c);
    if (!panel_open) return;
    const LessonStep& s = *current();
    const Fonts& f = c.fonts;
    // Over the world view, whose picture matters least during a lesson; wider in lecture mode.
    const Rect& w = c.world;
    ImGui::SetNextWindowPos(ImVec2(w.x + 4, w.y + 4), ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(w.w - 8, 240.0f), 0), ImVec2(std::max(w.w - 8, 1.0f), std::max(w.h - 8, 1.0f)));
    ImGui::SetNextWindowSize(ImVec2(std::max(w.w - 8, 1.0f), 0), ImGuiCond_Always);
    char title[96];
    std::snprintf(title, sizeof title, "Lesson: step %d of %d###lesson_panel", step_, steps());
    if (ImGui::Begin(title, &panel_open, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse |
                                             ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove)) {
        // The step's words scroll in a region of their own, as tall as they are while the panel
        // has room; the buttons below stay in view however long the text (lecture mode's large
        // letters). Both heights are last frame's, as ImGui's own auto-resize is.
        const ImGuiStyle& st = ImGui::GetStyle();
        const float room = std::max(w.h - 8, 1.0f) - ImGui::GetFrameHeight() - 2 * st.WindowPadding.y;
        const float least = 2 * ImGui::GetTextLineHeightWithSpacing();
        const float text_h = std::max(1.0f, std::min(text_h_, std::max(room - footer_h_ - st.ItemSpacing.y, least)));
        ImGui::BeginChild("##lesson_text", ImVec2(0, text_h), false);
        ImGui::PushTextWrapPos(0);
        ImGui::TextDisabled("%s", lesson_->title.c_str());
        // Lecture mode: the step in letters that read from the back row.
        ImFont* big = c.lecture && f.ui_lecture ? f.ui_lecture : nullptr;
        if (big) ImGui::PushFont(big);
        ImGui::SetWindowFontScale(c.lecture ? 1.8f : 1.25f);
        ImGui::TextUnformatted(s.title.c_str());
        ImGui::SetWindowFontScale(c.lecture ? 1.4f : 1.0f);
        ImGui::TextUnformatted(s.text.c_str());
        ImGui::SetWindowFontScale(1.0f);
        if (big) ImGui::PopFont();
        for (int h = 0; h < hints_shown_; ++h) {
            ImGui::BulletText("%s", s.hints[static_cast<size_t>(h)].c_str());
            note_item("hint " + std::to_string(h + 1));
        }
        ImGui::PopTextWrapPos();
        if (hints_shown_ > hints_seen_) ImGui::SetScrollHereY(1.0f);  // a new hint: into view
        hints_seen_ = hints_shown_;
        text_h_ = ImGui::GetCursorPosY();  // the words' height, however scrolled
        ImGui::EndChild();
        note_item("text");
        const float footer_top = ImGui::GetCursorPosY();
        ImGui::Spacing();
        // Which steps passed: one mark per step, the exercises as boxes.
        for (int i = 1; i <= steps(); ++i) {
            const bool ex = lesson_->steps[static_cast<size_t>(i - 1)].is_exercise();
            const char* mark = i == step_ ? (ex ? (passed(i) ? "[*]" : "[ ]") : "(o)")
                                          : ex ? (passed(i) ? " * " : " . ") : " - ";
            if (i > 1) same_line_if_fits(button_width(mark), 2);
            ImGui::PushID(i);
            if (ImGui::SmallButton(mark)) go_to(i);
            note_item("mark " + std::to_string(i));
            ImGui::PopID();
        }
        if (ImGui::Button("< Prev")) prev();
        note_item("prev");
        same_line_if_fits(button_width("Next >"));
        if (ImGui::Button("Next >")) next();
        note_item("next");
        same_line_if_fits(button_width("Reset step"));
        if (ImGui::Button("Reset step")) reset_step();
        note_item("reset");
        ImGui::SameLine();
        if (ImGui::Button("Reset progress")) ask_reset_progress();
        note_item("reset progress");
        if (confirm_reset_) {
            ImGui::TextUnformatted("Start this lesson over? Every step's answer goes.");
            if (ImGui::Button("Start over")) reset_progress();
            note_item("start over");
            ImGui::SameLine();
            if (ImGui::Button("Keep")) confirm_reset_ = false;
            note_item("keep");
        }
        if (s.is_exercise()) {
            ImGui::Separator();
            for (int m = 0; m < kCompareModes; ++m) {
                const CompareMode cm = static_cast<CompareMode>(m);
                if (m) same_line_if_fits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + button_width(compare_mode_name(cm)));
                if (ImGui::RadioButton(compare_mode_name(cm), mode_ == cm)) set_mode(cm);
                note_item("mode " + std::to_string(m));
            }
            if (mode_ == CompareMode::Onion) {
                float b = blend_;
                ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12);
                if (ImGui::SliderFloat("target##blend", &b, 0, 1, "%.2f")) set_blend(b);
                note_item("blend");
            }
            // Check, Hint and the live score on one line: the panel's height goes to the words.
            if (ImGui::Button("Check")) check(c);
            note_item("check");
            if (hints_shown_ < static_cast<int>(s.hints.size())) {
                same_line_if_fits(button_width(hints_shown_ ? "Another hint" : "Hint"));
                if (ImGui::Button(hints_shown_ ? "Another hint" : "Hint")) next_hint();
                note_item("hint");
            }
            if (live_mean_) {
                const double pass = s.pass;
                const std::string score = score_text();
                const float frac = static_cast<float>(std::clamp(1.0 - *live_mean_ / std::max(8 * pass, 1.0), 0.0, 1.0));
                same_line_if_fits(button_width(score.c_str()));
                ImGui::ProgressBar(frac, ImVec2(-1, 0), score.c_str());
                note_item("score");
            }
            if (check_) {
                ImGui::PushTextWrapPos(0);
                const ImVec4 col = check_->passed ? ImVec4(0.35f, 0.85f, 0.4f, 1) : ImVec4(1.0f, 0.6f, 0.3f, 1);
                ImGui::PushStyleColor(ImGuiCol_Text, col);
                ImGui::TextUnformatted(verdict().c_str());
                note_item("verdict");
                ImGui::PopStyleColor();
                ImGui::PopTextWrapPos();
            }
        }
        // The heights are last frame's: while they change, the panel asks for another frame, so
        // that a window drawing only on input never stops on a half-laid-out panel.
        const float footer_h = ImGui::GetCursorPosY() - footer_top;
        if (footer_h != footer_h_ || text_h_ != last_text_h_) layout_frames_ = 3;
        else if (layout_frames_ > 0) --layout_frames_;
        footer_h_ = footer_h;
        last_text_h_ = text_h_;
        const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
        panel_rect_ = {p.x, p.y, sz.x, sz.y};
    }
    ImGui::End();
}

}  // namespace gt::ui
