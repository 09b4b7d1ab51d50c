// tutor_app_files.cpp: what the window reads and writes — sessions, state files, exported
// code, the clipboard and PNGs for slides — and the one in-window dialog that asks for a path.
//
// Every operation checks everything before it changes anything, so a bad file, a model that
// does not load or a directory that cannot be written leaves the tutors as they were and says
// why in the window, naming the file.
#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <utility>

#include "core/image/image.h"
#include "core/state/params.h"
#include "tutor_app.h"

namespace gt::ui {

namespace {

const char* dialog_title(FileDialog kind) {
    switch (kind) {
    case FileDialog::SaveSession: return "Save session###file_dialog";
    case FileDialog::OpenFile: return "Open session or state###file_dialog";
    case FileDialog::Export: return "Export C file###file_dialog";
    case FileDialog::ScreenPng: return "Save screen view as PNG###file_dialog";
    case FileDialog::WindowPng: return "Save window as PNG###file_dialog";
    case FileDialog::OpenLesson: return "Open lesson###file_dialog";
    case FileDialog::SaveAnswers: return "Save answers###file_dialog";
    default: return "###file_dialog";
    }
}

int count_lines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n')) +
           (!text.empty() && text.back() != '\n' ? 1 : 0);
}

std::string file_name(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

// Reads a rectangle of the current framebuffer (GL origin bottom left) as a top-first image.
// Alpha is forced opaque: a window's framebuffer alpha means nothing in a PNG for a slide.
Image read_rect(const Viewport& vp) {
    Image img = read_gl_pixels(vp.x, vp.y, vp.width, vp.height);
    for (size_t i = 3; i < img.rgba.size(); i += 4)
        img.rgba[i] = 255;
    return img;
}

} // namespace

void TutorApp::set_note(std::string s) {
    set_status(std::move(s));
    status_error_ = false;
}

// ---- sessions ------------------------------------------------------------------------------

Session TutorApp::session() const {
    Session ses;
    ses.active = active_;
    ses.lecture = lecture_;
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        const TutorState& ts = *tutors_[static_cast<int>(t)];
        ses.scenes[static_cast<size_t>(t)] = ts.scene();
        ses.pages[static_cast<size_t>(t)] = page_key(ts.page);
        ses.selected_lights[static_cast<size_t>(t)] = ts.light;
    }
    ses.lecture_panel = lecture_panel_.panel_open;
    ses.lesson = lesson_panel_.progress();
    return ses;
}

bool TutorApp::save_session(const std::string& path) {
    if (path.empty()) {
        set_status("Save session: no file name given");
        return false;
    }
    try {
        save_session_file(path, session());
    } catch (const std::exception& e) {
        set_status(std::string("Session not saved: ") + e.what());
        return false;
    }
    session_path_ = path;
    set_note("Saved the session (both tutors) to " + path);
    if (file_written_) file_written_(path);
    return true;
}

void TutorApp::apply_session(const Session& ses, const std::string& label) {
    if (ses.lesson != lesson_panel_.progress()) lesson_panel_.close();  // another lesson, or none
    command_.cancel(active().editor);
    active().editor.end();
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        TutorState& ts = state(t);
        ts.editor.replace(ses.scenes[static_cast<size_t>(t)], label); // one undo step per tutor
        Page p = ts.page;
        if (parse_page_key(ses.pages[static_cast<size_t>(t)], p)) ts.page = p;
        ts.light = ses.selected_lights[static_cast<size_t>(t)];
        ts.last_good_model = ts.scene().model.name;
    }
    lecture_panel_.panel_open = ses.lecture_panel;
    set_lecture(ses.lecture);
    set_tutor(ses.active);
    if (ses.lesson && !lesson_panel_.is_open()) lesson_panel_.restore(*ses.lesson);
    extra_frames_ = 2;
}

bool TutorApp::open_file(const std::string& path) {
    try {
        const std::string text = read_text_file(path, kMaxStateFileBytes);
        // A session names itself ("gltutor_session"); anything else is one tutor's state file.
        const bool is_session = text.find("\"gltutor_session\"") != std::string::npos;
        Session ses = session();
        if (is_session) {
            ses = session_from_json(text, path);
            for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
                Page p;
                const std::string& key = ses.pages[static_cast<size_t>(t)];
                const auto pages = tutor_pages(t);
                if (!parse_page_key(key, p) || std::find(pages.begin(), pages.end(), p) == pages.end()) {
                    std::string legal;
                    for (Page q : pages)
                        legal += std::string(legal.empty() ? "" : ", ") + page_key(q);
                    throw StateError(path + ": field " + tutor_name(t) + ".page: \"" + key +
                                     "\" is not a page of " + tutor_name(t) + "; legal: one of " + legal);
                }
            }
        } else {
            const Scene s = scene_from_json(text, path, active_);
            ses.scenes[static_cast<size_t>(s.tutor)] = s;
            ses.active = s.tutor;
        }
        // Every model must load before anything changes.
        for (const Scene& s : ses.scenes) {
            try {
                renderer_.mesh(s.model);
            } catch (const std::exception& e) {
                throw StateError(path + ": " + tutor_name(s.tutor) + "'s model: " + e.what());
            }
        }
        apply_session(ses, "open " + file_name(path));
        if (is_session) session_path_ = path;
        set_note(is_session ? "Opened the session " + path
                            : "Opened " + path + " into " + tutor_name(ses.active) + " (Ctrl+Z: undo)");
        return true;
    } catch (const std::exception& e) {
        set_status(std::string("Not opened: ") + e.what());
        return false;
    }
}

// ---- code ----------------------------------------------------------------------------------

std::string TutorApp::copy_code() {
    ExportOptions eo;
    eo.format = ExportFormat::Snippet;
    // The view on screen: the snippet's gluPerspective aspect is this picture's.
    eo.width = std::max(1, screen_viewport_.width);
    eo.height = std::max(1, screen_viewport_.height);
    const std::string code = export_snippet(active().scene(), eo);
    ImGui::SetClipboardText(code.c_str());
    set_note("Copied " + std::to_string(count_lines(code)) +
             " lines to the clipboard (the exact code of this " + std::to_string(eo.width) + "x" +
             std::to_string(eo.height) + " view; it goes inside a function body)");
    return code;
}

bool TutorApp::export_file(const std::string& path, ExportFormat format, int width, int height) {
    if (path.empty()) {
        set_status("Export: no file name given");
        return false;
    }
    ExportOptions eo;
    eo.format = format;
    eo.width = width;
    eo.height = height;
    try {
        if (width < 1 || height < 1 || width > 16384 || height > 16384)
            throw std::invalid_argument("the window size must be between 1x1 and 16384x16384");
        const std::string code = export_code(active().scene(), eo);
        write_export_file(path, code);
        set_note("Wrote " + path + ": " +
                 (format == ExportFormat::Glut   ? "a GLUT program, " + std::to_string(width) + "x" + std::to_string(height)
                  : format == ExportFormat::Gl33 ? "an OpenGL 3.3 core program, " + std::to_string(width) + "x" +
                                                       std::to_string(height)
                                                 : std::string("the snippet")) +
                 ", " + std::to_string(count_lines(code)) + " lines");
        if (file_written_) file_written_(path);
        return true;
    } catch (const std::exception& e) {
        set_status(std::string("Not exported: ") + e.what());
        return false;
    }
}

// ---- PNGs ----------------------------------------------------------------------------------

void TutorApp::save_png(const std::string& path, bool whole_window) {
    pending_png_ = PendingPng{path, whole_window, frame_count_};
    extra_frames_ = std::max(extra_frames_, 2);
}

// The screen view is read after the views are drawn and before ImGui draws over them (its label);
// the window after everything.
void TutorApp::capture_png_if_pending(bool after_ui) {
    if (!pending_png_ || pending_png_->whole_window != after_ui) return;
    if (frame_count_ <= pending_png_->requested_frame) return;
    const PendingPng job = *pending_png_;
    pending_png_.reset();
    const Viewport vp = job.whole_window ? Viewport{0, 0, fb_width_, fb_height_} : screen_viewport_;
    try {
        if (job.path.empty()) throw std::runtime_error("no file name given");
        write_png(job.path, read_rect(vp));
        set_note("Saved " + std::string(job.whole_window ? "the window" : "the screen view") + " (" +
                 std::to_string(vp.width) + "x" + std::to_string(vp.height) + ") to " + job.path);
        if (file_written_) file_written_(job.path);
    } catch (const std::exception& e) {
        set_status(std::string("PNG not saved: ") + e.what());
        // Ask again, with the reason, rather than leave the student wondering.
        dialog_error_ = status_;
        dialog_request_ = job.whole_window ? FileDialog::WindowPng : FileDialog::ScreenPng;
        dialog_default_ = job.path;
    }
}

// The first gltutor-screen-NNN.png (or -window-) that does not exist yet: nothing is overwritten.
std::string TutorApp::next_png_name(bool whole_window) const {
    const char* stem = whole_window ? "gltutor-window-" : "gltutor-screen-";
    for (int i = 1; i < 10000; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "%s%03d.png", stem, i);
        std::error_code ec;
        if (!std::filesystem::exists(name, ec)) return name;
    }
    return std::string(stem) + "new.png";
}

// ---- resets --------------------------------------------------------------------------------

void TutorApp::reset_page() {
    TutorState& ts = active();
    command_.cancel(ts.editor);
    ts.editor.end();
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
        if (const ParamDesc* p = find_param("light_space"))
            ts.editor.set(*p, 0, param_value(ts.initial, *p, 0));
    ts.editor.end();
    status_.clear();
}

void TutorApp::reset_all() {
    reset();
}

// ---- the dialog ----------------------------------------------------------------------------

void TutorApp::ask_for_file_to_open() {
    if (open_file_picker_)
        open_file_picker_();  // the web page: the browser's own chooser
    else
        open_dialog(FileDialog::OpenFile);
}

void TutorApp::ask_for_obj_to_open() {
    if (open_file_picker_)
        open_file_picker_();  // the web page: the browser's own chooser
    else
        open_dialog_ = true;
}

void TutorApp::open_dialog(FileDialog kind) {
    dialog_request_ = kind;
    dialog_error_.clear();
    switch (kind) {
    case FileDialog::SaveSession:
    case FileDialog::OpenFile: dialog_default_ = session_path_.empty() ? "gltutor-session.json" : session_path_; break;
    case FileDialog::Export:
        export_size_[0] = std::max(1, screen_viewport_.width);
        export_size_[1] = std::max(1, screen_viewport_.height);
        dialog_default_ = suggested_export_filename(active().scene(), static_cast<ExportFormat>(export_format_));
        break;
    case FileDialog::ScreenPng: dialog_default_ = next_png_name(false); break;
    case FileDialog::WindowPng: dialog_default_ = next_png_name(true); break;
    case FileDialog::OpenLesson: dialog_default_ = "lesson.json"; break;
    case FileDialog::SaveAnswers: dialog_default_ = "gltutor-answers.json"; break;
    default: break;
    }
    extra_frames_ = 2;
}

std::string TutorApp::dialog_name() const {
    if (dialog_kind_ == FileDialog::None) return "";
    const std::string t = dialog_title(dialog_kind_);
    return t.substr(0, t.find("###"));
}

void TutorApp::file_dialog() {
    if (dialog_request_ != FileDialog::None) {
        const bool keep_error = !dialog_error_.empty();
        dialog_kind_ = dialog_request_;
        dialog_request_ = FileDialog::None;
        std::snprintf(dialog_path_, sizeof dialog_path_, "%s", dialog_default_.c_str());
        if (!keep_error) dialog_error_.clear();
        ImGui::OpenPopup("###file_dialog");
    }
    if (dialog_kind_ == FileDialog::None) return;
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 40, 0), ImGuiCond_Appearing);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(dialog_title(dialog_kind_), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        dialog_kind_ = FileDialog::None; // closed (Esc, or the title bar's close)
        return;
    }
    const FileDialog kind = dialog_kind_;
    switch (kind) {
    case FileDialog::SaveSession:
        ImGui::TextUnformatted("Both tutors, the page each shows and lecture mode, as JSON:");
        break;
    case FileDialog::OpenFile:
        ImGui::TextUnformatted("A session (Ctrl+S wrote it) or one tutor's state file (gltutor state):");
        break;
    case FileDialog::Export: {
        ImGui::TextUnformatted("The code that makes this picture, every number exact:");
        const int before = export_format_;
        ImGui::RadioButton("Snippet (inside a function body)", &export_format_, 0);
        ImGui::SameLine();
        ImGui::RadioButton("Complete GLUT program", &export_format_, 1);
        ImGui::RadioButton("Complete OpenGL 3.3 core program: the same picture from shaders (GLFW)", &export_format_, 2);
        if (export_format_ != before) {
            // Follow the format with the suggested name unless the student typed one.
            const std::string old_name = suggested_export_filename(active().scene(), static_cast<ExportFormat>(before));
            if (dialog_path_ == old_name)
                std::snprintf(dialog_path_, sizeof dialog_path_, "%s",
                              suggested_export_filename(active().scene(), static_cast<ExportFormat>(export_format_))
                                  .c_str());
        }
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
        ImGui::InputInt2("view size (width, height)", export_size_);
        break;
    }
    case FileDialog::ScreenPng:
        ImGui::Text("The screen-space view at its size on screen, %dx%d pixels:", screen_viewport_.width,
                    screen_viewport_.height);
        break;
    case FileDialog::WindowPng: ImGui::Text("The whole window, %dx%d pixels:", fb_width_, fb_height_); break;
    case FileDialog::OpenLesson: ImGui::TextUnformatted("A lesson file (gltutor lesson show lecture11 describes one):"); break;
    case FileDialog::SaveAnswers: ImGui::TextUnformatted("Your state in each exercise, for the lecturer's gltutor grade:"); break;
    default: break;
    }
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-1);
    const bool enter =
        ImGui::InputText("##dialog_path", dialog_path_, sizeof dialog_path_,
                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
#ifdef __EMSCRIPTEN__
    if (kind == FileDialog::OpenFile)
        ImGui::TextDisabled("A file saved in this page (Open... picks one from your computer)");
    else
        ImGui::TextDisabled("Saved, then offered as a download of this name");
#else
    std::error_code ec;
    const std::string cwd = std::filesystem::current_path(ec).string();
    ImGui::TextDisabled("A relative path is in %s", cwd.c_str());
#endif
    if (!dialog_error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, code_palette(lecture_).error);
        ImGui::TextWrapped("%s", dialog_error_.c_str());
        ImGui::PopStyleColor();
    }
    const char* verb = kind == FileDialog::OpenFile || kind == FileDialog::OpenLesson ? "Open" : kind == FileDialog::Export ? "Export" : "Save";
    bool done = false;
    if (ImGui::Button(verb) || enter) {
        const std::string path = dialog_path_;
        bool ok = true;
        switch (kind) {
        case FileDialog::SaveSession: ok = save_session(path); break;
        case FileDialog::OpenFile: ok = open_file(path); break;
        case FileDialog::Export:
            ok = export_file(path, static_cast<ExportFormat>(export_format_),
                             export_size_[0], export_size_[1]);
            break;
        case FileDialog::ScreenPng:
        case FileDialog::WindowPng: save_png(path, kind == FileDialog::WindowPng); break;
        case FileDialog::OpenLesson: ok = lesson_panel_.open_named(path); break;
        case FileDialog::SaveAnswers: ok = lesson_panel_.save_answers(path); break;
        default: break;
        }
        if (ok)
            done = true;
        else
            dialog_error_ = status_;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) done = true;
    if (done) {
        ImGui::CloseCurrentPopup();
        dialog_kind_ = FileDialog::None;
        dialog_error_.clear();
    }
    ImGui::EndPopup();
}

} // namespace gt::ui
