// shader_page.cpp: the Shader page (shader_page.h).
#include "ui/shader/shader_page.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/state/params.h"
#include "ui/theme.h"

namespace gt::ui {

namespace {

const ParamDesc& stage_param(ShaderStage s) {
    return *find_param(s == ShaderStage::Vertex ? "shader.vertex" : "shader.fragment");
}

const std::string& stage_text(const StudentShader& sh, ShaderStage s) {
    return s == ShaderStage::Vertex ? sh.vertex : sh.fragment;
}

int count_lines(const std::string& s) { return 1 + static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// Where each line starts in `s`.
std::vector<size_t> line_starts(const std::string& s) {
    std::vector<size_t> out{0};
    for (size_t i = 0; i < s.size(); ++i)
        if (s[i] == '\n') out.push_back(i + 1);
    return out;
}

ImU32 with_alpha(unsigned colour, float a) {
    ImVec4 c = ImGui::ColorConvertU32ToFloat4(colour);
    c.w *= a;
    return ImGui::ColorConvertFloat4ToU32(c);
}

}  // namespace

const char* shader_reference_label(ShaderReference r) {
    switch (r) {
    case ShaderReference::None: return "nothing";
    case ShaderReference::FixedFunction: return "GL's fixed function (per vertex)";
    case ShaderReference::EquationPerPixel: return "GL's equation per pixel";
    }
    return "";
}

Scene reference_scene(const Scene& s, ShaderReference r) {
    Scene ref = s;
    ref.shader = {};
    ref.shading = r == ShaderReference::EquationPerPixel ? Shading::Phong : Shading::FixedFunction;
    return ref;
}

std::optional<CompareKey> ShaderPage::compare_key(const Scene& scene) const {
    if (reference_ == ShaderReference::None || !scene.shader.active()) return std::nullopt;
    CompareKey k;
    k.mode = compare_mode_;
    k.target = reference_scene(scene, reference_);
    return k;
}

void ShaderPage::draw_comparison(ShaderPageContext& ctx) {
    if (ctx.in_exercise) return;  // the lesson panel compares with the exercise's target
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Compare with");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::CalcTextSize("GL's fixed function (per vertex)").x + ImGui::GetFrameHeight() * 2);
    if (ImGui::BeginCombo("##reference", shader_reference_label(reference_))) {
        for (ShaderReference r : {ShaderReference::None, ShaderReference::FixedFunction, ShaderReference::EquationPerPixel})
            if (ImGui::Selectable(shader_reference_label(r), reference_ == r)) reference_ = r;
        ImGui::EndCombo();
    }
    {
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        controls_.emplace_back("Compare with", Rect{a.x, a.y, b.x - a.x, b.y - a.y});
    }
    if (reference_ == ShaderReference::None) {
        live_mean_.reset();
        return;
    }
    for (int m = 0; m < kCompareModes; ++m) {
        if (m) ImGui::SameLine();
        const CompareMode mode = static_cast<CompareMode>(m);
        if (ImGui::RadioButton(compare_mode_name(mode), compare_mode_ == mode)) compare_mode_ = mode;
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        controls_.emplace_back(compare_mode_name(mode), Rect{a.x, a.y, b.x - a.x, b.y - a.y});
    }
    // The live score: the mean difference from the reference over the model, as an exercise's.
    const Scene& scene = ctx.editor.scene();
    if (ctx.renderer && scene.shader.active() && (!live_for_ || !(*live_for_ == scene))) {
        LessonStep step;
        step.state = scene;
        step.target = reference_scene(scene, reference_);
        live_mean_ = scorer_.live_mean(*ctx.renderer, step, scene);
        live_for_ = scene;
    }
    if (live_mean_)
        ImGui::TextWrapped("Yours against %s: mean difference %.1f/255 over the model.%s",
                           shader_reference_label(reference_), *live_mean_,
                           reference_ == ShaderReference::FixedFunction
                               ? " Per-pixel Phong never matches per-vertex Gouraud exactly: compare with GL's "
                                 "equation per pixel to check your Phong."
                               : "");
}

void ShaderPage::sync_from(const StudentShader& scene_shader) {
    if (scene_shader == synced_) return;
    // The scene's shader changed from outside (undo, a start, a lesson step, a file): it wins
    // over what was typed and not yet taken.
    synced_ = scene_shader;
    buffer_ = {scene_shader.vertex, scene_shader.fragment};
    dirty_ = {false, false};
}

void ShaderPage::set_stage_text(Editor& ed, ShaderStage stage, const std::string& text) {
    ed.set_text(stage_param(stage), text);
    synced_ = ed.scene().shader;
}

void ShaderPage::commit(Editor& ed) {
    for (ShaderStage s : {ShaderStage::Vertex, ShaderStage::Fragment}) {
        const int i = s == ShaderStage::Vertex ? 0 : 1;
        if (!dirty_[i]) continue;
        dirty_[i] = false;
        if (buffer_[i] == stage_text(ed.scene().shader, s)) continue;
        ed.begin(std::string("type in the ") + stage_name(s) + " shader");
        set_stage_text(ed, s, buffer_[i]);
        ed.end();
    }
    // A stage the lock refused is shown as it is.
    buffer_ = {ed.scene().shader.vertex, ed.scene().shader.fragment};
    synced_ = ed.scene().shader;
}

void ShaderPage::start_from(Editor& ed, ShaderStart start) {
    start_ = start;
    Scene s = ed.scene();
    s.shader = shader_start(start);
    ed.replace(s, "shader: start from " + std::string(shader_starts()[static_cast<size_t>(start)].label));
    sync_from(ed.scene().shader);
}

void ShaderPage::turn_off(Editor& ed) {
    Scene s = ed.scene();
    s.shader = {};
    ed.replace(s, "shader: off");
    sync_from(ed.scene().shader);
}

void ShaderPage::draw(ShaderPageContext& ctx) {
    Editor& ed = ctx.editor;
    sync_from(ed.scene().shader);
    if (pending() && ctx.now - last_key_ >= kRecompileDelay) commit(ed);
    literal_hits_.clear();
    swatch_hits_.clear();
    controls_.clear();
    draw_toolbar(ctx);
    // What the renderer makes of the scene's shader: its messages, and whether it draws.
    diagnostics_.clear();
    last_good_ = false;
    const bool active = ed.scene().shader.active();
    if (active && ctx.build) {
        const StudentPrograms::Drawn d = ctx.build(ed.scene().shader);
        if (d.build) diagnostics_ = d.build->diagnostics;
        last_good_ = !d.current;
        for (int line : d.build ? d.build->unbounded_vertex_lines : std::vector<int>{})
            diagnostics_.push_back({ShaderStage::Vertex, line, "warning: this loop never ends by itself: it stops after " +
                                                                  std::to_string(kGlslLoopBudget) + " iterations"});
        for (int line : d.build ? d.build->unbounded_fragment_lines : std::vector<int>{})
            diagnostics_.push_back({ShaderStage::Fragment, line,
                                    "warning: this loop never ends by itself: it stops after " +
                                        std::to_string(kGlslLoopBudget) + " iterations, and its pixels turn magenta"});
    }
    if (active) draw_comparison(ctx);
    if (!active) {
        ImGui::TextWrapped("No shader: the model is drawn by OpenGL's fixed function (or the Phong program on p). "
                           "Start from a program above to write your own.");
        return;
    }
    const float line_h = ImGui::GetTextLineHeightWithSpacing();
    const int message_lines = std::min<int>(4, static_cast<int>(diagnostics_.size()) + (last_good_ ? 1 : 0));
    const float messages_h = (message_lines ? message_lines + 0.5f : 1.0f) * line_h;
    const float code_h = std::max(ImGui::GetContentRegionAvail().y - messages_h, 4 * line_h);
    ImGui::PushFont(ctx.style.font);
    if (numbers_mode_) draw_numbers(ctx, code_h);
    else draw_editor(ctx, code_h);
    ImGui::PopFont();
    draw_messages(ctx);
}

void ShaderPage::draw_toolbar(ShaderPageContext& ctx) {
    Editor& ed = ctx.editor;
    const auto note = [&](const std::string& label) {
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        controls_.emplace_back(label, Rect{a.x, a.y, b.x - a.x, b.y - a.y});
    };
    // A start replaces both stages (one undo step); so does Off, back to fixed function.
    const char* current = ed.scene().shader.active() ? shader_starts()[static_cast<size_t>(start_)].label : "Off";
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Start from");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::CalcTextSize("The Shader version (GLSL 3.30)").x + ImGui::GetFrameHeight() * 2);
    const bool combo = ImGui::BeginCombo("##start_from", current);
    note("Start from");
    if (combo) {
        for (const ShaderStartInfo& s : shader_starts())
            if (ImGui::Selectable(s.label, ed.scene().shader.active() && s.start == start_)) start_from(ed, s.start);
        if (ImGui::Selectable("Off (fixed function)", !ed.scene().shader.active())) turn_off(ed);
        ImGui::EndCombo();
    }
    if (!ed.scene().shader.active()) return;
    for (ShaderStage s : {ShaderStage::Vertex, ShaderStage::Fragment}) {
        if (s == ShaderStage::Fragment) ImGui::SameLine();
        const std::string label = std::string(s == ShaderStage::Vertex ? "Vertex shader" : "Fragment shader") +
                                  (dirty_[s == ShaderStage::Vertex ? 0 : 1] ? " *" : "");
        if (ImGui::Selectable(label.c_str(), tab_ == s, 0, ImGui::CalcTextSize(label.c_str()))) {
            if (tab_ != s) {
                commit(ed);
                tab_ = s;
            }
        }
        note(s == ShaderStage::Vertex ? "Vertex shader" : "Fragment shader");
    }
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
    if (ImGui::Selectable("Edit", !numbers_mode_, 0, ImGui::CalcTextSize("Edit"))) numbers_mode_ = false;
    note("Edit");
    ImGui::SameLine();
    if (ImGui::Selectable("Drag numbers", numbers_mode_, 0, ImGui::CalcTextSize("Drag numbers"))) {
        commit(ed);
        numbers_mode_ = true;
    }
    note("Drag numbers");
    if (ed.is_locked(stage_param(tab_), 0)) {
        ImGui::SameLine();
        ImGui::TextDisabled("(locked in this exercise)");
    }
}

void ShaderPage::draw_editor(ShaderPageContext& ctx, float height) {
    Editor& ed = ctx.editor;
    const ShaderStage stage = tab_;
    std::string& text = buffer();
    const float font = ImGui::GetFontSize();
    const float cw = ImGui::CalcTextSize("0").x;
    const int lines = count_lines(text);
    const float gutter = cw * 5;
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::BeginChild("##shader_scroll", ImVec2(0, height), false, ImGuiWindowFlags_HorizontalScrollbar);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    // Sized to the whole text, so the input never scrolls inside: its lines then stand beside
    // the gutter's numbers whatever the scroll.
    size_t longest = 0;
    for (size_t a = 0, b; a <= text.size(); a = b + 1) {
        b = text.find('\n', a);
        if (b == std::string::npos) b = text.size();
        longest = std::max(longest, b - a);
    }
    const float w = std::max(ImGui::GetContentRegionAvail().x - gutter, static_cast<float>(longest + 4) * cw);
    const float h = std::max(height - style.ScrollbarSize, (static_cast<float>(lines) + 1) * font + 2 * style.FramePadding.y);
    ImGui::SetCursorScreenPos(ImVec2(origin.x + gutter, origin.y));
    const bool locked = ed.is_locked(stage_param(stage), 0);
    if (refocus_) {
        ImGui::SetKeyboardFocusHere();
        refocus_ = false;
    }
    ImGuiInputTextFlags flags = ImGuiInputTextFlags_AllowTabInput;
    if (locked) flags |= ImGuiInputTextFlags_ReadOnly;
    ImGui::PushStyleColor(ImGuiCol_FrameBg, ctx.style.palette.background);
    ImGui::PushStyleColor(ImGuiCol_Text, ctx.style.palette.text);
    const bool changed = ImGui::InputTextMultiline(stage == ShaderStage::Vertex ? "##vertex" : "##fragment", &text,
                                                   ImVec2(w, h), flags);
    ImGui::PopStyleColor(2);
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    editor_rect_ = Rect{a.x, a.y, b.x - a.x, b.y - a.y};
    if (changed) {
        dirty_[stage == ShaderStage::Vertex ? 0 : 1] = true;
        last_key_ = ctx.now;
    }
    // Ctrl+Enter: ImGui ends the input on it; compile now and go on typing.
    if (ImGui::IsItemDeactivated() && ImGui::GetIO().KeyCtrl && ImGui::IsKeyDown(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
        commit(ed);
        refocus_ = true;
    }
    // The gutter: line numbers, and the lines with a message marked.
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const CodePalette& pal = ctx.style.palette;
    for (int i = 0; i < lines; ++i) {
        const float y = a.y + style.FramePadding.y + static_cast<float>(i) * font;
        bool error = false, warning = false;
        for (const GlslDiagnostic& d : diagnostics_)
            if (d.stage == stage && d.line == i + 1) (d.message.rfind("warning: ", 0) == 0 ? warning : error) = true;
        if (error || warning) {
            dl->AddRectFilled(ImVec2(origin.x, y), ImVec2(origin.x + gutter - cw * 0.5f, y + font),
                              with_alpha(error ? pal.error : pal.help, 0.35f));
            dl->AddRectFilled(ImVec2(a.x, y), ImVec2(b.x, y + font), with_alpha(error ? pal.error : pal.help, 0.12f));
        }
        const std::string n = std::to_string(i + 1);
        dl->AddText(ImVec2(origin.x + gutter - cw * (static_cast<float>(n.size()) + 1), y),
                    error ? pal.error : pal.comment, n.c_str());
    }
    ImGui::EndChild();
}

void ShaderPage::draw_numbers(ShaderPageContext& ctx, float height) {
    Editor& ed = ctx.editor;
    const ShaderStage stage = tab_;
    const std::string& text = stage_text(ed.scene().shader, stage);
    const GlslNumbers numbers = find_glsl_numbers(text);
    const std::vector<size_t> starts = line_starts(text);
    const float font = ImGui::GetFontSize();
    const float cw = ImGui::CalcTextSize("0").x;
    const float gutter = cw * 5;
    const CodePalette& pal = ctx.style.palette;
    const bool locked = ed.is_locked(stage_param(stage), 0);
    ImGui::BeginChild("##shader_numbers", ImVec2(0, height), false, ImGuiWindowFlags_HorizontalScrollbar);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    size_t longest = 0;
    for (size_t i = 0; i < starts.size(); ++i) {
        const size_t end = i + 1 < starts.size() ? starts[i + 1] - 1 : text.size();
        const float y = origin.y + static_cast<float>(i) * font;
        const std::string n = std::to_string(i + 1);
        dl->AddText(ImVec2(origin.x + gutter - cw * (static_cast<float>(n.size()) + 1), y), pal.comment, n.c_str());
        dl->AddText(ImVec2(origin.x + gutter, y), pal.text, text.c_str() + starts[i], text.c_str() + end);
        longest = std::max(longest, end - starts[i]);
    }
    auto rect_of = [&](int line, int column, size_t length) {
        return Rect{origin.x + gutter + static_cast<float>(column) * cw, origin.y + static_cast<float>(line - 1) * font,
                    static_cast<float>(length) * cw, font};
    };
    ImGuiIO& io = ImGui::GetIO();
    for (size_t k = 0; k < numbers.literals.size(); ++k) {
        const GlslLiteral& lit = numbers.literals[k];
        const Rect r = rect_of(lit.line, lit.column, lit.end - lit.begin);
        ImGui::SetCursorScreenPos(ImVec2(r.x, r.y));
        ImGui::PushID(static_cast<int>(k));
        ImGui::InvisibleButton("##literal", ImVec2(std::max(r.w, 1.0f), r.h));
        const bool hovered = ImGui::IsItemHovered(), held = ImGui::IsItemActive();
        ImGui::PopID();
        literal_hits_.push_back({r, lit.line, text.substr(lit.begin, lit.end - lit.begin)});
        dl->AddText(ImVec2(r.x, r.y), pal.number, text.c_str() + lit.begin, text.c_str() + lit.end);
        if (hovered || held)
            dl->AddRectFilled(ImVec2(r.x, r.y), ImVec2(r.x + r.w, r.y + r.h),
                              held ? pal.number_active_bg : pal.number_hover_bg);
        if (locked) continue;
        if (held && drag_literal_ < 0) {
            drag_literal_ = static_cast<int>(k);
            drag_source_ = text;
            drag_value_ = lit.value;
            drag_accum_ = 0;
            ed.begin(std::string("drag a number in the ") + stage_name(stage) + " shader");
            if (ctx.live_literal) ctx.live_literal(StudentPrograms::LiveLiteral{ed.scene().shader, stage, lit.begin, lit.end});
        }
        if (held && drag_literal_ == static_cast<int>(k) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
            // As the command window drags: right and up increase; Shift: ten times finer.
            drag_accum_ += (io.MouseDelta.x - io.MouseDelta.y) / std::max(ctx.style.content_scale, 0.1f) *
                           (io.KeyShift ? 0.1f : 1.0f);
            const double step = 0.01;
            const double value = drag_value_ + step * drag_accum_;
            const GlslNumbers at_start = find_glsl_numbers(drag_source_);
            if (static_cast<size_t>(drag_literal_) < at_start.literals.size()) {
                GlslLiteral base = at_start.literals[static_cast<size_t>(drag_literal_)];
                base.decimals = std::max(base.decimals, io.KeyShift ? 3 : 2);
                set_stage_text(ed, stage, replace_glsl_literal(drag_source_, base, value));
            }
        }
    }
    // Swatches after each colour's line.
    for (size_t k = 0; k < numbers.colours.size(); ++k) {
        const GlslColour& c = numbers.colours[k];
        const size_t line_end = static_cast<size_t>(c.line) < starts.size() ? starts[static_cast<size_t>(c.line)] - 1 : text.size();
        const size_t line_len = line_end - starts[static_cast<size_t>(c.line - 1)];
        const Rect r = rect_of(c.line, static_cast<int>(line_len) + 1, 2);
        float rgba[4] = {0, 0, 0, 1};
        for (size_t j = 0; j < c.literals.size(); ++j) rgba[j] = static_cast<float>(numbers.literals[c.literals[j]].value);
        ImGui::SetCursorScreenPos(ImVec2(r.x, r.y));
        ImGui::PushID(1000 + static_cast<int>(k));
        if (ImGui::ColorButton("##glsl_swatch", ImVec4(rgba[0], rgba[1], rgba[2], 1), ImGuiColorEditFlags_NoTooltip,
                               ImVec2(r.w, r.h)) && !locked) {
            picker_colour_ = static_cast<int>(k);
            picker_source_ = text;
            ed.begin(std::string("pick a colour in the ") + stage_name(stage) + " shader");
            ImGui::OpenPopup("##glsl_picker");
        }
        swatch_hits_.push_back({r, c.line, text.substr(c.begin, c.end - c.begin)});
        if (picker_colour_ == static_cast<int>(k) && ImGui::BeginPopup("##glsl_picker")) {
            if (ImGui::ColorPicker4("##picker", rgba, ImGuiColorEditFlags_NoAlpha | ImGuiColorEditFlags_DisplayRGB)) {
                // Each component written into the source as it was when the picker opened, the
                // last first, so that the earlier ones keep their places.
                std::string src = picker_source_;
                const GlslNumbers at_open = find_glsl_numbers(src);
                if (k < at_open.colours.size()) {
                    const GlslColour& oc = at_open.colours[k];
                    for (size_t j = oc.literals.size(); j-- > 0;) {
                        if (j == 3) continue;  // alpha stays as written
                        GlslLiteral lit = at_open.literals[oc.literals[j]];
                        lit.decimals = std::max(lit.decimals, 2);
                        src = replace_glsl_literal(src, lit, std::round(rgba[j] * 100.0) / 100.0);
                    }
                    set_stage_text(ed, stage, src);
                }
            }
            ImGui::EndPopup();
        } else if (picker_colour_ == static_cast<int>(k)) {
            picker_colour_ = -1;
            ed.end();
        }
        ImGui::PopID();
    }
    if (drag_literal_ >= 0 && !ImGui::IsMouseDown(0)) {
        drag_literal_ = -1;
        ed.end();
        if (ctx.live_literal) ctx.live_literal(std::nullopt);
    }
    ImGui::SetCursorScreenPos(origin);
    ImGui::Dummy(ImVec2(gutter + static_cast<float>(longest + 4) * cw, static_cast<float>(starts.size() + 1) * font));
    // A click on the text that is no number: type there.
    if (ImGui::IsWindowHovered() && ImGui::IsMouseClicked(0) && !ImGui::IsAnyItemHovered()) numbers_mode_ = false;
    ImGui::EndChild();
}

void ShaderPage::draw_messages(ShaderPageContext& ctx) {
    const CodePalette& pal = ctx.style.palette;
    ImGui::Separator();
    if (last_good_) {
        ImGui::PushStyleColor(ImGuiCol_Text, pal.error);
        ImGui::TextWrapped(last_good_source_.active() ? "Not built: the picture is your last shader that built."
                                                      : "Not built: nothing of yours has built yet, so fixed function draws.");
        ImGui::PopStyleColor();
    }
    int shown = 0;
    for (const GlslDiagnostic& d : diagnostics_) {
        if (++shown > 3) {
            ImGui::TextDisabled("... and %d more", static_cast<int>(diagnostics_.size()) - 3);
            break;
        }
        const bool warning = d.message.rfind("warning: ", 0) == 0;
        ImGui::PushStyleColor(ImGuiCol_Text, warning ? pal.help : pal.error);
        ImGui::TextWrapped("%s", describe(d).c_str());
        ImGui::PopStyleColor();
    }
    if (diagnostics_.empty() && !last_good_) {
        ImGui::PushStyleColor(ImGuiCol_Text, pal.help);
        ImGui::TextUnformatted(pending() ? "Typing... it compiles when you pause (Ctrl+Enter: now)."
                                         : "Built: the picture is this shader's.");
        ImGui::PopStyleColor();
    }
}

}  // namespace gt::ui
