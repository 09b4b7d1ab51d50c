// command_window.cpp: drawing the printed code and turning the mouse into edits.
#include "command_window.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace gt::ui {

float drag_start(const ParamDesc& p, float value) {
    if (p.cutoff_special && value > 90) return 90 + p.step;
    return value;
}

float drag_clamp(const ParamDesc& p, float acc) {
    if (std::isnan(acc)) return p.min;
    if (p.cutoff_special) return std::clamp(acc, 0.0f, 90 + p.step);
    return std::clamp(acc, p.min, p.max);  // infinite max: only the minimum binds
}

float drag_to_value(const ParamDesc& p, float acc) {
    if (p.cutoff_special && acc > 90) return 180;
    return acc;
}

namespace {

struct Line {
    size_t begin, end;  // byte range without the newline
};

std::vector<Line> split_lines(const std::string& text) {
    std::vector<Line> lines;
    size_t b = 0;
    while (b < text.size()) {
        size_t e = text.find('\n', b);
        if (e == std::string::npos) e = text.size();
        lines.push_back({b, e});
        b = e + 1;
    }
    return lines;
}

float text_width(const CodeStyle& st, const char* b, const char* e) {
    return st.font->CalcTextSizeA(st.font_px, FLT_MAX, 0, b, e).x;
}

std::string span_key(const NumberSpan& sp) { return sp.param_path + "#" + std::to_string(sp.component); }

// The spans are the code's own keyboard targets (its focus ring): ImGui's navigation skips them,
// and a click on one does not give it ImGui's keyboard focus either.
bool code_button(const char* id, ImVec2 size, ImGuiButtonFlags flags = 0) {
    ImGui::PushItemFlag(ImGuiItemFlags_NoNav | ImGuiItemFlags_NoTabStop, true);
    const bool pressed = ImGui::InvisibleButton(id, size, flags | ImGuiButtonFlags_NoNavFocus);
    ImGui::PopItemFlag();
    return pressed;
}

ImU32 with_alpha(ImU32 c, float a) {
    return (c & ~IM_COL32_A_MASK) | (static_cast<ImU32>(a * 255) << IM_COL32_A_SHIFT);
}

}  // namespace

CodeSize measure_code(const std::string& text, const CodeStyle& st) {
    CodeSize sz;
    const auto lines = split_lines(text);
    for (const Line& l : lines)
        sz.width = std::max(sz.width, text_width(st, text.data() + l.begin, text.data() + l.end));
    // Room for a colour swatch after the longest declaration.
    sz.width += 3 * text_width(st, "0", nullptr);
    sz.height = static_cast<float>(lines.size()) * st.line_height;
    return sz;
}

void CommandWindow::apply_drag_motion(Editor& ed) {
    if (!drag_held_ || drag_path_.empty() || !ImGui::IsMouseDown(ImGuiMouseButton_Left)) return;
    const ParamDesc* p = find_param(drag_param_);
    if (!p || ed.locked_reason(*p, drag_component_)) return;
    const ImGuiIO& io = ImGui::GetIO();
    const float pixels = io.MouseDelta.x - io.MouseDelta.y;  // right or up: more
    if (pixels == 0) return;
    const float fine = io.KeyShift ? 0.1f : 1.0f;
    drag_acc_ = drag_clamp(*p, drag_acc_ + pixels * p->step * fine / drag_scale_);
    ed.set(*p, drag_component_, drag_to_value(*p, drag_acc_));
}

void CommandWindow::cancel(Editor& ed) {
    if (!drag_path_.empty()) ed.end();
    drag_path_.clear();
    type_path_.clear();
    if (!picker_path_.empty()) {
        ed.end();
        picker_path_.clear();
        ImGui::CloseCurrentPopup();
    }
}

// A line counts as changed when its text was not on the previous frame: a drag rewrites the
// declaration it edits, and a line that appears (glEnable of a light) is new. Lines that only
// moved (s swapping the order) keep their age. Matching by text rather than by index keeps an
// inserted line from marking every line below it.
void CommandWindow::track_changed_lines(const std::string& text, const std::string& context, double now) {
    constexpr double kNever = -1e30;
    // The fade holds while a number is dragged: the dragged line stays lit (each move changes
    // it anyway), and the frames between two moves have nothing to draw; it fades after.
    if (dragging())
        for (double& t : changed_at_) t += now - now_;
    std::vector<std::string> lines;
    for (const Line& l : split_lines(text)) lines.push_back(text.substr(l.begin, l.end - l.begin));
    std::vector<double> changed(lines.size(), kNever);
    if (context == prev_context_ && !prev_lines_.empty()) {
        std::vector<bool> used(prev_lines_.size(), false);
        for (size_t i = 0; i < lines.size(); ++i) {
            size_t j = 0;
            // Prefer the same index (the common case), else the first unused line equal to it.
            if (i < prev_lines_.size() && !used[i] && prev_lines_[i] == lines[i])
                j = i;
            else
                for (j = 0; j < prev_lines_.size(); ++j)
                    if (!used[j] && prev_lines_[j] == lines[i]) break;
            if (j < prev_lines_.size()) {
                used[j] = true;
                changed[i] = changed_at_[j];
            } else if (lines[i].find_first_not_of(' ') != std::string::npos) {
                changed[i] = now;
            }
        }
    }
    prev_lines_ = std::move(lines);
    changed_at_ = std::move(changed);
    prev_context_ = context;
    now_ = now;
}

std::vector<float> CommandWindow::line_highlights() const {
    std::vector<float> out;
    // In steps, not continuously: frames between two steps draw the same pixels, so the window
    // skips them (a fade costs kHighlightSteps frames, not one per refresh).
    for (double t : changed_at_) {
        const double left = std::clamp(1 - (now_ - t) / kHighlightSeconds, 0.0, 1.0);
        out.push_back(static_cast<float>(std::ceil(left * kHighlightSteps) / kHighlightSteps));
    }
    return out;
}

bool CommandWindow::highlighting() const {
    return !dragging() && std::any_of(changed_at_.begin(), changed_at_.end(),
                       [&](double t) { return now_ - t < kHighlightSeconds; });
}

void CommandWindow::draw(const CodeText& code, Editor& ed, const CodeStyle& st, const std::string& context) {
    ImGuiIO& io = ImGui::GetIO();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const Scene& scene = ed.scene();
    const CodePalette& pal = st.palette;
    const float char_w = text_width(st, "0", nullptr);
    // Drag targets: the number and some of the space around it; the whole line's height.
    const float pad = (st.lecture ? 0.6f : 0.3f) * char_w;
    const float text_dy = (st.line_height - st.font_px) * 0.5f;

    if (context != prev_context_) focus_.clear();  // another page, tutor or light: another code
    hits_.clear();
    help_.clear();
    drag_held_ = false;
    drag_scale_ = st.content_scale;
    const auto lines = split_lines(code.text);
    const std::string& t = code.text;

    struct Deco {
        ImVec2 a, b;
        ImU32 col;
    };
    std::vector<Deco> backgrounds, free_marks;
    std::vector<size_t> span_line(code.spans.size(), 0);
    size_t li = 0;
    for (size_t i = 0; i < code.spans.size(); ++i) {
        while (li + 1 < lines.size() && code.spans[i].begin > lines[li].end) ++li;
        span_line[i] = li;
    }

    // Interaction first, so this frame's hover is drawn this frame.
    for (size_t i = 0; i < code.spans.size(); ++i) {
        const NumberSpan& sp = code.spans[i];
        const Line& ln = lines[span_line[i]];
        const float x0 = origin.x + text_width(st, t.data() + ln.begin, t.data() + sp.begin);
        const float x1 = x0 + text_width(st, t.data() + sp.begin, t.data() + sp.end);
        const float y0 = origin.y + static_cast<float>(span_line[i]) * st.line_height;
        const ImVec2 a(x0 - pad, y0), b(x1 + pad, y0 + st.line_height);
        const ParamDesc* p = sp.param_path.empty() ? nullptr : find_param(sp.param_path);
        hits_.push_back({Rect{a.x, a.y, b.x - a.x, b.y - a.y}, sp.param_path, sp.component, sp.is_bool,
                         t.substr(sp.begin, sp.end - sp.begin)});
        if (!p) continue;  // printed but not a parameter (the viewport's aspect ratio)
        const std::string key = span_key(sp);
        if (marks_ && marks_->is_free && marks_->is_free(*p, sp.component)) {
            hits_.back().free_mark = true;
            free_marks.push_back({a, b, 0});
        }
        if (const auto why = ed.locked_reason(*p, sp.component)) {
            // Locked in an exercise: drawn dimmed below; a press on it says why instead of editing.
            hits_.back().locked = true;
            ImGui::SetCursorScreenPos(a);
            ImGui::PushID(key.c_str());
            code_button("##locked", ImVec2(b.x - a.x, b.y - a.y));
            if (ImGui::IsItemActivated()) error_ = *why;
            if (ImGui::IsItemHovered() && drag_path_.empty()) help_ = *why;
            ImGui::PopID();
            continue;
        }

        if (type_path_ == key) {
            // Typing a value in place of the number.
            ImGui::SetCursorScreenPos(ImVec2(x0 - pad, y0));
            ImGui::PushFont(st.font);
            ImGui::SetNextItemWidth(std::max(b.x - a.x, 8 * char_w));
            if (type_focus_) {
                ImGui::SetKeyboardFocusHere();
                type_focus_ = false;
            }
            const bool enter = ImGui::InputText("##type", type_buf_, sizeof type_buf_,
                                                ImGuiInputTextFlags_EnterReturnsTrue |
                                                    ImGuiInputTextFlags_AutoSelectAll |
                                                    ImGuiInputTextFlags_CharsScientific);
            const bool done = ImGui::IsItemDeactivated();
            ImGui::PopFont();
            if (enter) {
                type_value(ed, *p, sp.component, type_buf_);
                type_path_.clear();
            } else if (done || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
                type_path_.clear();  // Esc or a click elsewhere: the value stays as it was
            }
            help_ = p->help + "  Enter: set; Esc: cancel. Legal: " + p->range_text();
            continue;
        }

        ImGui::SetCursorScreenPos(a);
        ImGui::PushID(key.c_str());
        code_button("##n", ImVec2(b.x - a.x, b.y - a.y));
        const bool hovered = ImGui::IsItemHovered();
        const bool active = ImGui::IsItemActive();
        if (sp.is_bool || p->kind != ParamKind::Float) {
            if (ImGui::IsItemActivated()) toggle(ed, *p, sp.param_path, sp.component, +1);
            if (hovered) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
            if (marks_ && hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) marks_->toggle(*p, sp.component);
        } else {
            if (ImGui::IsItemActivated()) {
                if (io.KeyCtrl || io.MouseDoubleClicked[0]) {
                    // A double-click types: the free or lock its first click made is taken back.
                    if (marks_ && io.MouseDoubleClicked[0] && last_toggle_key_ == key &&
                        ImGui::GetTime() - last_toggle_time_ <= io.MouseDoubleClickTime + 0.1) {
                        marks_->toggle(*p, sp.component);
                        last_toggle_key_.clear();
                    }
                    if (!drag_path_.empty()) ed.end();
                    drag_path_.clear();
                    type_path_ = key;
                    type_component_ = sp.component;
                    type_focus_ = true;
                    std::snprintf(type_buf_, sizeof type_buf_, "%g",
                                  static_cast<double>(param_value(scene, *p, sp.component)));
                } else {
                    drag_path_ = key;
                    drag_param_ = sp.param_path;
                    drag_component_ = sp.component;
                    drag_acc_ = drag_start(*p, param_value(scene, *p, sp.component));
                    drag_start_value_ = param_value(scene, *p, sp.component);
                    ed.begin("drag " + sp.param_path);
                    error_.clear();
                }
            }
            // Held: the next frame's motion is applied before its layout (apply_drag_motion).
            // Only motion after the press counts: on the press's own frame the delta is the
            // pointer's jump to the number (a tap on a touch screen, a pen, xdotool).
            if (active && drag_path_ == key) drag_held_ = true;
            if (ImGui::IsItemDeactivated() && drag_path_ == key) {
                const bool changed = param_value(ed.scene(), *p, sp.component) != drag_start_value_;
                ed.end();
                drag_path_.clear();
                // Authoring: a press and release that moved nothing is a click, which frees or
                // locks the number.
                const float far = io.MouseDragThreshold;
                if (marks_ && !changed && io.MouseDragMaxDistanceSqr[0] < far * far) {
                    marks_->toggle(*p, sp.component);
                    last_toggle_key_ = key;
                    last_toggle_time_ = ImGui::GetTime();
                }
            }
            if (hovered || active) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
            if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && is_colour(*p)) {
                picker_path_ = sp.param_path;
                picker_open_requested_ = true;
            }
        }
        ImGui::PopID();
        const bool dragging_this = drag_path_ == key;
        if (dragging_this || (hovered && drag_path_.empty()) || key == focus_)
            backgrounds.push_back({a, b, dragging_this ? pal.number_active_bg : pal.number_hover_bg});
        if ((hovered && drag_path_.empty()) || dragging_this) {
            help_ = p->help + "  Legal: " + p->range_text() + ".";
            if (is_colour(*p)) help_ += "  Right-click: colour picker.";
        }
    }

    // Colour swatches after each colour declaration; clicking one opens the picker too.
    std::vector<FocusTarget> swatches;
    for (size_t i = 0; i < code.spans.size(); ++i) {
        const NumberSpan& sp = code.spans[i];
        if (sp.component != 0 || sp.is_bool || sp.param_path.empty()) continue;
        const ParamDesc* p = find_param(sp.param_path);
        if (!p || !is_colour(*p)) continue;
        const Line& ln = lines[span_line[i]];
        const float x = origin.x + text_width(st, t.data() + ln.begin, t.data() + ln.end) + char_w;
        const float y = origin.y + static_cast<float>(span_line[i]) * st.line_height;
        const float side = st.line_height * 0.72f;
        const ImVec2 a(x, y + (st.line_height - side) * 0.5f), b(x + side * 1.6f, a.y + side);
        const float* c = p->floats_of(scene);
        dl->AddRectFilled(a, b, ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], 1)));
        dl->AddRect(a, b, with_alpha(pal.text, 0.8f), 0, 0, st.lecture ? 2.0f : 1.0f);
        swatches.push_back({"swatch:" + sp.param_path, FocusKind::Swatch, sp.param_path, 0, Rect{a.x, a.y, b.x - a.x, b.y - a.y}});
        ImGui::SetCursorScreenPos(a);
        ImGui::PushID(("sw" + sp.param_path).c_str());
        if (code_button("##swatch", ImVec2(b.x - a.x, b.y - a.y),
                        ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight)) {
            if (const auto why = ed.locked_reason(*p, 0)) {
                error_ = *why;  // a locked colour: no picker
            } else {
                picker_path_ = sp.param_path;
                picker_open_requested_ = true;
            }
        }
        if (ImGui::IsItemHovered()) {
            ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
            if (drag_path_.empty()) help_ = p->help + "  Click: colour picker.";
        }
        ImGui::PopID();
    }

    update_focus(ed, std::move(swatches));

    // Changed lines first, under the number highlights: a band across the code that fades.
    track_changed_lines(code.text, context, ImGui::GetTime());
    const std::vector<float> fresh = line_highlights();
    const float band_w = measure_code(code.text, st).width;
    for (size_t l = 0; l < fresh.size(); ++l) {
        if (fresh[l] <= 0) continue;
        const float y = origin.y + static_cast<float>(l) * st.line_height;
        const ImU32 band = st.lecture ? IM_COL32(255, 214, 60, 0) : IM_COL32(214, 168, 40, 0);
        dl->AddRectFilled(ImVec2(origin.x - pad, y), ImVec2(origin.x + band_w, y + st.line_height),
                          with_alpha(band, fresh[l] * (st.lecture ? 0.75f : 0.45f)), st.lecture ? 4.0f : 2.0f);
    }
    // Backgrounds, then the text in segments: plain text, numbers, GL words.
    for (const Deco& d : backgrounds) dl->AddRectFilled(d.a, d.b, d.col, st.lecture ? 4.0f : 2.0f);
    // The numbers free in the step being written: a frame around each, in the code's GL-word colour.
    for (const Deco& d : free_marks)
        dl->AddRect(d.a, d.b, pal.bool_word, st.lecture ? 4.0f : 2.0f, 0, st.lecture ? 2.5f : 1.5f);
    // Comments (/* ... */, // to the end of the line) in their own, quieter colour.
    std::vector<std::pair<size_t, size_t>> comments;
    for (size_t at = 0; at + 1 < t.size();) {
        if (t[at] == '/' && (t[at + 1] == '*' || t[at + 1] == '/')) {
            const bool block = t[at + 1] == '*';
            size_t end = block ? t.find("*/", at + 2) : t.find('\n', at);
            end = end == std::string::npos ? t.size() : end + (block ? 2 : 0);
            comments.emplace_back(at, end);
            at = end;
        } else {
            ++at;
        }
    }
    size_t si = 0, ci = 0;
    for (size_t l = 0; l < lines.size(); ++l) {
        const Line& ln = lines[l];
        const float y = origin.y + static_cast<float>(l) * st.line_height + text_dy;
        size_t pos = ln.begin;
        float x = origin.x;
        auto put = [&](size_t from, size_t to, ImU32 col) {
            if (to <= from) return;
            dl->AddText(st.font, st.font_px, ImVec2(x, y), col, t.data() + from, t.data() + to);
            x += text_width(st, t.data() + from, t.data() + to);
        };
        auto put_plain = [&](size_t from, size_t to) {
            while (from < to) {
                while (ci < comments.size() && comments[ci].second <= from) ++ci;
                if (ci == comments.size() || comments[ci].first >= to) {
                    put(from, to, pal.text);
                    return;
                }
                const size_t cb = std::max(from, comments[ci].first), ce = std::min(to, comments[ci].second);
                put(from, cb, pal.text);
                put(cb, ce, pal.comment);
                from = ce;
            }
        };
        while (si < code.spans.size() && code.spans[si].begin < ln.end) {
            const NumberSpan& sp = code.spans[si];
            put_plain(pos, sp.begin);
            const bool locked = si < hits_.size() && hits_[si].locked;
            put(sp.begin, sp.end, locked ? with_alpha(pal.text, locked_number_alpha(st.lecture)) : sp.is_bool ? pal.bool_word : pal.number);
            pos = sp.end;
            ++si;
        }
        put_plain(pos, ln.end);
    }

    draw_focus_ring(st);
    draw_colour_picker(ed);

    // A drag whose number vanished (the page changed under it) or whose release ImGui did not
    // report still ends its edit step.
    if (!drag_path_.empty() && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        ed.end();
        drag_path_.clear();
    }

    // Advance the layout past the code (the enclosing child scrolls if it is too big).
    ImGui::SetCursorScreenPos(origin);
    const CodeSize sz = measure_code(code.text, st);
    ImGui::Dummy(ImVec2(sz.width, sz.height));
}

void CommandWindow::draw_colour_picker(Editor& ed) {
    if (picker_open_requested_) {
        picker_open_requested_ = false;
        if (!drag_path_.empty()) {
            ed.end();
            drag_path_.clear();
        }
        ImGui::OpenPopup("##colour_picker");
        ed.begin("colour " + picker_path_);  // the whole picking session is one step
    }
    if (picker_path_.empty()) return;
    const ParamDesc* p = find_param(picker_path_);
    if (p && ImGui::BeginPopup("##colour_picker")) {
        float c[4];
        const float* cur = p->floats_of(ed.scene());
        std::copy(cur, cur + 4, c);
        ImGui::TextUnformatted((p->path + (p->gl_name.empty() ? "" : "  (" + p->gl_name + ")")).c_str());
        if (ImGui::ColorPicker4("##picker", c, ImGuiColorEditFlags_AlphaBar | ImGuiColorEditFlags_DisplayRGB))
            for (int k = 0; k < 4; ++k) ed.set(*p, k, c[k]);
        ImGui::EndPopup();
    } else {
        ed.end();
        picker_path_.clear();
    }
}

}  // namespace gt::ui
