// authoring_panel.cpp: the authoring panel's ImGui side and its per-frame work: the checks, the
// selected exercise measured for the pass advice, the step list with each target's picture,
// the selected step's fields. The actions are in authoring_actions.cpp.
#include "ui/authoring/authoring_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/lessons/lesson_writer.h"
#include "ui/tutor_app.h"

namespace gt::ui {

namespace {

const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1), kWarningColour(1.0f, 0.75f, 0.3f, 1);

// The fields measure_step's numbers depend on (not the pass, which only the advice reads).
bool same_measure(const DraftStep& a, const DraftStep& b) {
    return a.state == b.state && a.target == b.target && a.free == b.free;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string l; std::getline(ss, l);)
        if (!l.empty()) out.push_back(l);
    return out;
}

}  // namespace

void AuthoringPanel::note_item(const std::string& id) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    items_[id] = {a.x, a.y, b.x - a.x, b.y - a.y};
}

void AuthoringPanel::update(PanelContext& c) {
    if (!authoring_) return;
    const LessonDraft& d = authoring_->draft();
    const DraftStep* s = authoring_->selected_step();
    // The selected exercise measured once per start, target and free list (not during a drag).
    if (shown() && !trial_ && s && s->target && *s->target != s->state && !c.ts.editor.in_transaction()) {
        if (!measured_for_draft_ || !same_measure(*measured_for_draft_, *s)) {
            measured_for_draft_ = *s;
            try {
                measure_fbo_.bind(kScoreSize, kScoreSize);
                c.renderer.set_scissor(std::nullopt);
                measured_ = measure_step(screen_view_of(c.renderer), lesson_step_of(*s), kScoreSize);
                measure_fbo_.unbind();
                ++measures_;
            } catch (const std::exception& e) {
                measure_fbo_.unbind();
                measured_.reset();
                if (host_.status) host_.status(e.what());
            }
        }
    } else if (!s || !s->target || *s->target == s->state) {
        measured_for_draft_.reset();
        measured_.reset();
    }
    advice_.reset();
    if (measured_ && s) advice_ = advise_pass(*measured_, s->pass, authoring_->selected() + 1);
    if (!checked_for_ || *checked_for_ != d) {
        checked_for_ = d;
        static_problems_ = check_draft(d);
    }
    problems_ = static_problems_;
    if (advice_) problems_.insert(problems_.end(), advice_->problems.begin(), advice_->problems.end());
}

void AuthoringPanel::text_field(const char* id, const std::string& value, bool multiline, size_t max_chars,
                                const std::function<void(const std::string&)>& apply) {
    std::vector<char> buf(max_chars + 1, '\0');
    std::copy_n(value.begin(), std::min(value.size(), max_chars), buf.begin());
    bool edited;
    if (multiline)
        edited = ImGui::InputTextMultiline(id, buf.data(), buf.size(), ImVec2(-1, ImGui::GetTextLineHeight() * 4));
    else {
        ImGui::SetNextItemWidth(-1);
        edited = ImGui::InputText(id, buf.data(), buf.size());
    }
    if (ImGui::IsItemActivated()) authoring_->begin_typing();
    if (edited) apply(std::string(buf.data()));
    if (ImGui::IsItemDeactivated()) authoring_->end_typing();
}

void AuthoringPanel::step_list(PanelContext& c) {
    const LessonDraft& d = authoring_->draft();
    const float side = static_cast<float>(StepPictures::kSide) * (c.lecture ? 1.0f : 0.75f);
    for (size_t i = 0; i < d.steps.size(); ++i) {
        const DraftStep& s = d.steps[i];
        const int n = static_cast<int>(i) + 1;
        ImGui::PushID(n);
        // The target's picture (an exercise), or an empty frame (a text step).
        const ImVec2 at = ImGui::GetCursorScreenPos();
        if (s.target) {
            try {
                const PictureTexture& pic = pictures_.picture(c.renderer, *s.target);
                ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(pic.texture())), ImVec2(side, side),
                             ImVec2(0, 1), ImVec2(1, 0));
            } catch (const std::exception&) {
                ImGui::Dummy(ImVec2(side, side));
            }
        } else {
            ImGui::Dummy(ImVec2(side, side));
            ImGui::GetWindowDrawList()->AddRect(at, ImVec2(at.x + side, at.y + side), ImGui::GetColorU32(ImGuiCol_Border));
        }
        note_item("picture " + std::to_string(n));
        ImGui::SameLine();
        bool errors = false, warnings = false;
        for (const AuthoringProblem& p : problems_)
            if (p.step == n) (p.level == ProblemLevel::Error ? errors : warnings) = true;
        char label[480];
        std::snprintf(label, sizeof label, "%d. %s%s%s", n, s.target ? "[exercise] " : "", s.title.c_str(),
                      errors ? "  (!)" : warnings ? "  (?)" : "");
        const bool selected = authoring_->selected() == static_cast<int>(i);
        if (ImGui::Selectable(label, selected, 0, ImVec2(0, side))) select(static_cast<int>(i));
        if (selected && scrolled_to_ != authoring_->selected()) {  // a new selection: into view
            ImGui::SetScrollHereY(0.5f);
            scrolled_to_ = authoring_->selected();
        }
        note_item("step " + std::to_string(n));
        ImGui::PopID();
    }
    if (pictures_.take_changed() && host_.redraw_whole) host_.redraw_whole();
}

void AuthoringPanel::step_editor(PanelContext&) {
    const DraftStep* s = authoring_->selected_step();
    if (!s) return;
    const int i = authoring_->selected();
    ImGui::Separator();
    ImGui::Text("Step %d of %zu%s", i + 1, authoring_->draft().steps.size(), s->target ? ": an exercise" : "");
    const auto button = [&](const char* label, const char* id) {
        const bool pressed = ImGui::Button(label);
        note_item(id);
        return pressed;
    };
    if (button("Up", "up")) move(i, -1);
    ImGui::SameLine();
    if (button("Down", "down")) move(i, +1);
    ImGui::SameLine();
    if (button("Duplicate", "duplicate")) duplicate(i);
    ImGui::SameLine();
    if (button("Delete", "delete")) remove(i);
    if (button("Show start", "show start")) load_start();
    ImGui::SameLine();
    if (button("Set start here", "set start")) set_start();
    if (s->target) {
        ImGui::SameLine();
        if (button("Show target", "show target")) load_target();
    }
    // (Editing may have removed the step.)
    s = authoring_->selected_step();
    if (!s) return;
    ImGui::TextUnformatted("Title");
    text_field("##step_title", s->title, false, kMaxLessonLineChars, [this](const std::string& t) { set_step_title(t); });
    note_item("step title");
    ImGui::TextUnformatted("Text (an empty line between paragraphs)");
    text_field("##step_text", s->text, true, kMaxLessonTextChars, [this](const std::string& t) { set_step_text(t); });
    note_item("text");
    if (!s->target) return;
    ImGui::TextUnformatted("Hints, one a line, shown one at a time after a failed Check");
    std::string hints;
    for (const std::string& h : s->hints) hints += h + "\n";
    text_field("##hints", hints, true, kMaxLessonLineChars * kMaxLessonHints,
               [this](const std::string& t) { set_hints(lines_of(t)); });
    note_item("hints");
    float pass = s->pass;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
    if (ImGui::InputFloat("pass (mean difference /255)", &pass, 0.5f, 1.0f, "%.1f")) set_pass(pass);
    if (ImGui::IsItemActivated()) authoring_->begin_typing();
    if (ImGui::IsItemDeactivated()) authoring_->end_typing();
    note_item("pass");
    bool shader = Authoring::shader_free(*s);
    if (ImGui::Checkbox("The student's shader is free (its text as a whole)", &shader)) toggle_shader_free();
    note_item("shader free");
    std::string free;
    for (const std::string& f : s->free) free += (free.empty() ? "" : ", ") + f;
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("Free: %s. Click a number in the code to free or lock it (a switch: right-click).",
                        free.empty() ? "nothing yet" : free.c_str());
    ImGui::PopTextWrapPos();
}

void AuthoringPanel::checks_and_pass(PanelContext&) {
    const int sel = authoring_->selected() + 1;
    ImGui::Separator();
    ImGui::PushTextWrapPos(0);
    int shown_problems = 0;
    for (const AuthoringProblem& p : problems_) {
        if (p.step != 0 && p.step != sel) continue;
        ImGui::PushStyleColor(ImGuiCol_Text, p.level == ProblemLevel::Error ? kErrorColour : kWarningColour);
        const std::string where = p.step ? "Step " + std::to_string(p.step) + ": " : "Lesson: ";
        ImGui::TextUnformatted((where + p.what).c_str());
        ImGui::PopStyleColor();
        note_item("problem " + std::to_string(shown_problems++));
    }
    int elsewhere = 0;
    for (const AuthoringProblem& p : problems_) elsewhere += p.step != 0 && p.step != sel && p.level == ProblemLevel::Error;
    if (elsewhere) ImGui::TextDisabled("%d more problems in other steps (marked (!))", elsewhere);
    if (!shown_problems && !elsewhere) ImGui::TextDisabled("No problems found.");
    if (advice_) {
        ImGui::Text("Suggested pass: %.1f", static_cast<double>(advice_->suggested));
        note_item("suggestion");
        ImGui::SameLine();
        if (ImGui::SmallButton("Use it")) use_suggested_pass();
        note_item("suggest");
        ImGui::TextDisabled("(%s)", advice_->why.c_str());
    }
    ImGui::PopTextWrapPos();
}

void AuthoringPanel::draw(PanelContext& c) {
    items_.clear();
    if (!shown()) return;
    const Rect& w = c.world;
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove;
    if (trial_) {
        // Trying a step: the lesson panel plays it; here only the way back.
        ImGui::SetNextWindowPos(ImVec2(c.screen.x + 8, c.screen.y + c.screen.h - 8), ImGuiCond_Always, ImVec2(0, 1));
        if (ImGui::Begin("Trying the step###authoring_back", nullptr, flags | ImGuiWindowFlags_AlwaysAutoResize)) {
            if (ImGui::Button("Back to authoring")) back();
            note_item("back");
            const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
            panel_rect_ = {p.x, p.y, sz.x, sz.y};
        }
        ImGui::End();
        return;
    }
    ImGui::SetNextWindowPos(ImVec2(w.x + 4, w.y + 4), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::max(w.w - 8, 1.0f), std::max(w.h - 8, 1.0f)), ImGuiCond_Always);
    if (ImGui::Begin("Writing a lesson###authoring_panel", nullptr, flags)) {
        const LessonDraft& d = authoring_->draft();
        ImGui::TextUnformatted("Lesson title");
        text_field("##lesson_title", d.title, false, kMaxLessonLineChars, [this](const std::string& t) { set_title(t); });
        note_item("title");
        ImGui::TextDisabled("%s", d.path.empty() ? "Not saved yet" : ("File: " + d.path).c_str());
        const auto button = [&](const char* label, const char* id, bool enabled = true) {
            ImGui::BeginDisabled(!enabled);
            const bool pressed = ImGui::Button(label);
            ImGui::EndDisabled();
            note_item(id);
            return pressed;
        };
        const bool has_step = authoring_->selected_step() != nullptr;
        if (button("Add step", "add step")) add_step();
        ImGui::SameLine();
        if (button("Add exercise here", "add exercise")) add_exercise();
        ImGui::SameLine();
        if (button("Set target here", "set target", has_step)) set_target();
        if (button("Try it", "try", has_step)) try_step();
        ImGui::SameLine();
        if (button("Save lesson...", "save", !d.steps.empty()) && host_.ask_save_path) host_.ask_save_path();
        // What gltutor found first (it says what to do next), then the steps, then the fields.
        checks_and_pass(c);
        ImGui::Separator();
        const float row = static_cast<float>(StepPictures::kSide) * (c.lecture ? 1.0f : 0.75f) + ImGui::GetStyle().ItemSpacing.y;
        const float rows = static_cast<float>(std::min<size_t>(std::max<size_t>(d.steps.size(), 1), 3));
        ImGui::BeginChild("##steps", ImVec2(0, rows * row + ImGui::GetStyle().WindowPadding.y), false);
        step_list(c);
        ImGui::EndChild();
        step_editor(c);
        const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
        panel_rect_ = {p.x, p.y, sz.x, sz.y};
        // The content's height settles over a frame or two after a change (wrapped text).
        const float h = ImGui::GetCursorPosY();
        layout_frames_ = h != last_height_ ? 2 : std::max(0, layout_frames_ - 1);
        last_height_ = h;
    }
    ImGui::End();
}

}  // namespace gt::ui
