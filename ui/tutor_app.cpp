// tutor_app.cpp: the menu bar, the command window and the two views of both tutors.
#include "tutor_app.h"

#include <GL/gl.h>
#include <imgui.h>
#include <imgui_internal.h>
#ifdef __EMSCRIPTEN__
#include <backends/imgui_impl_opengl3.h>
#else
#include <backends/imgui_impl_opengl2.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <nlohmann/json.hpp>
#include <string_view>

#include "core/models/mesh.h"
#include "core/state/params.h"

namespace gt::ui {

namespace {

// A pixel rectangle in GL window coordinates.
Viewport to_viewport(const PixelRect& r, int fb_h) { return {r.x0, fb_h - r.y1, r.x1 - r.x0, r.y1 - r.y0}; }

const ParamDesc& param(const char* path) {
    const ParamDesc* p = find_param(path);
    IM_ASSERT(p && "a parameter the UI needs is missing from the table");
    return *p;
}

nlohmann::json rect_json(const Rect& r) { return {r.x, r.y, r.w, r.h}; }

// ImGui's renderer backend: OpenGL 2 on the desktop (fixed function draws the views there),
// OpenGL 3 in its WebGL 2 dialect in the web page.
#ifdef __EMSCRIPTEN__
void imgui_gl_init() { ImGui_ImplOpenGL3_Init("#version 300 es"); }
void imgui_gl_shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
void imgui_gl_new_frame() { ImGui_ImplOpenGL3_NewFrame(); }
void imgui_gl_render(ImDrawData* d) { ImGui_ImplOpenGL3_RenderDrawData(d); }
void imgui_gl_destroy_fonts() { ImGui_ImplOpenGL3_DestroyFontsTexture(); }
#else
void imgui_gl_init() { ImGui_ImplOpenGL2_Init(); }
void imgui_gl_shutdown() { ImGui_ImplOpenGL2_Shutdown(); }
void imgui_gl_new_frame() { ImGui_ImplOpenGL2_NewFrame(); }
void imgui_gl_render(ImDrawData* d) { ImGui_ImplOpenGL2_RenderDrawData(d); }
void imgui_gl_destroy_fonts() { ImGui_ImplOpenGL2_DestroyFontsTexture(); }
#endif

// Wraps a rotation angle into the parameter's (-360, 360) so that the model can spin forever.
float wrap_degrees(float a) { return std::fmod(a, 360.0f); }

}  // namespace

TutorApp::TutorApp(const AppOptions& opt)
    : lecture_(opt.lecture), content_scale_(opt.content_scale > 0 ? opt.content_scale : 1),
      font_path_(opt.font_path), skip_unchanged_(opt.skip_unchanged_frames), file_written_(opt.file_written),
      open_file_picker_(opt.open_file_picker), preserve_(opt.preserved_framebuffer) {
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
        Scene s = start;
        if (opt.session && !(opt.state && opt.state->tutor == t)) {
            // Where the student left off, with the model named on the command line.
            s = opt.session->scenes[static_cast<size_t>(t)];
            if (opt.model && t == active_) s.model.name = *opt.model;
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
        ts->last_good_model = default_scene(t).model.name;
        tutors_[static_cast<int>(t)] = std::move(ts);
    }
    if (!opt.startup_note.empty()) set_status(opt.startup_note);
    lesson_panel_.attach({[this](Tutor t) -> TutorState& { return state(t); }, [this](Tutor t) { set_tutor(t); },
                          [this](const std::string& s) { set_status(s); }, [this](const std::string& s) { set_note(s); },
                          [this] { command_.cancel(active().editor); },
                          [this](bool save) { open_dialog(save ? FileDialog::SaveAnswers : FileDialog::OpenLesson); }});
    if (opt.lesson)
        lesson_panel_.open(opt.lesson->lesson, opt.lesson->step);
    else if (opt.session && opt.session->lesson)
        lesson_panel_.restore(*opt.session->lesson);
}

TutorApp::~TutorApp() {
    lesson_panel_.release();
    for (ViewCache& c : view_cache_) c.release();
    renderer_.clear_cache();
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

Requests TutorApp::take_requests() {
    Requests r = requests_;
    requests_ = {};
    return r;
}

void TutorApp::apply_fonts_if_needed() {
    if (!fonts_dirty_) return;
    if (!fonts_.ui || fonts_.scale != content_scale_ || fonts_.lecture != lecture_) {
        fonts_ = build_fonts(content_scale_, font_path_, lecture_);
        imgui_gl_destroy_fonts();  // NewFrame uploads the new atlas
        force_draw_ = true;        // the same texture name may hold other glyphs now
    }
    apply_style(lecture_, content_scale_);
    ImGui::GetIO().FontDefault = lecture_ ? fonts_.ui_lecture : fonts_.ui;
    fonts_dirty_ = false;
}

void TutorApp::key(Key k) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || command_.typing()) return;  // the key is text for a field
    // While a dialog asks for something, only Esc (which closes it) is not for the dialog.
    if (dialog_kind_ != FileDialog::None || dialog_request_ != FileDialog::None || open_dialog_) {
        if (k != Key::Escape) return;
    }
    TutorState& ts = active();
    const bool lm = active_ == Tutor::LightMaterial;
    extra_frames_ = 2;
    switch (k) {
    case Key::M:
        if (lm)
            set_page(Page::Material);
        else
            ts.show_model_in_world = !ts.show_model_in_world;
        break;
    case Key::L:
        if (lm) set_page(Page::LightModel);
        break;
    case Key::S:
        if (lm) {
            set_page(Page::Spotlight);
        } else {
            // The lesson of lightposition: the same numbers, given before gluLookAt, are in
            // eye coordinates and the light moves with the eye.
            command_.cancel(ts.editor);
            const ParamDesc& p = param("light_space");
            const LightSpace next = ts.scene().light_space == LightSpace::World ? LightSpace::Eye : LightSpace::World;
            ts.editor.set(p, 0, static_cast<float>(next));
        }
        break;
    case Key::R: reset_page(); break;
    case Key::T:
        set_tutor(lm ? Tutor::LightPosition : Tutor::LightMaterial);
        break;
    case Key::Escape:
        if (show_shortcuts_) {  // Esc closes the shortcuts first
            show_shortcuts_ = false;
            break;
        }
        if (command_.picking_colour() || open_dialog_ || dialog_kind_ != FileDialog::None ||
            dialog_request_ != FileDialog::None || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId))
            break;  // Esc closes the popup (ImGui sees the key too), it does not quit
        requests_.quit = true;
        break;
    case Key::Lecture: set_lecture(!lecture_); break;
    case Key::Fullscreen: requests_.toggle_fullscreen = true; break;
    case Key::Undo: undo(false); break;
    case Key::Redo: undo(true); break;
    case Key::C:
    case Key::V: {
        const Page whole = k == Key::C ? Page::AllCode : Page::ShaderVersion;
        if (ts.page == whole)
            set_page(is_whole_program(ts.page_before_all_code) ? tutor_pages(active_).front() : ts.page_before_all_code);
        else
            set_page(whole);
        break;
    }
    case Key::ResetAll: reset(); break;
    case Key::Help: show_shortcuts_ = !show_shortcuts_; break;
    case Key::SaveSession:
        if (session_path_.empty())
            open_dialog(FileDialog::SaveSession);  // the first save asks where
        else
            save_session(session_path_);
        break;
    case Key::OpenFile: ask_for_file_to_open(); break;
    case Key::CopyCode: copy_code(); break;
    case Key::ExportCode: open_dialog(FileDialog::Export); break;
    case Key::SaveScreenPng: open_dialog(FileDialog::ScreenPng); break;
    case Key::SaveWindowPng: open_dialog(FileDialog::WindowPng); break;
    default: {
        PanelContext pc = panel_context();  // the lecture's keys (ui/lecture_panel.h)
        if (!lesson_panel_.key(k, pc) && !lecture_panel_.key(k, pc)) inspector_.key(k);
        break;
    }
    }
}

void TutorApp::set_page(Page p) {
    TutorState& ts = active();
    if (ts.page == p) return;
    if (is_whole_program(p) && !is_whole_program(ts.page)) ts.page_before_all_code = ts.page;
    command_.cancel(ts.editor);  // the number being dragged is not on the new page
    ts.page = p;
}

void TutorApp::undo(bool redo) {
    TutorState& ts = active();
    command_.cancel(ts.editor);
    lecture_panel_.stop_orbit(ts);  // Ctrl+Z takes back the whole orbit
    if (redo)
        ts.editor.redo();
    else
        ts.editor.undo();
}

void TutorApp::drop_file(const std::string& path) {
    pending_model_ = path;
    extra_frames_ = 2;
}

void TutorApp::set_status(std::string s) {
    status_ = std::move(s);
    status_error_ = true;
    status_scene_ = active().scene();
}

void TutorApp::reset() {
    TutorState& ts = active();
    command_.cancel(ts.editor);
    ts.editor.replace(ts.initial, "reset");
    ts.world_camera = WorldCamera{};
    ts.show_model_in_world = true;
    status_.clear();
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

// Loads a model before it becomes the state, so a bad file leaves the previous model intact
// and says why in the help line.
void TutorApp::open_model(const std::string& path) {
    TutorState& ts = active();
    ModelChoice choice = ts.scene().model;
    choice.name = path;
    try {
        const Mesh& m = renderer_.mesh(choice);
        command_.cancel(ts.editor);
        ts.editor.set_text(param("model.name"), path);
        ts.last_good_model = path;
        set_status(m.warnings.empty() ? std::string() : m.warnings.front());
    } catch (const std::exception& e) {
        set_status(e.what());
    }
}

// A state file may name a model that does not load; fall back rather than draw nothing.
void TutorApp::check_model(TutorState& ts) {
    try {
        renderer_.mesh(ts.scene().model);
        ts.last_good_model = ts.scene().model.name;
    } catch (const std::exception& e) {
        ts.editor.set_text(param("model.name"), ts.last_good_model);
        set_status(e.what());
    }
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

Viewport TutorApp::to_gl(const Rect& r, int fb_w, int fb_h) const {
    const ImGuiIO& io = ImGui::GetIO();
    const float sx = io.DisplaySize.x > 0 ? static_cast<float>(fb_w) / io.DisplaySize.x : 1;
    const float sy = io.DisplaySize.y > 0 ? static_cast<float>(fb_h) / io.DisplaySize.y : 1;
    Viewport vp;
    vp.x = static_cast<int>(std::lround(r.x * sx));
    vp.width = std::max(1, static_cast<int>(std::lround((r.x + r.w) * sx)) - vp.x);
    const int top = static_cast<int>(std::lround(r.y * sy));
    const int bottom = static_cast<int>(std::lround((r.y + r.h) * sy));
    vp.y = fb_h - bottom;  // GL's origin is bottom left
    vp.height = std::max(1, bottom - top);
    return vp;
}

bool TutorApp::frame(int fb_width, int fb_height) {
    fb_width_ = fb_width;
    fb_height_ = fb_height;
    apply_fonts_if_needed();
    imgui_gl_new_frame();
    ImGui::NewFrame();
    if (pending_model_) {
        open_model(*pending_model_);
        pending_model_.reset();
    }
    check_model(active());
    if (!status_.empty() && active().scene() != status_scene_) status_.clear();  // until the next edit
    build_ui();
    ImGui::Render();
    ++build_count_;
    if (extra_frames_ > 0) --extra_frames_;

    // Nothing to draw when the frame would be the one on screen: the same draw data over the
    // same views, and nothing to read back from the framebuffer.
    const size_t background = background_signature(fb_width, fb_height);
    const size_t ui = ui_signature(background);
    const std::array<ViewKey, 2> keys = {view_key(false, fb_width, fb_height), view_key(true, fb_width, fb_height)};
    // The views on screen are these keys' pictures whether or not their cache holds them: the
    // frame after a drag event, the same again, draws nothing instead of rendering the views
    // a second time (the cache keeps a picture once it is rendered twice: at the next frame
    // that must draw, a hover say).
    const bool views_on_screen = last_drawn_keys_ && *last_drawn_keys_ == keys;
    if (skip_unchanged_ && !force_draw_ && views_on_screen && ui == last_ui_signature_ && !pending_png_ &&
        !inspector_.readback_due())
        return false;
    bool full = !preserve_ || force_draw_ || !last_drawn_keys_ || background != last_background_;
    std::array<bool, 2> views = {true, true};
    std::vector<PixelRect> damage = find_damage(keys, full, views);
    force_draw_ = false;
    last_ui_signature_ = ui;
    last_background_ = background;
    last_drawn_keys_ = keys;
    damage_gl_.clear();
    for (const PixelRect& r : damage)
        damage_gl_.push_back(to_viewport(r, fb_height));
    // Nothing changed after all (what differs is clipped away): the framebuffer holds the frame.
    if (damage.empty() && !pending_png_ && !inspector_.readback_due()) return !skip_unchanged_;

    paint(keys, full, damage, views, true);
    ++frame_count_;
    if (!full) ++partial_frames_;
    return true;
}

namespace {

PixelRect to_pixels(const Viewport& vp, int fb_h) {
    return {vp.x, fb_h - vp.y - vp.height, vp.x + vp.width, fb_h - vp.y};
}

// Framebuffer scales at which an integer pixel divided by the scale and multiplied back is
// the same integer, so that ImGui's backend scissors exactly the rectangles cleared.
bool exact_scale(float s) { return s == 1.0f || s == 2.0f; }

// The pixels ImGui's OpenGL backends scissor a draw command to, as they compute them.
PixelRect backend_scissor(const ImVec4& clip, const ImDrawData& dd, int fb_h) {
    const ImVec2 off = dd.DisplayPos, sc = dd.FramebufferScale;
    const float x0 = (clip.x - off.x) * sc.x, y0 = (clip.y - off.y) * sc.y;
    const float x1 = (clip.z - off.x) * sc.x, y1 = (clip.w - off.y) * sc.y;
    if (x1 <= x0 || y1 <= y0) return {};
    const int gx = static_cast<int>(x0), gy = static_cast<int>(static_cast<float>(fb_h) - y1);
    const int gw = static_cast<int>(x1 - x0), gh = static_cast<int>(y1 - y0);
    return {gx, fb_h - gy - gh, gx + gw, fb_h - gy};
}

}  // namespace

std::vector<PixelRect> TutorApp::find_damage(const std::array<ViewKey, 2>& keys, bool& full,
                                             std::array<bool, 2>& views) {
    const ImDrawData* dd = ImGui::GetDrawData();
    views = {true, true};
    view_scissor_ = {};
    if (!dd || !exact_scale(dd->FramebufferScale.x) || !exact_scale(dd->FramebufferScale.y) ||
        dd->DisplayPos.x != std::floor(dd->DisplayPos.x) || dd->DisplayPos.y != std::floor(dd->DisplayPos.y))
        full = true;
    if (full) {
        ui_damage_.forget();
        if (dd && preserve_) ui_damage_.diff(*dd, fb_width_, fb_height_);  // what the next frame compares with
        return {{0, 0, fb_width_, fb_height_}};
    }
    std::vector<PixelRect> damage = ui_damage_.diff(*dd, fb_width_, fb_height_);
    std::array<PixelRect, 2> rect;
    for (size_t v = 0; v < 2; ++v) {
        rect[v] = to_pixels(keys[v].viewport, fb_height_);
        views[v] = keys[v] != (*last_drawn_keys_)[v];
    }
    // The screen view's pixels are read back (the inspector, a PNG) before ImGui draws over it.
    const bool readback = pending_png_ || inspector_.readback_due();
    if (readback) views[0] = true;
    // When only the lighting changed (a light or a material dragged), only the pixels of the
    // model and of the light's marker change: the rest of a view is the same before and after.
    std::array<std::optional<PixelRect>, 2> part;
    for (size_t v = 0; v < 2; ++v) {
        if (!views[v] || (v == 0 && readback)) continue;
        const ViewKey& before = (*last_drawn_keys_)[v];
        try {
            part[v] = changed_view_part(keys[v], model_box(keys[v].scene.model), before,
                                        model_box(before.scene.model), fb_height_);
        } catch (const ModelError&) {
        }
        if (part[v] && part[v]->empty()) views[v] = false;
    }
    for (size_t v = 0; v < 2; ++v)
        if (views[v]) damage.push_back(part[v] ? *part[v] : rect[v]);
    // A view under a changed part of the UI is cleared there, so it is drawn again (from its
    // cached picture when it holds one) and all of it joins the damage.
    const auto box_of = [&](size_t v) {  // the bounding box of a view's damaged pixels
        PixelRect b{};
        for (const PixelRect& r : damage) b = b.united(r.intersection(rect[v]));
        return b;
    };
    for (bool more = true; more;) {
        simplify_rects(damage, 8);
        more = false;
        // A view drawn in part is drawn inside that box, all of which is then damage (ImGui
        // draws over all of it).
        for (size_t v = 0; v < 2 && !more; ++v) {
            if (!views[v] || !part[v]) continue;
            const PixelRect b = box_of(v);
            if (std::none_of(damage.begin(), damage.end(), [&](const PixelRect& r) { return r.intersection(b) == b; })) {
                damage.push_back(b);
                more = true;
            }
        }
        if (more) continue;
        for (size_t v = 0; v < 2; ++v) {
            if (views[v]) continue;
            for (const PixelRect& r : damage)
                if (r.intersects(rect[v])) {
                    views[v] = more = true;
                    damage.push_back(rect[v]);
                    break;
                }
        }
    }
    for (size_t v = 0; v < 2; ++v)
        if (views[v] && part[v]) {
            const PixelRect b = box_of(v);
            if (b != rect[v]) view_scissor_[v] = b;
        }
    return damage;
}

// The model's box, kept for the models drawn lately.
Box TutorApp::model_box(const ModelChoice& m) {
    for (const auto& [model, box] : model_boxes_)
        if (model == m) return box;
    const Box box = mesh_box(renderer_.mesh(m));  // loaded already: a view was drawn with it
    if (model_boxes_.size() >= 4) model_boxes_.erase(model_boxes_.begin());
    model_boxes_.emplace_back(m, box);
    return box;
}

// ImGui's draw data drawn once per rectangle, each command clipped to it and given only its
// triangles that reach into it: the pixels of a full frame inside the rectangles, and none
// outside. Each command's clip rectangle is first snapped to the pixels the backend scissors
// it to in a full frame.
void TutorApp::render_imgui_in(const std::vector<PixelRect>& rects) {
    ImDrawData* dd = ImGui::GetDrawData();
    if (!dd || rects.empty()) return;
    const int fb_h = static_cast<int>(dd->DisplaySize.y * dd->FramebufferScale.y);
    struct Saved {
        ImVec4 clip;
        unsigned elems;
    };
    std::vector<Saved> saved;
    std::vector<std::vector<ImDrawIdx>> indices(static_cast<size_t>(dd->CmdListsCount));
    for (int n = 0; n < dd->CmdListsCount; ++n) {
        const ImDrawList* dl = dd->CmdLists[n];
        indices[static_cast<size_t>(n)].assign(dl->IdxBuffer.Data, dl->IdxBuffer.Data + dl->IdxBuffer.Size);
        for (const ImDrawCmd& cmd : dl->CmdBuffer) saved.push_back({cmd.ClipRect, cmd.ElemCount});
    }
    const ImVec2 off = dd->DisplayPos, sc = dd->FramebufferScale;
    auto display_rect = [&](const PixelRect& p) {
        return ImVec4(static_cast<float>(p.x0) / sc.x + off.x, static_cast<float>(p.y0) / sc.y + off.y,
                      static_cast<float>(p.x1) / sc.x + off.x, static_cast<float>(p.y1) / sc.y + off.y);
    };
    for (const PixelRect& r : rects) {
        size_t k = 0;
        for (int n = 0; n < dd->CmdListsCount; ++n) {
            ImDrawList* dl = dd->CmdLists[n];
            const std::vector<ImDrawIdx>& idx = indices[static_cast<size_t>(n)];
            for (ImDrawCmd& cmd : dl->CmdBuffer) {
                const Saved& was = saved[k++];
                const PixelRect c = backend_scissor(was.clip, *dd, fb_h).intersection(r);
                cmd.ElemCount = 0;
                if (!c.empty()) {
                    // The triangles whose bounding box (a pixel wider) meets the rectangle, in order.
                    const ImDrawVert* v = dl->VtxBuffer.Data + cmd.VtxOffset;
                    ImDrawIdx* out = dl->IdxBuffer.Data + cmd.IdxOffset;
                    for (unsigned t = 0; t + 3 <= was.elems; t += 3) {
                        const ImDrawIdx* tri = idx.data() + cmd.IdxOffset + t;
                        if (!triangle_pixels(v[tri[0]].pos, v[tri[1]].pos, v[tri[2]].pos, off, sc).intersects(c))
                            continue;
                        std::copy(tri, tri + 3, out + cmd.ElemCount);
                        cmd.ElemCount += 3;
                    }
                }
                cmd.ClipRect = cmd.ElemCount == 0 ? ImVec4(0, 0, 0, 0) : display_rect(c);
            }
        }
        imgui_gl_render(dd);
    }
    size_t k = 0;
    for (int n = 0; n < dd->CmdListsCount; ++n) {
        ImDrawList* dl = dd->CmdLists[n];
        std::copy(indices[static_cast<size_t>(n)].begin(), indices[static_cast<size_t>(n)].end(), dl->IdxBuffer.Data);
        for (ImDrawCmd& cmd : dl->CmdBuffer) {
            cmd.ClipRect = saved[k].clip;
            cmd.ElemCount = saved[k++].elems;
        }
    }
}

// The frame's pixels: the backgrounds, the views flagged, ImGui's draw data; everywhere
// (full) or only inside the damage rectangles.
void TutorApp::paint(const std::array<ViewKey, 2>& keys, bool full, const std::vector<PixelRect>& damage,
                     std::array<bool, 2> views, bool readbacks) {
    // The menu bar's and the command window's backgrounds are cleared rather than drawn by
    // ImGui: on software GL a blended, textured quad over a third of the window costs more
    // than everything else in the frame. The whole framebuffer is cleared at once (software GL
    // clears a whole buffer without shading a pixel; a scissored clear is a drawn quad), then
    // the small menu bar; the views clear their own rectangles. A frame that draws only what
    // changed clears just those rectangles.
    const ImGuiStyle& style = ImGui::GetStyle();
    const ImVec4& bg = style.Colors[ImGuiCol_WindowBg];
    const ImVec4& menu_bg = style.Colors[ImGuiCol_MenuBarBg];
    if (full) {
        glClearColor(bg.x, bg.y, bg.z, 1);
        glDisable(GL_SCISSOR_TEST);  // the whole buffer, whatever the last frame left on
        glClear(GL_COLOR_BUFFER_BIT);
        clear_rect(layout_.menu, menu_bg, fb_width_, fb_height_);
    } else {
        const PixelRect menu = to_pixels(to_gl(layout_.menu, fb_width_, fb_height_), fb_height_);
        // Not where a view is drawn again: it clears its own rectangle.
        std::vector<PixelRect> background = damage;
        for (size_t v = 0; v < 2; ++v) {
            if (!views[v]) continue;
            std::vector<PixelRect> rest;
            for (const PixelRect& r : background)
                for (const PixelRect& p : subtract(r, to_pixels(keys[v].viewport, fb_height_))) rest.push_back(p);
            background.swap(rest);
        }
        for (const PixelRect& r : background) {
            clear_pixels(r, bg, fb_height_);
            clear_pixels(r.intersection(menu), menu_bg, fb_height_);
        }
    }
    draw_views_cached(keys, views);
    if (readbacks) {
        PanelContext pc = panel_context();
        inspector_.after_draw(pc, screen_viewport_);  // the pixel read back before ImGui draws over it
        capture_png_if_pending(false);  // the screen view, before ImGui draws its label over it
    }
    if (full)
        imgui_gl_render(ImGui::GetDrawData());
    else
        render_imgui_in(damage);
    if (readbacks) capture_png_if_pending(true);
}

void TutorApp::redraw_whole() {
    if (!last_drawn_keys_) return;
    invalidate_view_cache();
    view_scissor_ = {};
    paint(*last_drawn_keys_, true, {}, {true, true}, false);
}

bool TutorApp::settling() const {
    if (extra_frames_ > 0 || pending_model_ || pending_png_ || inspector_.readback_due()) return true;
    // A window that appears is measured unseen for a frame or two (auto-resize, popups).
    if (const ImGuiContext* g = ImGui::GetCurrentContext())
        for (const ImGuiWindow* w : g->Windows)
            if (w->Active && (w->HiddenFramesCanSkipItems > 0 || w->HiddenFramesCannotSkipItems > 0 ||
                              w->HiddenFramesForRenderOnly > 0))
                return true;
    return false;
}

namespace {

void mix_hash(size_t& h, const void* data, size_t size) {
    const size_t v = std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(data), size));
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
}

}  // namespace

// What the cleared backgrounds depend on: a change redraws the whole framebuffer.
size_t TutorApp::background_signature(int fb_w, int fb_h) const {
    size_t h = 0;
    const int fb[2] = {fb_w, fb_h};
    mix_hash(h, fb, sizeof fb);
    const ImGuiStyle& style = ImGui::GetStyle();
    mix_hash(h, &style.Colors[ImGuiCol_MenuBarBg], sizeof(ImVec4));
    mix_hash(h, &style.Colors[ImGuiCol_WindowBg], sizeof(ImVec4));
    for (const Rect* r : {&layout_.menu, &layout_.command}) mix_hash(h, r, sizeof *r);
    return h;
}

// Everything the frame's pixels depend on besides the views: ImGui's draw data (every
// vertex, index, clip rectangle and texture) over the backgrounds' signature.
size_t TutorApp::ui_signature(size_t background) const {
    size_t h = background;
    auto mix = [&h](const void* data, size_t size) { mix_hash(h, data, size); };
    const ImDrawData* dd = ImGui::GetDrawData();
    if (!dd) return h;
    mix(&dd->DisplayPos, sizeof dd->DisplayPos);
    mix(&dd->DisplaySize, sizeof dd->DisplaySize);
    mix(&dd->FramebufferScale, sizeof dd->FramebufferScale);
    for (int i = 0; i < dd->CmdListsCount; ++i) {
        const ImDrawList* dl = dd->CmdLists[i];
        mix(dl->VtxBuffer.Data, static_cast<size_t>(dl->VtxBuffer.Size) * sizeof(ImDrawVert));
        mix(dl->IdxBuffer.Data, static_cast<size_t>(dl->IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : dl->CmdBuffer) {
            mix(&cmd.ClipRect, sizeof cmd.ClipRect);
            mix(&cmd.TextureId, sizeof cmd.TextureId);
            const unsigned counts[3] = {cmd.VtxOffset, cmd.IdxOffset, cmd.ElemCount};
            mix(counts, sizeof counts);
        }
    }
    return h;
}

ViewKey TutorApp::view_key(bool world, int fb_w, int fb_h) {
    TutorState& ts = active();
    ViewKey k;
    k.world = world;
    k.scene = ts.scene();
    k.viewport = to_gl(world ? layout_.world : layout_.screen, fb_w, fb_h);
    k.line_width = lecture_ ? 2.5f * content_scale_ : content_scale_;
    k.renderer_generation = renderer_.generation();
    k.gl33 = !world && screen_by_gl33();
    if (!world && !k.gl33) k.compare = lesson_panel_.compare_key();  // an exercise: the target beside
    if (world) {
        const Viewport screen = to_gl(layout_.screen, fb_w, fb_h);
        k.camera = ts.world_camera;
        k.screen_aspect = static_cast<float>(screen.width) / static_cast<float>(screen.height);
        k.show_model = ts.show_model_in_world;
    }
    return k;
}

// The views as frame() draws them: each from its cached picture when that is still what it
// shows, else rendered. A picture is kept once the view renders the same twice running: while
// a drag or an orbit changes it every frame, a copy would only cost (on software GL a copy of
// the pixels costs about half a render).
void TutorApp::draw_views_cached(const std::array<ViewKey, 2>& keys, std::array<bool, 2> draw) {
    for (bool world : {false, true}) {
        const int v = world ? 1 : 0;
        if (!draw[static_cast<size_t>(v)]) continue;
        ViewCache& cache = view_cache_[v];
        const ViewKey& key = keys[static_cast<size_t>(v)];
        if (cache.holds(key)) {
            cache.draw();
            continue;
        }
        glLineWidth(key.line_width);
        ++view_renders_;
        bool drawn_by_gl33 = false;
        if (key.gl33) {
            try {
                gl33_.draw_screen_view(key.scene, key.viewport);
                drawn_by_gl33 = true;
            } catch (const ModelError&) {
                throw;
            } catch (const std::exception& e) {
                gl33_failed_ = true;  // no GLSL 3.30 here: fixed function draws from now on
                set_status(std::string("The shader version's screen view is drawn by fixed function: ") + e.what());
            }
        }
        // Only a part of the view: the rest of it on screen is this picture already.
        const std::optional<PixelRect>& part = view_scissor_[static_cast<size_t>(v)];
        if (part && !drawn_by_gl33) {
            renderer_.set_scissor(to_viewport(*part, fb_height_));
            ++view_parts_;
        }
        if (world)
            renderer_.draw_world_view(key.scene, key.viewport, key.camera, key.screen_aspect, key.show_model);
        else if (key.compare)
            lesson_panel_.compare_view().draw(renderer_, key.scene, *key.compare, key.viewport,
                                              part ? std::optional(to_viewport(*part, fb_height_)) : std::nullopt);
        else if (!drawn_by_gl33)
            renderer_.draw_screen_view(key.scene, key.viewport);
        renderer_.set_scissor(std::nullopt);
        // The render may have built a program or geometry: key it by what it was drawn with.
        ViewKey drawn = key;
        drawn.renderer_generation = renderer_.generation();
        drawn.gl33 = drawn_by_gl33;
        if (part) {
            // What is outside the part still has the last frame's UI over it: not a picture to keep.
            last_rendered_[v].reset();
        } else if (last_rendered_[v] && *last_rendered_[v] == drawn) {
            cache.store(drawn);
            last_rendered_[v].reset();
        } else {
            last_rendered_[v] = drawn;
        }
    }
}

bool TutorApp::screen_by_gl33() const {
    return !gl33_failed_ && tutors_[static_cast<size_t>(active_)]->page == Page::ShaderVersion;
}

void TutorApp::clear_pixels(const PixelRect& r, const ImVec4& colour, int fb_h) const {
    if (r.empty()) return;
    glEnable(GL_SCISSOR_TEST);
    const Viewport v = to_viewport(r, fb_h);
    glScissor(v.x, v.y, v.width, v.height);
    glClearColor(colour.x, colour.y, colour.z, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

void TutorApp::clear_rect(const Rect& r, const ImVec4& colour, int fb_w, int fb_h) const {
    clear_pixels(to_pixels(to_gl(r, fb_w, fb_h), fb_h), colour, fb_h);
}

void TutorApp::draw_views_only(int fb_width, int fb_height) {
    TutorState& ts = active();
    const Viewport screen = to_gl(layout_.screen, fb_width, fb_height);
    const Viewport world = to_gl(layout_.world, fb_width, fb_height);
    // Lecture: lines a projector does not wash out (the render core leaves the width alone).
    glLineWidth(lecture_ ? 2.5f * content_scale_ : content_scale_);
    renderer_.draw_screen_view(ts.scene(), screen);
    renderer_.draw_world_view(ts.scene(), world, ts.world_camera,
                              static_cast<float>(screen.width) / static_cast<float>(screen.height),
                              ts.show_model_in_world);
}

void TutorApp::build_ui() {
    TutorState& ts = active();
    const ImGuiIO& io = ImGui::GetIO();
    const ImGuiStyle& style = ImGui::GetStyle();
    {
        PanelContext pc = panel_context();
        lecture_panel_.update(pc, io.DeltaTime);  // the orbit's step, before the code is printed
        lesson_panel_.update(pc);                 // the live score, a refused edit's reason
    }

    // Measure the command window from the code of every page of this tutor, so switching
    // pages does not move the views; and with the light given before and after gluLookAt, so
    // s does not either. The extent only grows (a number gaining a digit) until the font changes.
    const CodeStyle unit = code_style(1.0f);
    if (ts.code_extent_font_px != unit.font_px) {
        ts.code_extent = {0, 0};
        ts.code_extent_font_px = unit.font_px;
    }
    for (const Scene& variant : layout_variants(ts.scene(), ts.lecture_lines))
        for (Page p : tutor_pages(active_)) {
            if (is_whole_program(p)) continue;  // it scales to fit instead (see command_panel)
            const CodeSize s = measure_code(page_code(variant, p, Viewport{}, {ts.light, ts.lecture_lines}).text, unit);
            ts.code_extent.width = std::max(ts.code_extent.width, s.width);
            ts.code_extent.height = std::max(ts.code_extent.height, s.height);
        }
    const CodeSize code = ts.code_extent;
    const float ui_line = ImGui::GetTextLineHeightWithSpacing();
    const float chrome_h = 2 * style.WindowPadding.y + ImGui::GetFrameHeightWithSpacing() +
                           2 * ui_line + 2 * style.ItemSpacing.y + style.ScrollbarSize;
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
    screen_viewport_ = to_gl(layout_.screen, fb_width_, fb_height_);

    menu_bar();
    // Thin lines between the three parts.
    ImDrawList* bg = ImGui::GetBackgroundDrawList();
    const ImU32 line = ImGui::GetColorU32(ImGuiCol_Border, lecture_ ? 1.0f : 0.6f);
    const float lw = lecture_ ? 2.0f : 1.0f;
    for (const Rect* r : {&layout_.screen, &layout_.world, &layout_.command})
        bg->AddRect(ImVec2(r->x, r->y), ImVec2(r->x + r->w, r->y + r->h), line, 0, 0, lw);
    command_panel();
    view_panel("##screen_view", layout_.screen, true);
    view_panel("##world_view", layout_.world, false);
    {
        PanelContext pc = panel_context();
        lecture_panel_.draw(pc);
        lesson_panel_.draw(pc);
        inspector_.draw(pc);
        if (const std::string n = lecture_panel_.fallback_note(pc); !n.empty() && status_.empty()) set_status(n);
    }
    open_model_dialog();
    shortcuts_window();
    file_dialog();
}

void TutorApp::menu_bar() {
    TutorState& ts = active();
    // Transparent: frame() clears the bar's rectangle (see there).
    ImGui::PushStyleColor(ImGuiCol_MenuBarBg, ImVec4(0, 0, 0, 0));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
    const bool open = ImGui::BeginMainMenuBar();
    ImGui::PopStyleColor(2);
    if (!open) return;
    // The two tutors, as tabs: each keeps its own state.
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        const bool selected = active_ == t;
        if (ImGui::MenuItem(tutor_name(t), nullptr, selected)) set_tutor(t);
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        tutor_tab_rects_[static_cast<int>(t)] = {a.x, a.y, b.x - a.x, b.y - a.y};
    }
    ImGui::TextDisabled("|");
    // The menus, each a label and its items. What does not fit in the bar (a small window, the
    // classic tutors' 587x587, lecture fonts) folds into a last menu "More", so every menu is
    // always reachable.
    struct TopMenu {
        const char* label;
        std::function<void()> items;
    };
    const std::vector<TopMenu> menus = {
        {"File", [&] {
             if (ImGui::MenuItem("Open session or state...", "Ctrl+O")) ask_for_file_to_open();
             if (ImGui::MenuItem("Save session", "Ctrl+S")) key(Key::SaveSession);
             if (ImGui::MenuItem("Save session as...")) open_dialog(FileDialog::SaveSession);
             ImGui::Separator();
             if (ImGui::MenuItem("Open OBJ...")) ask_for_obj_to_open();
             ImGui::Separator();
             if (ImGui::MenuItem("Save screen view as PNG...", "F12")) open_dialog(FileDialog::ScreenPng);
             if (ImGui::MenuItem("Save window as PNG...", "Shift+F12")) open_dialog(FileDialog::WindowPng);
             ImGui::Separator();
             if (ImGui::MenuItem("Reset this page", "r")) reset_page();
             if (ImGui::MenuItem("Reset everything", "Shift+R")) reset();
             ImGui::Separator();
             if (ImGui::MenuItem("Quit", "Esc")) requests_.quit = true;
         }},
        {"Edit", [&] {
             const std::string u = "Undo " + ts.editor.undo_label(), r = "Redo " + ts.editor.redo_label();
             if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, ts.editor.can_undo())) undo(false);
             if (ImGui::MenuItem(r.c_str(), "Ctrl+Y", false, ts.editor.can_redo())) undo(true);
         }},
        {"Export", [&] {
             if (ImGui::MenuItem("Copy code", "Ctrl+C")) copy_code();
             if (ImGui::MenuItem("Export C file...", "Ctrl+E")) open_dialog(FileDialog::Export);
         }},
        {"Page", [&] {
             for (Page p : tutor_pages(active_)) {
                 const char* shortcut = p == Page::Material ? "m" : p == Page::LightModel ? "l"
                                      : p == Page::Spotlight ? "s" : p == Page::AllCode ? "c"
                                      : p == Page::ShaderVersion ? "v" : nullptr;
                 if (ImGui::MenuItem(page_title(p), shortcut, ts.page == p)) set_page(p);
             }
         }},
        {"Material", [&] {
             for (const MaterialPreset& m : material_presets())
                 if (ImGui::MenuItem(m.name)) apply_preset(m.name);
         }},
        {"Model", [&] {
             const auto model_item = [&](const std::string& n) {
                 const bool chosen = ImGui::MenuItem(n.c_str(), nullptr, ts.scene().model.name == n);
                 const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
                 model_menu_items_[n] = {a.x, a.y, b.x - a.x, b.y - a.y};
                 if (chosen) open_model(n);
             };
             for (const std::string& n : builtin_model_names()) model_item(n);
             ImGui::Separator();  // the classic tutors' OBJ models, shipped in the data folder
             for (const std::string& n : classic_model_names()) model_item(n);
             ImGui::Separator();
             if (!is_builtin_model(ts.scene().model.name) && !is_classic_model(ts.scene().model.name))
                 ImGui::MenuItem(ts.scene().model.name.c_str(), nullptr, true, false);
             if (ImGui::MenuItem("Open OBJ...")) ask_for_obj_to_open();
         }},
        {"Lights", [&] {
             PanelContext pc = panel_context();
             lecture_panel_.lights_menu_items(pc);
         }},
        {"Lecture", [&] {
             PanelContext pc = panel_context();
             lecture_panel_.lecture_menu_items(pc);
         }},
        {"Lesson", [&] {
             PanelContext pc = panel_context();
             lesson_panel_.menu_items(pc);
         }},
        {"View", [&] {
             if (ImGui::MenuItem("Lecture mode", "F5", lecture_)) set_lecture(!lecture_);
             if (ImGui::MenuItem("Fullscreen", "F11")) requests_.toggle_fullscreen = true;
             ImGui::MenuItem("Model in world view", active_ == Tutor::LightPosition ? "m" : nullptr,
                             &ts.show_model_in_world);
             if (ImGui::MenuItem("Reset world view")) ts.world_camera = WorldCamera{};
         }},
        {"Help", [&] {
             if (ImGui::MenuItem("Keyboard shortcuts", "F1", show_shortcuts_)) show_shortcuts_ = !show_shortcuts_;
         }},
    };
    // A menu in the bar takes its label and the bar's spacing on both sides.
    const ImGuiStyle& style = ImGui::GetStyle();
    auto width_of = [&](const char* label) { return ImGui::CalcTextSize(label).x + 2 * style.ItemSpacing.x; };
    const float bar_right = ImGui::GetWindowContentRegionMax().x;
    float x = ImGui::GetCursorPosX();
    size_t in_bar = menus.size();
    {
        float total = 0;
        for (const TopMenu& m : menus) total += width_of(m.label);
        if (x + total > bar_right) {
            const float room = bar_right - x - width_of(kMoreMenu);
            float used = 0;
            in_bar = 0;
            while (in_bar < menus.size() && used + width_of(menus[in_bar].label) <= room)
                used += width_of(menus[in_bar++].label);
        }
    }
    menu_rects_.clear();
    auto note = [&](const char* label, bool folded, bool open) {
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        menu_rects_.push_back({label, Rect{a.x, a.y, b.x - a.x, b.y - a.y}, folded, open});
        if (!std::strcmp(label, "Lights") || !std::strcmp(label, "Lecture")) lecture_panel_.note_menu(label);
        if (!std::strcmp(label, "Model") && !open) {  // once open, its items note themselves
            model_menu_items_.clear();
            model_menu_items_["Model"] = {a.x, a.y, b.x - a.x, b.y - a.y};
        }
    };
    for (size_t i = 0; i < in_bar; ++i) {
        const bool open = ImGui::BeginMenu(menus[i].label);
        note(menus[i].label, false, open);
        if (open) {
            menus[i].items();
            ImGui::EndMenu();
        }
    }
    if (in_bar < menus.size()) {
        const bool open = ImGui::BeginMenu(kMoreMenu);
        note(kMoreMenu, false, open);
        if (open) {
            for (size_t i = in_bar; i < menus.size(); ++i) {
                const bool sub = ImGui::BeginMenu(menus[i].label);
                note(menus[i].label, true, sub);
                if (sub) {
                    menus[i].items();
                    ImGui::EndMenu();
                }
            }
            ImGui::EndMenu();
        } else {
            for (size_t i = in_bar; i < menus.size(); ++i) menu_rects_.push_back({menus[i].label, Rect{}, true, false});
        }
    }
    {
        PanelContext pc = panel_context();
        lecture_panel_.light_strip(pc);  // Light 0 1 ... 7 at the right end
    }
    ImGui::EndMainMenuBar();
}

void TutorApp::command_panel() {
    TutorState& ts = active();
    const Rect& r = layout_.command;
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
    // No background: frame() clears the rectangle, which is far cheaper on software GL.
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    ImGui::Begin("##command", nullptr, fixed);
    // Page tabs (lightmaterial) or what the page teaches (lightposition).
    auto page_tab = [&](Page p, const char* key) {
        const std::string label = std::string(page_title(p)) + key;
        if (ImGui::Selectable(label.c_str(), ts.page == p, 0, ImVec2(ImGui::CalcTextSize(label.c_str()).x, 0)))
            set_page(p);
    };
    auto tab_key = [&](Page p, int i) {
        static const char* keys[] = {" (m)", " (l)", " (s)"};
        if (p == Page::AllCode) return " (c)";
        if (p == Page::ShaderVersion) return " (v)";
        return active_ == Tutor::LightMaterial && i < 3 ? keys[i] : "";
    };
    if (active_ == Tutor::LightMaterial || is_whole_program(ts.page)) {
        int i = 0;
        for (Page p : tutor_pages(active_)) {
            if (i) ImGui::SameLine();
            page_tab(p, tab_key(p, i));
            ++i;
        }
    } else {
        const char* what = "";
        switch (ts.scene().light_space) {
        case LightSpace::World: what = "The light is given after gluLookAt: it stays put in the world. (s: swap)"; break;
        case LightSpace::Eye: what = "The light is given before gluLookAt: it moves with the eye. (s: swap)"; break;
        case LightSpace::Object: what = "The light is given with the model's rotation: it turns with the model. (s: swap)"; break;
        }
        ImGui::TextUnformatted(what);
        ImGui::SameLine();
        ImGui::TextDisabled("|");
        ImGui::SameLine();
        page_tab(Page::AllCode, " (c)");
        ImGui::SameLine();
        page_tab(Page::ShaderVersion, " (v)");
    }
    const float help_h = 2 * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
    ImGui::BeginChild("##code", ImVec2(0, -help_h), false, ImGuiWindowFlags_HorizontalScrollbar);
    shown_code_ = page_code(ts.scene(), ts.page, screen_viewport_, {ts.light, ts.lecture_lines});
    float scale = layout_.code_scale;
    if (is_whole_program(ts.page)) {
        // The whole program is taller than any page the layout was measured for: shrink it to
        // fit, but not below a readable size (then the child scrolls).
        const CodeSize full = measure_code(shown_code_.text, code_style(1.0f));
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        const float fit = std::min(avail.x / std::max(full.width, 1.0f), avail.y / std::max(full.height, 1.0f));
        const float smallest = (lecture_ ? 20.0f : 11.0f) * content_scale_ / code_style(1.0f).font_px;
        scale = std::clamp(fit, std::min(smallest, layout_.code_scale), layout_.code_scale);
    }
    command_.draw(shown_code_, ts.editor, code_style(scale),
                  std::string(tutor_name(active_)) + "/" + page_key(ts.page) + "/light" +
                      std::to_string(ts.light) + (ts.lecture_lines ? "/lecture" : ""));
    ImGui::EndChild();
    ImGui::Separator();
    ImGui::PushTextWrapPos(0);
    const CodePalette pal = code_palette(lecture_);
    if (!command_.error().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, pal.error);
        ImGui::TextUnformatted(command_.error().c_str());
        ImGui::PopStyleColor();
    } else if (!status_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, status_error_ ? pal.error : pal.help);
        ImGui::TextUnformatted(status_.c_str());
        ImGui::PopStyleColor();
    } else if (!command_.help().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, pal.help);
        ImGui::TextUnformatted(command_.help().c_str());
        ImGui::PopStyleColor();
    } else {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[lecture_ ? ImGuiCol_Text : ImGuiCol_TextDisabled]);
        ImGui::TextUnformatted(active_ == Tutor::LightMaterial
                                   ? "Drag a number (Shift: fine), double-click: type it, right-click a colour: "
                                     "picker. m l s c v: pages, r: reset page, Ctrl+Z: undo, F1: all keys."
                                   : "Drag a number (Shift: fine), double-click: type it. s: swap the order, "
                                     "m: model in world view, c: all code, v: shader version, r: reset page, F1: all keys.");
        ImGui::PopStyleColor();
    }
    ImGui::PopTextWrapPos();
    ImGui::End();
}

void TutorApp::view_panel(const char* id, const Rect& r, bool screen) {
    TutorState& ts = active();
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
    // Transparent: the render core draws the view under it; the window only takes the mouse.
    ImGui::Begin(id, nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                     ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse |
                     ImGuiWindowFlags_NoFocusOnAppearing);
    ImGui::InvisibleButton("##area", ImVec2(std::max(r.w, 1.0f), std::max(r.h, 1.0f)));
    const bool active = ImGui::IsItemActive();
    // Only motion after the press turns anything: on the press's own frame the delta is the
    // pointer's jump to the view (a tap on a touch screen, a pen, a presenter's remote).
    const ImVec2 d = ImGui::IsItemActivated() ? ImVec2(0, 0) : io.MouseDelta;
    PanelContext pc = panel_context();
    if (screen && inspector_.screen_view_input(pc)) {
        // Inspector mode (i): the press picks pixels instead of turning the model.
    } else if (screen) {
        // Dragging the picture turns the model (glRotatef), one edit step per drag; a click
        // without a drag inspects the pixel (ui/inspector_panel.h).
        if (ImGui::IsItemActivated()) ts.editor.begin("rotate model");
        if (active && (d.x != 0 || d.y != 0)) {
            const ParamDesc& rot = param("rotation");
            const float k = 0.5f / content_scale_;
            ts.editor.set(rot, 1, wrap_degrees(ts.scene().rotation[1] + d.x * k));
            ts.editor.set(rot, 0, wrap_degrees(ts.scene().rotation[0] + d.y * k));
        }
        if (ImGui::IsItemDeactivated()) ts.editor.end();
    } else {
        // Orbiting the world view is a way of looking, not an edit of the scene.
        if (active && (d.x != 0 || d.y != 0)) {
            ts.world_camera.yaw -= d.x * 0.4f / content_scale_;
            ts.world_camera.pitch = std::clamp(ts.world_camera.pitch + d.y * 0.4f / content_scale_, -89.0f, 89.0f);
        }
        if (ImGui::IsItemHovered() && io.MouseWheel != 0)
            ts.world_camera.distance =
                std::clamp(ts.world_camera.distance * std::pow(0.9f, io.MouseWheel), 2.0f, 60.0f);
    }
    if (ImGui::IsItemHovered() || active)
        ImGui::SetMouseCursor(active ? ImGuiMouseCursor_ResizeAll : ImGuiMouseCursor_Hand);
    // The view's name in its corner, with a shadow so it reads on any clear colour.
    const char* label = !screen            ? "World-space view (drag: orbit, wheel: zoom)"
                        : inspector_.mode ? "Screen-space view (inspector: click or drag to read a pixel; i: off)"
                        : screen_by_gl33() ? "Screen-space view (drawn by these shaders)"
                                           : "Screen-space view (drag: rotate the model, click: inspect)";
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 at(r.x + 8, r.y + 6);
    dl->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 200), label);
    dl->AddText(at, IM_COL32(255, 255, 255, 230), label);
    ImGui::End();
    ImGui::PopStyleVar(2);
}

void TutorApp::open_model_dialog() {
    if (open_dialog_) {
        ImGui::OpenPopup("Open OBJ");
        open_dialog_ = false;
    }
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 36, 0), ImGuiCond_Appearing);
    if (ImGui::BeginPopupModal("Open OBJ", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::TextUnformatted("A Wavefront .obj file (or drop one on the window):");
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        ImGui::SetNextItemWidth(-1);
        const bool enter = ImGui::InputText("##path", path_buf_, sizeof path_buf_,
                                            ImGuiInputTextFlags_EnterReturnsTrue);
        if (!status_.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, code_palette(lecture_).error);
            ImGui::TextWrapped("%s", status_.c_str());
            ImGui::PopStyleColor();
        }
        if (ImGui::Button("Open") || enter) {
            open_model(path_buf_);
            if (status_.empty() || active().scene().model.name == path_buf_) ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

std::string TutorApp::layout_json() const {
    using nlohmann::json;
    const ImGuiIO& io = ImGui::GetIO();
    json j;
    j["frame"] = frame_count_;
    j["view_renders"] = view_renders_;
    j["partial_frames"] = partial_frames_;
    j["view_parts"] = view_parts_;
    j["dragging"] = command_.dragging();
    j["tutor"] = tutor_name(active_);
    const TutorState& ts = *tutors_[static_cast<int>(active_)];
    j["page"] = page_title(ts.page);
    j["screen_pipeline"] = screen_by_gl33() ? "gl33" : "fixed";
    j["lecture"] = lecture_;
    j["content_scale"] = content_scale_;
    j["window"] = {io.DisplaySize.x, io.DisplaySize.y};
    j["menu"] = rect_json(layout_.menu);
    j["screen"] = rect_json(layout_.screen);
    j["world"] = rect_json(layout_.world);
    j["command"] = rect_json(layout_.command);
    j["command_below"] = layout_.command_below;
    const CodeStyle st = code_style(layout_.code_scale);
    j["code_font_px"] = st.font_px;
    j["code_line_height"] = st.line_height;
    j["monospaced_ttf"] = fonts_.monospaced_ttf;
    j["tabs"] = {{"lightmaterial", rect_json(tutor_tab_rects_[0])},
                 {"lightposition", rect_json(tutor_tab_rects_[1])}};
    json spans = json::array();
    for (const SpanHit& h : command_.hits())
        spans.push_back({{"path", h.param_path}, {"component", h.component}, {"bool", h.is_bool},
                         {"text", h.text}, {"rect", rect_json(h.rect)}, {"locked", h.locked}});
    j["spans"] = spans;
    j["code"] = shown_code_.text;
    j["help"] = command_.help();
    j["error"] = command_.error();
    j["undo_depth"] = ts.editor.undo_depth();
    j["light"] = ts.light;
    j["lecture_panel"] = rect_json(lecture_panel_.panel_rect());
    j["shader_window"] = rect_json(lecture_panel_.shader_rect());
    j["inspector"] = rect_json(inspector_.panel_rect());
    j["dialog"] = dialog_name();
    j["status"] = status_;
    j["status_is_error"] = status_error_;
    j["session_path"] = session_path_;
    j["line_highlights"] = command_.line_highlights();
    json menus = json::array();
    for (const MenuRect& m : menu_rects_)
        menus.push_back({{"label", m.label}, {"rect", rect_json(m.rect)}, {"folded", m.folded}, {"open", m.open}});
    j["menus"] = menus;
    j["builds"] = build_count_;
    if (const LessonPanel& lp = lesson_panel_; lp.is_open()) {  // the lesson's step, score and widgets
        json items = json::object();
        for (const auto& [id, r] : lp.items()) items[id] = rect_json(r);
        j["lesson"] = {{"step", lp.step()}, {"steps", lp.steps()}, {"panel", rect_json(lp.panel_rect())},
                       {"items", items}, {"verdict", lp.verdict()}, {"live_scores", lp.live_scores()},
                       {"passed", lp.last_check() && lp.last_check()->passed}};
        if (lp.live_mean()) j["lesson"]["live_mean"] = *lp.live_mean();
    }
    j["text_input"] = io.WantTextInput;  // a text field has the keyboard
    return j.dump();
}

}  // namespace gt::ui

namespace gt::ui {

// Every shortcut in one table, over the middle of the window: the help line has room for a few.
void TutorApp::shortcuts_window() {
    if (!show_shortcuts_) return;
    static constexpr const char* kShortcuts[][2] = {
        {"drag a number", "change it (Shift: fine steps)"},
        {"double-click / Ctrl-click", "type a value (Enter: set, Esc: cancel)"},
        {"right-click a colour", "colour picker"},
        {"drag in the screen view", "rotate the model; a click inspects the pixel"},
        {"drag / wheel in the world view", "orbit / zoom"},
        {"m  l  s  c", "lightmaterial pages: material, light model, spotlight, all code"},
        {"v", "the shader version: the same code in OpenGL 3.3 core and GLSL, line by line"},
        {"s  (lightposition)", "swap gluLookAt and glLightfv: the light moves with the eye"},
        {"m  (lightposition)", "the model in the world view on or off"},
        {"t", "the other tutor"},
        {"r  /  Shift+R", "reset the page / the whole tutor"},
        {"Ctrl+Z  /  Ctrl+Shift+Z, Ctrl+Y", "undo / redo"},
        {"Ctrl+C  /  Ctrl+E", "copy the code / export a .c file"},
        {"Ctrl+S  /  Ctrl+O", "save the session / open a session or state file"},
        {"F12  /  Shift+F12", "save the screen view / the window as PNG"},
        {"0 .. 7", "select a light"},
        {"f  w  p", "flat or smooth, wireframe, Gouraud / Phong / split"},
        {"a  i  g  F6", "orbit the light, inspector mode, shader source, lecture panel"},
        {"F5  /  F11", "lecture mode / fullscreen"},
        {"PageDown  /  PageUp", "a lesson's next / previous step"},
        {"F1  /  Esc", "this list / close it (Esc otherwise quits)"},
    };
    // Centred on the window: the command window alone is too narrow for the table.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x - 16, display.y - 16));
    if (ImGui::Begin("Keyboard shortcuts", &show_shortcuts_,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::BeginTable("##shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
            for (const auto& row : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextUnformatted(row[0]);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(row[1]);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace gt::ui
