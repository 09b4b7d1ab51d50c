// tutor_app.cpp: the two tutors, the actions every front end shares, and the frame (their models
// and lesson files, read off the UI thread: tutor_app_loading.cpp).
#include "tutor_app.h"

#include <GL/gl.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "core/models/mesh.h"
#include "core/state/params.h"
#include "ui/frame/imgui_backend.h"
#include "ui/layout_json.h"
#include "ui/ui_params.h"
#include "ui/view_panels.h"

namespace gt::ui {

namespace {

std::array<float, 4> colour_of(const ImVec4& c) { return {c.x, c.y, c.z, c.w}; }

}  // namespace

TutorApp::TutorApp(const AppOptions& opt)
    : lecture_(opt.lecture), content_scale_(opt.content_scale > 0 ? opt.content_scale : 1),
      font_path_(opt.font_path), compositor_(views_, opt.preserved_framebuffer, opt.skip_unchanged_frames),
      files_(opt.file_written, opt.open_file_picker), loads_mode_(opt.loads), loads_(opt.loads, opt.wake) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is computed, not remembered
    io.LogFilename = nullptr;
    // A steady text cursor: a blinking one would need frames forever while a field is open.
    io.ConfigInputTextCursorBlink = false;
    imgui_gl_init();

    // What the command line names wins; the last session restores the rest.
    active_ = opt.tutor ? *opt.tutor
              : opt.state ? opt.state->tutor
              : opt.session ? opt.session->active
                            : Tutor::LightMaterial;
    if (opt.session) {
        lecture_ = lecture_ || opt.session->lecture;
        lecture_panel_.panel_open = opt.session->lecture_panel;
    }
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        // r and Shift+R go back to the start: the defaults, or the state and model named.
        Scene start = opt.state && opt.state->tutor == t ? *opt.state : default_scene(t);
        if (opt.model && t == active_) start.model.name = *opt.model;
        if (opt.shader && t == active_) start.shader = *opt.shader;
        Scene s = start;
        if (opt.session && !(opt.state && opt.state->tutor == t)) {
            // Where the student left off, with the model and shader named on the command line.
            s = opt.session->scenes[static_cast<size_t>(t)];
            if (opt.model && t == active_) s.model.name = *opt.model;
            if (opt.shader && t == active_) s.shader = *opt.shader;
        }
        auto ts = std::make_unique<TutorState>(s);
        ts->initial = start;
        ts->page = tutor_pages(t).front();
        if (opt.session) {
            Page p;
            const auto pages = tutor_pages(t);
            if (parse_page_key(opt.session->pages[static_cast<size_t>(t)], p) &&
                std::find(pages.begin(), pages.end(), p) != pages.end())
                ts->page = p;
            ts->light = opt.session->selected_lights[static_cast<size_t>(t)];
        }
        if (opt.shader && t == active_) ts->page = Page::Shader;
        ts->last_good_model = default_scene(t).model.name;
        tutors_[static_cast<int>(t)] = std::move(ts);
    }
    if (!opt.startup_note.empty()) set_status(opt.startup_note);
    // A shader this window cannot build (another machine's driver, a session saved mid-typing)
    // starts off, and says why; one undo step brings it back to be fixed.
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        TutorState& ts = state(t);
        if (!ts.scene().shader.active()) continue;
        const StudentPrograms::Drawn d = renderer().student_program(ts.scene().shader);
        if (d.current) continue;
        Scene off = ts.scene();
        off.shader = {};
        const std::string why = d.build && !d.build->diagnostics.empty() ? describe(d.build->diagnostics[0]) : "it did not build";
        ts.editor.replace(off, "shader off: it did not build");
        set_status(std::string(tutor_name(t)) + "'s shader did not build here (" + why + "): it is off; Ctrl+Z brings it back.");
    }
    lesson_panel_.attach({[this](Tutor t) -> TutorState& { return state(t); }, [this](Tutor t) { set_tutor(t); },
                          [this](const std::string& s) { set_status(s); }, [this](const std::string& s) { set_note(s); },
                          [this] { command_.cancel(active().editor); },
                          [this](bool save) { files_.open_dialog(*this, save ? FileDialog::SaveAnswers : FileDialog::OpenLesson); }});
    action_host_ = {[this](Page p) { set_page(p); },
                    [this](Tutor t) { set_tutor(t); },
                    [this](bool on) { set_lecture(on); },
                    [this] { reset_page(); },
                    [this] { reset_all(); },
                    [this](bool redo) { undo(redo); },
                    [this] { copy_code(); },
                    opt.copy_link,
                    [this](FileDialog d) { files_.open_dialog(*this, d); },
                    [this] { files_.ask_for_file_to_open(*this); },
                    [this] { files_.ask_for_obj_to_open(); },
                    [this] {
                        if (session_path().empty())
                            files_.open_dialog(*this, FileDialog::SaveSession);  // the first save asks where
                        else
                            save_session(session_path());
                    },
                    [this](const std::string& name) { apply_preset(name); },
                    [this](const std::string& path) { open_model(path); },
                    [this] { more_frames(); },
                    [this] { return cancel_load(); }};
    if (opt.session) lesson_panel_.set_student(opt.session->student);
    AuthoringHost ah;
    ah.state = [this](Tutor t) -> TutorState& { return state(t); };
    ah.tutor = [this] { return active_; };
    ah.set_tutor = [this](Tutor t) { set_tutor(t); };
    ah.status = [this](const std::string& s) { set_status(s); };
    ah.note = [this](const std::string& s) { set_note(s); };
    ah.cancel_edits = [this] { command_.cancel(active().editor); };
    ah.ask_save_path = [this] { files_.open_dialog(*this, FileDialog::SaveLesson); };
    ah.redraw_whole = [this] { compositor_.invalidate(); };
    ah.lesson = &lesson_panel_;
    authoring_panel_.attach(std::move(ah));
    if (opt.lesson)
        lesson_panel_.open(opt.lesson->lesson, opt.lesson->step);
    else if (opt.session && opt.session->lesson)
        lesson_panel_.restore(*opt.session->lesson);
    if (opt.session && opt.session->authoring) authoring_panel_.restore(*opt.session->authoring);
}

TutorApp::~TutorApp() {
    lesson_panel_.release();
    authoring_panel_.release();
    imgui_gl_shutdown();
}

void TutorApp::set_content_scale(float s) {
    if (s <= 0 || s == content_scale_) return;
    content_scale_ = s;
    fonts_dirty_ = true;
}

void TutorApp::set_lecture(bool on) {
    if (on == lecture_) return;
    lecture_ = on;
    fonts_dirty_ = true;  // the style, and the atlas for the other sizes, before the next frame
    extra_frames_ = 2;
}

void TutorApp::set_tutor(Tutor t) {
    if (t == active_) return;
    // A drag in progress ends here: it belongs to the tutor being left.
    command_.cancel(active().editor);
    lecture_panel_.stop_orbit(active());
    active().editor.end();
    active_ = t;
    extra_frames_ = 2;
}

Requests TutorApp::take_requests() { return std::exchange(requests_, {}); }

void TutorApp::apply_fonts_if_needed() {
    if (!fonts_dirty_) return;
    if (!fonts_.ui || fonts_.scale != content_scale_ || fonts_.lecture != lecture_) {
        fonts_ = build_fonts(content_scale_, font_path_, lecture_);
        imgui_gl_destroy_fonts();    // NewFrame uploads the new atlas
        compositor_.invalidate();   // the same texture name may hold other glyphs now
    }
    apply_style(lecture_, content_scale_);
    ImGui::GetIO().FontDefault = lecture_ ? fonts_.ui_lecture : fonts_.ui;
    fonts_dirty_ = false;
}

// ---- actions -------------------------------------------------------------------------------

void TutorApp::set_page(Page p) {
    TutorState& ts = active();
    if (ts.page == p) return;
    if (ts.page == Page::Shader) ts.shader_page.commit(ts.editor);  // what was typed is kept
    if (is_whole_program(p) && !is_whole_program(ts.page)) ts.page_before_all_code = ts.page;
    command_.cancel(ts.editor);  // the number being dragged is not on the new page
    ts.page = p;
}

void TutorApp::undo(bool redo) {
    TutorState& ts = active();
    command_.cancel(ts.editor);
    lecture_panel_.stop_orbit(ts);  // Ctrl+Z takes back the whole orbit
    // While a lesson is written, its changes and the Editor's are one history.
    if (redo)
        authoring_panel_.redo(ts);
    else
        authoring_panel_.undo(ts);
}

void TutorApp::drop_file(const std::string& path) {
    pending_model_ = path;
    extra_frames_ = 2;
}

void TutorApp::set_status(std::string s) { status_ = {std::move(s), true, active().scene()}; }

void TutorApp::set_note(std::string s) { status_ = {std::move(s), false, active().scene()}; }

void TutorApp::reset_page() {
    TutorState& ts = active();
    command_.cancel(ts.editor);
    ts.editor.end();
    if (ts.page == Page::Shader) {
        ts.shader_page.reset(ts.editor);  // the start chosen last
        return;
    }
    // The numbers printed on the page, now or at the start (a light that is off shows fewer).
    std::set<std::pair<std::string, int>> shown;
    for (const Scene* s : {&ts.scene(), static_cast<const Scene*>(&ts.initial)})
        for (const NumberSpan& sp : page_code(*s, ts.page, screen_viewport_, {ts.light, ts.lecture_lines}).spans)
            if (!sp.param_path.empty()) shown.insert({sp.param_path, sp.component});
    ts.editor.begin(std::string("reset ") + page_title(ts.page));
    for (const auto& [path, k] : shown)
        if (const ParamDesc* p = find_param(path)) ts.editor.set(*p, k, param_value(ts.initial, *p, k));
    // lightposition's page shows the order too: where the light is given is on the page.
    if (ts.page == Page::Position || is_whole_program(ts.page))
        if (const ParamDesc* p = find_param("light_space")) ts.editor.set(*p, 0, param_value(ts.initial, *p, 0));
    ts.editor.end();
    status_.text.clear();
}

void TutorApp::reset_all() {
    TutorState& ts = active();
    command_.cancel(ts.editor);
    ts.editor.replace(ts.initial, "reset");
    ts.world_camera = WorldCamera{};
    ts.show_model_in_world = true;
    status_.text.clear();
}

void TutorApp::apply_preset(const std::string& name) {
    const auto m = find_preset(name);
    if (!m) return;
    Editor& ed = active().editor;
    command_.cancel(ed);
    // The classic presets give Ka, Kd, Ks and Se; the emission stays the student's.
    ed.begin("material " + name);
    for (int k = 0; k < 4; ++k) {
        ed.set(param("material.front.ambient"), k, m->ambient[k]);
        ed.set(param("material.front.diffuse"), k, m->diffuse[k]);
        ed.set(param("material.front.specular"), k, m->specular[k]);
    }
    ed.set(param("material.front.shininess"), 0, m->shininess);
    ed.end();
}

Session TutorApp::session() const {
    Session ses;
    ses.active = active_;
    ses.lecture = lecture_;
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        const TutorState& ts = state(t);
        ses.scenes[static_cast<size_t>(t)] = ts.scene();
        ses.pages[static_cast<size_t>(t)] = page_key(ts.page);
        ses.selected_lights[static_cast<size_t>(t)] = ts.light;
    }
    ses.lecture_panel = lecture_panel_.panel_open;
    ses.lesson = lesson_panel_.progress();
    ses.student = lesson_panel_.student();
    ses.authoring = authoring_panel_.draft();
    if (authoring_panel_.trying()) {  // a Try it is not kept: the states from before it are
        ses.lesson.reset();
        for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition})
            ses.scenes[static_cast<size_t>(t)] = *authoring_panel_.trial_scene(t);
    }
    return ses;
}

void TutorApp::apply_session(const Session& ses, const std::string& label) {
    authoring_panel_.back();  // a Try it ends
    if (ses.authoring != authoring_panel_.draft()) {
        if (ses.authoring) authoring_panel_.restore(*ses.authoring);
        else authoring_panel_.stop();
    }
    if (ses.lesson != lesson_panel_.progress()) lesson_panel_.close();  // another lesson, or none
    command_.cancel(active().editor);
    active().editor.end();
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        TutorState& ts = state(t);
        ts.editor.replace(ses.scenes[static_cast<size_t>(t)], label);  // one undo step per tutor
        Page p = ts.page;
        if (parse_page_key(ses.pages[static_cast<size_t>(t)], p)) ts.page = p;
        ts.light = ses.selected_lights[static_cast<size_t>(t)];
        ts.last_good_model = ts.scene().model.name;
    }
    lecture_panel_.panel_open = ses.lecture_panel;
    set_lecture(ses.lecture);
    set_tutor(ses.active);
    if (ses.lesson && !lesson_panel_.is_open()) lesson_panel_.restore(*ses.lesson);
    if (ses.student) lesson_panel_.set_student(ses.student);  // a session without one forgets none
    extra_frames_ = 2;
}

// ---- the parts -----------------------------------------------------------------------------

PanelContext TutorApp::panel_context() {
    return PanelContext{active(),       renderer(),     command_,      fonts_,         lecture_,
                        content_scale_, layout_.screen, layout_.world, layout_.command};
}

ActionContext TutorApp::action_context() {
    return ActionContext{action_host_,   active(),      active_,    lecture_,       panel_context(),
                         lecture_panel_, lesson_panel_, authoring_panel_, inspector_, command_, keyboard_walk_,
                         menu_bar_,      shortcuts_.open, requests_, files_.asking()};
}

void TutorApp::key(Key k) {
    ActionContext c = action_context();
    shortcuts_.key(c, k);
}

CodeStyle TutorApp::code_style(float scale) const {
    CodeStyle st;
    st.font = lecture_ ? fonts_.code_lecture : fonts_.code;
    st.font_px = st.font->FontSize * scale;
    st.line_height = std::round(st.font_px * (lecture_ ? 1.12f : 1.2f));
    st.content_scale = content_scale_;
    st.lecture = lecture_;
    st.palette = code_palette(lecture_);
    return st;
}

std::string TutorApp::layout_json() const { return ui::layout_json(*this); }

// A window rectangle (logical pixels) in GL window coordinates of this frame's framebuffer.
Viewport TutorApp::to_gl(const Rect& r) const {
    const ImGuiIO& io = ImGui::GetIO();
    const float sx = io.DisplaySize.x > 0 ? static_cast<float>(fb_width_) / io.DisplaySize.x : 1;
    const float sy = io.DisplaySize.y > 0 ? static_cast<float>(fb_height_) / io.DisplaySize.y : 1;
    Viewport vp;
    vp.x = static_cast<int>(std::lround(r.x * sx));
    vp.width = std::max(1, static_cast<int>(std::lround((r.x + r.w) * sx)) - vp.x);
    const int top = static_cast<int>(std::lround(r.y * sy));
    const int bottom = static_cast<int>(std::lround((r.y + r.h) * sy));
    vp.y = fb_height_ - bottom;  // GL's origin is bottom left
    vp.height = std::max(1, bottom - top);
    return vp;
}

// ---- the frame -----------------------------------------------------------------------------

void TutorApp::build_frame(int fb_width, int fb_height) {
    fb_width_ = fb_width;
    fb_height_ = fb_height;
    apply_fonts_if_needed();
    // The keyboard alone walks the menus and panels (the code has a focus of its own: the
    // table's Tab and arrows, ui/shell/actions.h), where the platform maps the keys ImGui
    // needs for it (a GLFW window does; an offscreen user may not).
    ImGuiIO& io = ImGui::GetIO();
    if (io.KeyMap[ImGuiKey_Space] >= 0)
        io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
    else
        io.ConfigFlags &= ~ImGuiConfigFlags_NavEnableKeyboard;
    imgui_gl_new_frame();
    ImGui::NewFrame();
    apply_finished_loads();  // before anything draws: the new model from this frame on
    if (pending_model_) {
        open_model(*pending_model_);
        pending_model_.reset();
    }
    check_model(active());
    if (!status_.text.empty() && active().scene() != status_.scene) status_.text.clear();  // until the next edit
    build_ui();
    ImGui::Render();
    ++build_count_;
    if (extra_frames_ > 0) --extra_frames_;
}

bool TutorApp::draw_frame() {
    const bool drew = compositor_.draw(frame_input());
    if (const std::string note = views_.take_note(); !note.empty()) set_status(note);
    return drew;
}

// What the compositor draws: the views' keys, the cleared backdrop, ImGui's draw data, and
// the moments to read pixels back (the inspector's pixel, a PNG).
FrameInput TutorApp::frame_input() {
    FrameInput in;
    in.fb_width = fb_width_;
    in.fb_height = fb_height_;
    const Viewport screen = to_gl(layout_.screen), world = to_gl(layout_.world);
    const float line_width = lecture_ ? 2.5f * content_scale_ : content_scale_;
    const bool shader_page = active().page == Page::ShaderVersion;
    in.views = {views_.key(false, active(), screen, world, line_width, shader_page),
                views_.key(true, active(), screen, world, line_width, shader_page)};
    for (ViewKey& k : in.views) k.scene.model = drawn_model(active(), k.scene.model);
    if (!in.views[0].gl33) {
        in.views[0].compare = lesson_panel_.compare_key();  // an exercise: the target too
        // The Shader page compares the student's shader with GL's own, when asked.
        if (!in.views[0].compare && active().page == Page::Shader)
            in.views[0].compare = active().shader_page.compare_key(active().scene());
    }
    // The menu bar's and the command window's backgrounds are cleared rather than drawn by
    // ImGui (menu_bar.cpp and command_panel.cpp draw them transparent).
    const ImGuiStyle& style = ImGui::GetStyle();
    in.backdrop = {colour_of(style.Colors[ImGuiCol_WindowBg]), colour_of(style.Colors[ImGuiCol_MenuBarBg]),
                   to_gl(layout_.menu), to_gl(layout_.command)};
    in.ui = ImGui::GetDrawData();
    in.readback_due = files_.png_pending() || inspector_.readback_due();
    in.after_views = [this] {
        PanelContext pc = panel_context();
        inspector_.after_draw(pc, screen_viewport_);  // the pixel read back before ImGui draws over it
        files_.capture_png_if_pending(*this, false);  // the screen view, before ImGui draws its label over it
    };
    in.after_ui = [this] { files_.capture_png_if_pending(*this, true); };
    return in;
}

void TutorApp::redraw_whole() { compositor_.redraw_whole(ImGui::GetDrawData()); }

bool TutorApp::settling() const {
    if (extra_frames_ > 0 || pending_model_ || loads_.busy() || files_.png_pending() || inspector_.readback_due() ||
        lesson_panel_.settling() || authoring_panel_.settling())
        return true;
    // A window that appears is measured unseen for a frame or two (auto-resize, popups).
    if (const ImGuiContext* g = ImGui::GetCurrentContext())
        for (const ImGuiWindow* w : g->Windows)
            if (w->Active && (w->HiddenFramesCanSkipItems > 0 || w->HiddenFramesCannotSkipItems > 0 ||
                              w->HiddenFramesForRenderOnly > 0))
                return true;
    return false;
}

void TutorApp::draw_views_only(int fb_width, int fb_height) {
    fb_width_ = fb_width;
    fb_height_ = fb_height;
    views_.draw_both(active(), to_gl(layout_.screen), to_gl(layout_.world),
                     lecture_ ? 2.5f * content_scale_ : content_scale_);
}

void TutorApp::build_ui() {
    command_.apply_drag_motion(active().editor);  // before anything shows the value
    keyboard_walk_.apply();  // a panel Tab went into: its first control, before it is drawn
    // A student's shader that does not build: the last of theirs that did draws instead, and
    // the screen view says so.
    bool shader_stale = false;
    if (const StudentShader& sh = active().scene().shader; sh.active()) {
        const StudentPrograms::Drawn drawn = renderer().student_program(sh);
        active().shader_page.observe(sh, drawn.current);
        renderer().set_student_fallback(active().shader_page.last_good());
        shader_stale = !drawn.current;
    }
    {
        PanelContext pc = panel_context();
        lecture_panel_.update(pc, ImGui::GetIO().DeltaTime);  // the orbit's step, before the code is printed
        lesson_panel_.update(pc);  // the live score, a refused edit's reason
        authoring_panel_.update(pc);  // the checks, the selected exercise measured
    }
    // Writing a lesson: the selected step's free numbers marked, a click frees or locks one.
    if (authoring_panel_.shown() && !authoring_panel_.trying())
        command_.set_free_marks(FreeMarks{[this](const ParamDesc& p, int c) { return authoring_panel_.is_free(p, c); },
                                          [this](const ParamDesc& p, int c) { authoring_panel_.toggle_free(p, c); }});
    else
        command_.set_free_marks(std::nullopt);
    built_tutor_ = active_;
    built_scene_ = active().scene();
    layout_window();
    {
        ActionContext c = action_context();
        menu_bar_.draw(c);
    }
    // Thin lines between the three parts.
    ImDrawList* bg = ImGui::GetBackgroundDrawList();
    const ImU32 line = ImGui::GetColorU32(ImGuiCol_Border, lecture_ ? 1.0f : 0.6f);
    const float lw = lecture_ ? 2.0f : 1.0f;
    for (const Rect* r : {&layout_.screen, &layout_.world, &layout_.command})
        bg->AddRect(ImVec2(r->x, r->y), ImVec2(r->x + r->w, r->y + r->h), line, 0, 0, lw);
    command_panel_.draw(*this);
    view_panel(*this, "##screen_view", layout_.screen, true);
    if (shader_stale) {
        const char* text = active().shader_page.last_good().active()
                               ? "Your shader does not build: this is the last one that did (h: the errors)"
                               : "Your shader does not build: fixed function draws (h: the errors)";
        const Rect& r = layout_.screen;
        const float y = r.y + 2 * ImGui::GetTextLineHeightWithSpacing();
        ImDrawList* dl = ImGui::GetForegroundDrawList();
        const CodePalette pal = code_palette(lecture_);
        dl->AddText(ImVec2(r.x + 9, y + 1), IM_COL32(0, 0, 0, 230), text);
        dl->AddText(ImVec2(r.x + 8, y), pal.error, text);
    }
    view_panel(*this, "##world_view", layout_.world, false);
    {
        PanelContext pc = panel_context();
        lecture_panel_.draw(pc);
        lesson_panel_.draw(pc);
        authoring_panel_.draw(pc);
        inspector_.draw(pc);
        if (const std::string n = lecture_panel_.fallback_note(pc); !n.empty() && status_.text.empty()) set_status(n);
    }
    if (loads_.busy()) {
        const LoadShown shown{loads_.what(), loads_.fraction(), ImGui::GetTime() - loads_.started_at()};
        if (progress_overlay_.draw(shown, layout_.screen, lecture_)) cancel_load();
    } else {
        progress_overlay_.hide();
    }
    files_.obj_dialog(*this);
    shortcuts_.window();
    files_.file_dialog(*this);
}

// Measures the command window from the code of every page of this tutor, so switching pages
// does not move the views; and with the light given before and after gluLookAt, so s does not
// either. The extent only grows (a number gaining a digit) until the font changes.
void TutorApp::layout_window() {
    TutorState& ts = active();
    const ImGuiIO& io = ImGui::GetIO();
    const ImGuiStyle& style = ImGui::GetStyle();
    const CodeStyle unit = code_style(1.0f);
    if (ts.code_extent_font_px != unit.font_px) {
        ts.code_extent = {0, 0};
        ts.code_extent_font_px = unit.font_px;
    }
    for (const Scene& variant : layout_variants(ts.scene(), ts.lecture_lines))
        for (Page p : tutor_pages(active_)) {
            if (is_whole_program(p)) continue;  // it scales to fit instead (see command_panel.cpp)
            const CodeSize s = measure_code(page_code(variant, p, Viewport{}, {ts.light, ts.lecture_lines}).text, unit);
            ts.code_extent.width = std::max(ts.code_extent.width, s.width);
            ts.code_extent.height = std::max(ts.code_extent.height, s.height);
        }
    const CodeSize code = ts.code_extent;
    const float ui_line = ImGui::GetTextLineHeightWithSpacing();
    const float chrome_h = 2 * style.WindowPadding.y + ImGui::GetFrameHeightWithSpacing() + 2 * ui_line +
                           2 * style.ItemSpacing.y + style.ScrollbarSize;
    LayoutInput li;
    li.width = io.DisplaySize.x;
    li.height = io.DisplaySize.y;
    li.menu_height = ImGui::GetFrameHeight();
    li.code_width = code.width;
    li.code_height = code.height;
    // The chrome (tabs, help line, padding) keeps its size when the code is scaled to fit.
    li.chrome_width = 2 * style.WindowPadding.x + style.ScrollbarSize;
    li.chrome_height = chrome_h;
    layout_ = compute_layout(li);
    if (is_whole_program(ts.page) && layout_.command_below) {
        // The whole program is several times taller than a page: below the views it would be a
        // strip of tiny text, so this page lays the window out for its own code (beside them).
        const CodeSize all = measure_code(page_code(ts.scene(), ts.page, Viewport{}).text, unit);
        li.code_width = std::max(li.code_width, all.width);
        li.code_height = std::max(li.code_height, all.height);
        layout_ = compute_layout(li);
    }
    screen_viewport_ = to_gl(layout_.screen);
}

}  // namespace gt::ui
