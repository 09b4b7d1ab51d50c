// shader_page.h: the Shader page of the command window, both tutors: the student's own GLSL,
// vertex and fragment tabs, started from one of core/shader/shader_starts.h's programs.
//   - Typing edits a copy; about 300 ms after the last key (Ctrl+Enter at once) the copy becomes
//     the scene's shader through the tutor's Editor (one undo step each time), and the renderer
//     builds it. Errors of both stages are listed and marked at their lines in the gutter, in
//     the student's own numbering; while the source does not build, the last program that did
//     keeps drawing, and the page says so.
//   - Numbers mode draws the source as code whose float literals drag as the command window's
//     numbers do (Shift: fine; one drag one undo step) and whose vec3/vec4 colours of literals
//     in [0, 1] have a swatch that opens a colour picker.
// It touches only what ShaderPageContext hands it: the Editor, the renderer's build of the
// shader, the code style and the clock.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/shader/glsl_literals.h"
#include "core/shader/shader_starts.h"
#include "core/shader/student_program.h"
#include "core/state/editor.h"
#include "ui/command_window.h"
#include "ui/layout.h"
#include "ui/lessons/compare_key.h"
#include "ui/lessons/lesson_scorer.h"
#include "ui/view_renderer.h"

namespace gt::ui {

struct ShaderPageContext {
    Editor& editor;                         // the active tutor's: the shader is part of its state
    // What the renderer draws for a shader (StudentPrograms::get, with its context current).
    std::function<StudentPrograms::Drawn(const StudentShader&)> build;
    CodeStyle style;
    double now = 0;                         // seconds, for the recompile's delay
    // The renderer that scores the shader against a reference (nullptr: no live score).
    ViewRenderer* renderer = nullptr;
    bool in_exercise = false;               // the lesson compares with its target instead
    // A literal is being dragged, or no longer (nullopt): the renderer draws its values
    // through one program (StudentPrograms::set_live_literal); unset where it cannot.
    std::function<void(std::optional<StudentPrograms::LiveLiteral>)> live_literal;
};

// What a student's shader is compared with outside an exercise: GL's own pipeline per vertex
// (Gouraud, which per-pixel Phong never matches exactly) or GL's equation per pixel (which a
// correct Phong shader matches).
enum class ShaderReference { None, FixedFunction, EquationPerPixel };
const char* shader_reference_label(ShaderReference r);
// The scene drawn as the reference: `s` without its shader, shaded as `r` says.
Scene reference_scene(const Scene& s, ShaderReference r);

class ShaderPage {
public:
    // Draws the page at the ImGui cursor, filling the space it has.
    void draw(ShaderPageContext& ctx);

    // Typed text waits for its recompile: the platform keeps drawing frames until it is due.
    bool pending() const { return dirty_[0] || dirty_[1]; }
    // Makes the typed text the shader now (Ctrl+Enter; leaving the page).
    void commit(Editor& ed);
    // A start: both stages replaced as one undo step ("Start from" and Reset).
    void start_from(Editor& ed, ShaderStart start);
    ShaderStart start() const { return start_; }
    // Reset (r on the page): back to the start chosen last.
    void reset(Editor& ed) { start_from(ed, start_); }
    // Turns the shader off: the model is drawn as `shading` says again (one undo step).
    void turn_off(Editor& ed);

    // What the renderer made of the scene's shader this frame: one that built is the one to
    // draw while a later edit does not build.
    void observe(const StudentShader& shader, bool built) {
        if (built) last_good_source_ = shader;
    }
    const StudentShader& last_good() const { return last_good_source_; }

    // The screen view's comparison while the page compares (nullopt: it does not).
    std::optional<CompareKey> compare_key(const Scene& scene) const;
    ShaderReference reference() const { return reference_; }
    void set_reference(ShaderReference r) { reference_ = r; }
    void set_compare_mode(CompareMode m) { compare_mode_ = m; }
    std::optional<double> live_mean() const { return live_mean_; }

    ShaderStage tab() const { return tab_; }
    void set_tab(ShaderStage s) { tab_ = s; }
    bool numbers_mode() const { return numbers_mode_; }
    void set_numbers_mode(bool on) { numbers_mode_ = on; }
    bool dragging() const { return drag_literal_ >= 0; }

    // Seconds from the last key to the recompile.
    static constexpr double kRecompileDelay = 0.3;

    // What the last frame drew, for the layout JSON and tests that click: each literal's
    // rectangle (numbers mode), each colour's swatch, the editor's rectangle, the error lines.
    struct LiteralHit {
        Rect rect;
        int line = 0;
        std::string text;
    };
    const std::vector<LiteralHit>& literal_hits() const { return literal_hits_; }
    const std::vector<LiteralHit>& swatch_hits() const { return swatch_hits_; }
    Rect editor_rect() const { return editor_rect_; }
    // The toolbar's controls by label ("Edit", "Drag numbers", "Vertex shader", ...).
    const std::vector<std::pair<std::string, Rect>>& controls() const { return controls_; }
    const std::vector<GlslDiagnostic>& diagnostics() const { return diagnostics_; }
    bool drawing_last_good() const { return last_good_; }

private:
    void sync_from(const StudentShader& scene_shader);
    void draw_toolbar(ShaderPageContext& ctx);
    void draw_editor(ShaderPageContext& ctx, float height);
    void draw_numbers(ShaderPageContext& ctx, float height);
    void draw_messages(ShaderPageContext& ctx);
    void draw_comparison(ShaderPageContext& ctx);
    void set_stage_text(Editor& ed, ShaderStage stage, const std::string& text);
    std::string& buffer() { return buffer_[tab_ == ShaderStage::Vertex ? 0 : 1]; }

    std::array<std::string, 2> buffer_;  // vertex, fragment: what is typed
    std::array<bool, 2> dirty_{false, false};
    StudentShader synced_;               // the scene's shader the buffers last came from
    double last_key_ = 0;
    ShaderStage tab_ = ShaderStage::Fragment;
    ShaderStart start_ = ShaderStart::LecturePhong;
    bool numbers_mode_ = false;
    bool refocus_ = false;               // Ctrl+Enter: keep typing where the caret was
    // A literal being dragged: its index, the source and value when the drag began.
    int drag_literal_ = -1;
    std::string drag_source_;
    double drag_value_ = 0;
    float drag_accum_ = 0;
    int picker_colour_ = -1;             // the colour whose picker is open
    std::string picker_source_;
    std::vector<LiteralHit> literal_hits_, swatch_hits_;
    std::vector<std::pair<std::string, Rect>> controls_;
    Rect editor_rect_{};
    std::vector<GlslDiagnostic> diagnostics_;
    bool last_good_ = false;
    StudentShader last_good_source_;
    ShaderReference reference_ = ShaderReference::None;
    CompareMode compare_mode_ = CompareMode::SideBySide;
    LessonScorer scorer_;                 // the live score against the reference
    std::optional<double> live_mean_;
    std::optional<Scene> live_for_;       // the scene the live score is of
};

}  // namespace gt::ui
