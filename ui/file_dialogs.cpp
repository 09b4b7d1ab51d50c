// file_dialogs.cpp: see file_dialogs.h.
#include "file_dialogs.h"

#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <utility>

#include "core/image/image.h"
#include "core/state/params.h"
#include "ui/tutor_app.h"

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
    case FileDialog::EditLesson: return "Edit lesson###file_dialog";
    case FileDialog::SaveLesson: return "Save lesson###file_dialog";
    default: return "###file_dialog";
    }
}

int count_lines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n')) +
           (!text.empty() && text.back() != '\n' ? 1 : 0);
}

// "lecture11-answers.json", "week3-answers.json" (lessons/week3.json): the lesson's, so that a
// class's files say which lesson they answer (the page downloads the file by this name).
std::string answers_file_name(const Lesson* lesson) {
    if (!lesson) return "gltutor-answers.json";
    const std::string stem = std::filesystem::path(lesson->source).stem().string();
    return (stem.empty() ? "gltutor" : stem) + "-answers.json";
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

// ---- sessions ------------------------------------------------------------------------------

bool FileDialogs::save_session(TutorApp& app, const std::string& path) {
    if (path.empty()) {
        app.set_status("Save session: no file name given");
        return false;
    }
    try {
        save_session_file(path, app.session());
    } catch (const std::exception& e) {
        app.set_status(std::string("Session not saved: ") + e.what());
        return false;
    }
    session_path_ = path;
    app.set_note("Saved the session (both tutors) to " + path);
    if (file_written_) file_written_(path);
    return true;
}

bool FileDialogs::open_file(TutorApp& app, const std::string& path) {
    try {
        const std::string text = read_text_file(path, kMaxStateFileBytes);
        // A session names itself ("gltutor_session"); anything else is one tutor's state file.
        const bool is_session = text.find("\"gltutor_session\"") != std::string::npos;
        Session ses = app.session();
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
            const Scene s = scene_from_json(text, path, app.tutor());
            ses.scenes[static_cast<size_t>(s.tutor)] = s;
            ses.active = s.tutor;
        }
        // Every model must load before anything changes.
        for (const Scene& s : ses.scenes) {
            try {
                app.renderer().mesh(s.model);
            } catch (const std::exception& e) {
                throw StateError(path + ": " + tutor_name(s.tutor) + "'s model: " + e.what());
            }
        }
        app.apply_session(ses, "open " + file_name(path));
        if (is_session) session_path_ = path;
        app.set_note(is_session ? "Opened the session " + path
                            : "Opened " + path + " into " + tutor_name(ses.active) + " (Ctrl+Z: undo)");
        return true;
    } catch (const std::exception& e) {
        app.set_status(std::string("Not opened: ") + e.what());
        return false;
    }
}

// ---- code ----------------------------------------------------------------------------------

std::string FileDialogs::copy_code(TutorApp& app) {
    ExportOptions eo;
    eo.format = ExportFormat::Snippet;
    // The view on screen: the snippet's gluPerspective aspect is this picture's.
    eo.width = std::max(1, app.screen_viewport().width);
    eo.height = std::max(1, app.screen_viewport().height);
    const std::string code = export_snippet(app.active().scene(), eo);
    ImGui::SetClipboardText(code.c_str());
    app.set_note("Copied " + std::to_string(count_lines(code)) +
             " lines to the clipboard (the exact code of this " + std::to_string(eo.width) + "x" +
             std::to_string(eo.height) + " view; it goes inside a function body)");
    return code;
}

bool FileDialogs::export_file(TutorApp& app, const std::string& path, ExportFormat format, int width, int height) {
    if (path.empty()) {
        app.set_status("Export: no file name given");
        return false;
    }
    ExportOptions eo;
    eo.format = format;
    eo.width = width;
    eo.height = height;
    try {
        if (width < 1 || height < 1 || width > 16384 || height > 16384)
            throw std::invalid_argument("the window size must be between 1x1 and 16384x16384");
        const std::string code = export_code(app.active().scene(), eo);
        write_export_file(path, code);
        app.set_note("Wrote " + path + ": " +
                 (format == ExportFormat::Glut   ? "a GLUT program, " + std::to_string(width) + "x" + std::to_string(height)
                  : format == ExportFormat::Gl33 ? "an OpenGL 3.3 core program, " + std::to_string(width) + "x" +
                                                       std::to_string(height)
                                                 : std::string("the snippet")) +
                 ", " + std::to_string(count_lines(code)) + " lines");
        if (file_written_) file_written_(path);
        return true;
    } catch (const std::exception& e) {
        app.set_status(std::string("Not exported: ") + e.what());
        return false;
    }
}

// ---- PNGs ----------------------------------------------------------------------------------

void FileDialogs::save_png(TutorApp& app, const std::string& path, bool whole_window) {
    pending_png_ = PendingPng{path, whole_window, app.frames_drawn()};
    app.more_frames();
}

// The screen view is read after the views are drawn and before ImGui draws over them (its label);
// the window after everything.
void FileDialogs::capture_png_if_pending(TutorApp& app, bool after_ui) {
    if (!pending_png_ || pending_png_->whole_window != after_ui) return;
    if (app.frames_drawn() <= pending_png_->requested_frame) return;
    const PendingPng job = *pending_png_;
    pending_png_.reset();
    const Viewport vp = job.whole_window ? Viewport{0, 0, app.fb_width(), app.fb_height()} : app.screen_viewport();
    try {
        if (job.path.empty()) throw std::runtime_error("no file name given");
        write_png(job.path, read_rect(vp));
        app.set_note("Saved " + std::string(job.whole_window ? "the window" : "the screen view") + " (" +
                 std::to_string(vp.width) + "x" + std::to_string(vp.height) + ") to " + job.path);
        if (file_written_) file_written_(job.path);
    } catch (const std::exception& e) {
        app.set_status(std::string("PNG not saved: ") + e.what());
        // Ask again, with the reason, rather than leave the student wondering.
        error_ = app.status();
        request_ = job.whole_window ? FileDialog::WindowPng : FileDialog::ScreenPng;
        default_ = job.path;
    }
}

// The first gltutor-screen-NNN.png (or -window-) that does not exist yet: nothing is overwritten.
std::string FileDialogs::next_png_name(bool whole_window) const {
    const char* stem = whole_window ? "gltutor-window-" : "gltutor-screen-";
    for (int i = 1; i < 10000; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "%s%03d.png", stem, i);
        std::error_code ec;
        if (!std::filesystem::exists(name, ec)) return name;
    }
    return std::string(stem) + "new.png";
}

// ---- the dialog ----------------------------------------------------------------------------

void FileDialogs::ask_for_file_to_open(TutorApp& app) {
    if (open_file_picker_)
        open_file_picker_();  // the web page: the browser's own chooser
    else
        open_dialog(app, FileDialog::OpenFile);
}

void FileDialogs::ask_for_obj_to_open() {
    if (open_file_picker_)
        open_file_picker_();  // the web page: the browser's own chooser
    else
        open_obj_ = true;
}

void FileDialogs::open_dialog(TutorApp& app, FileDialog kind) {
    LessonPanel& lessons = app.lesson_panel();
    if (kind == FileDialog::SaveAnswers && lessons.is_open() && !lessons.student()) {
        name_dialog_.ask("", [this, &app](const std::string& name) {
            app.lesson_panel().set_student(name);
            open_dialog(app, FileDialog::SaveAnswers);
        });
        app.more_frames();
        return;
    }
    request_ = kind;
    error_.clear();
    switch (kind) {
    case FileDialog::SaveSession:
    case FileDialog::OpenFile: default_ = session_path_.empty() ? "gltutor-session.json" : session_path_; break;
    case FileDialog::Export:
        export_size_[0] = std::max(1, app.screen_viewport().width);
        export_size_[1] = std::max(1, app.screen_viewport().height);
        default_ = suggested_export_filename(app.active().scene(), static_cast<ExportFormat>(export_format_));
        break;
    case FileDialog::ScreenPng: default_ = next_png_name(false); break;
    case FileDialog::WindowPng: default_ = next_png_name(true); break;
    case FileDialog::OpenLesson: default_ = "lesson.json"; break;
    case FileDialog::SaveAnswers: default_ = answers_file_name(app.lesson_panel().lesson()); break;
    case FileDialog::EditLesson: default_ = "lesson.json"; break;
    case FileDialog::SaveLesson: default_ = app.authoring_panel().path().empty() ? "lesson.json" : app.authoring_panel().path(); break;
    default: break;
    }
    app.more_frames();
}

std::string FileDialogs::dialog_name() const {
    if (name_dialog_.asking()) return StudentNameDialog::kTitle;
    if (kind_ == FileDialog::None) return obj_shown_ ? "Open OBJ" : "";
    const std::string t = dialog_title(kind_);
    return t.substr(0, t.find("###"));
}

void FileDialogs::file_dialog(TutorApp& app) {
    name_dialog_.draw(code_palette(app.lecture()).error);
    if (request_ != FileDialog::None) {
        const bool keep_error = !error_.empty();
        kind_ = request_;
        request_ = FileDialog::None;
        std::snprintf(path_, sizeof path_, "%s", default_.c_str());
        if (!keep_error) error_.clear();
        ImGui::OpenPopup("###file_dialog");
    }
    if (kind_ == FileDialog::None) return;
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 40, 0), ImGuiCond_Appearing);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(dialog_title(kind_), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        kind_ = FileDialog::None; // closed (Esc, or the title bar's close)
        return;
    }
    const FileDialog kind = kind_;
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
            const std::string old_name = suggested_export_filename(app.active().scene(), static_cast<ExportFormat>(before));
            if (path_ == old_name)
                std::snprintf(path_, sizeof path_, "%s",
                              suggested_export_filename(app.active().scene(), static_cast<ExportFormat>(export_format_))
                                  .c_str());
        }
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
        ImGui::InputInt2("view size (width, height)", export_size_);
        break;
    }
    case FileDialog::ScreenPng:
        ImGui::Text("The screen-space view at its size on screen, %dx%d pixels:", app.screen_viewport().width,
                    app.screen_viewport().height);
        break;
    case FileDialog::WindowPng: ImGui::Text("The whole window, %dx%d pixels:", app.fb_width(), app.fb_height()); break;
    case FileDialog::OpenLesson: ImGui::TextUnformatted("A lesson file (gltutor lesson show lecture11 describes one):"); break;
    case FileDialog::SaveAnswers: ImGui::TextUnformatted("Your state in each exercise, for the lecturer's gltutor grade:"); break;
    case FileDialog::EditLesson: ImGui::TextUnformatted("A lesson file to edit, or a built-in's name (lecture11) to edit a copy of:"); break;
    case FileDialog::SaveLesson:
        ImGui::TextUnformatted("The lesson, checked as gltutor lesson show checks it (OBJ models: in its folder):");
        break;
    default: break;
    }
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-1);
    const bool enter =
        ImGui::InputText("##dialog_path", path_, sizeof path_,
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
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, code_palette(app.lecture()).error);
        ImGui::TextWrapped("%s", error_.c_str());
        ImGui::PopStyleColor();
    }
    const char* verb = kind == FileDialog::OpenFile || kind == FileDialog::OpenLesson || kind == FileDialog::EditLesson ? "Open" : kind == FileDialog::Export ? "Export" : "Save";
    bool done = false;
    if (ImGui::Button(verb) || enter) {
        const std::string path = path_;
        bool ok = true;
        switch (kind) {
        case FileDialog::SaveSession: ok = save_session(app, path); break;
        case FileDialog::OpenFile: ok = open_file(app, path); break;
        case FileDialog::Export:
            ok = export_file(app, path, static_cast<ExportFormat>(export_format_),
                             export_size_[0], export_size_[1]);
            break;
        case FileDialog::ScreenPng:
        case FileDialog::WindowPng: save_png(app, path, kind == FileDialog::WindowPng); break;
        case FileDialog::OpenLesson: ok = app.open_lesson_file(path); break;
        case FileDialog::SaveAnswers: ok = app.lesson_panel().save_answers(path); break;
        case FileDialog::EditLesson: ok = app.authoring_panel().edit_named(path); break;
        case FileDialog::SaveLesson: ok = app.authoring_panel().save(path); break;
        default: break;
        }
        // A student's answers and a lecturer's lesson are files to keep: the page offers them
        // as downloads, as it does a session or an export.
        if (ok && (kind == FileDialog::SaveAnswers || kind == FileDialog::SaveLesson) && file_written_) file_written_(path);
        if (ok)
            done = true;
        else
            error_ = app.status();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) done = true;
    if (done) {
        ImGui::CloseCurrentPopup();
        kind_ = FileDialog::None;
        error_.clear();
    }
    ImGui::EndPopup();
}

void FileDialogs::obj_dialog(TutorApp& app) {
    if (open_obj_) {
        ImGui::OpenPopup("Open OBJ");
        open_obj_ = false;
    }
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 36, 0), ImGuiCond_Appearing);
    obj_shown_ = false;
    if (ImGui::BeginPopupModal("Open OBJ", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        obj_shown_ = true;
        ImGui::TextUnformatted("A Wavefront .obj file (or drop one on the window):");
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        ImGui::SetNextItemWidth(-1);
        // The last path comes back selected: typing replaces it, an arrow key keeps it.
        const bool enter = ImGui::InputText("##path", obj_path_, sizeof obj_path_,
                                            ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
        if (!app.status().empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, code_palette(app.lecture()).error);
            ImGui::TextWrapped("%s", app.status().c_str());
            ImGui::PopStyleColor();
        }
        if (ImGui::Button("Open") || enter) {
            app.open_model(obj_path_);
            // Closed when it is loading (its progress bar takes over), loaded, or named a model in use.
            if (app.loads().busy() || app.status().empty() || app.active().scene().model.name == obj_path_)
                ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

} // namespace gt::ui
