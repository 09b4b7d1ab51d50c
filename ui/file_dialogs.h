// file_dialogs.h: what the window reads and writes (sessions, state files, exported code,
// the clipboard, PNGs for slides) and the in-window dialogs that ask for a path (one for
// those, one for an OBJ model).
//
// Every operation checks everything before it changes anything, so a bad file, a model that
// does not load or a directory that cannot be written leaves the tutors as they were and says
// why in the status line (TutorApp::set_status), naming the file. Changes the tutors only
// through TutorApp's actions (apply_session), and so through their Editors.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "core/code/export.h"
#include "ui/lessons/student_name_dialog.h"

namespace gt::ui {

class TutorApp;

// The in-window dialogs that ask for a path.
enum class FileDialog { None, SaveSession, OpenFile, Export, ScreenPng, WindowPng, OpenLesson, SaveAnswers, EditLesson, SaveLesson };

class FileDialogs {
  public:
    // The web page's hooks (AppOptions): a file was written (offered as a download); Ctrl+O
    // and Open... show the browser's chooser instead of asking for a path.
    FileDialogs(std::function<void(const std::string&)> file_written, std::function<void()> open_file_picker)
        : file_written_(std::move(file_written)), open_file_picker_(std::move(open_file_picker)) {}

    // Each returns whether it worked; on failure the state is untouched and the status line
    // says why, naming the file.
    bool save_session(TutorApp& app, const std::string& path);  // atomic; remembered for Ctrl+S
    bool open_file(TutorApp& app, const std::string& path);     // a session, or a state for its tutor
    const std::string& session_path() const { return session_path_; }
    std::string copy_code(TutorApp& app);                       // the snippet, also on the clipboard
    bool export_file(TutorApp& app, const std::string& path, ExportFormat format, int width, int height);
    // PNGs are read back from the next frame drawn (without the dialog), then written.
    void save_png(TutorApp& app, const std::string& path, bool whole_window);
    bool png_pending() const { return pending_png_.has_value(); }
    // In a frame being drawn: the screen view's PNG after the views (before ImGui draws its
    // label over it), the window's after ImGui.
    void capture_png_if_pending(TutorApp& app, bool after_ui);

    // Save answers asks the student's name first, once (the lesson panel keeps it, the session
    // too), then where to save.
    void open_dialog(TutorApp& app, FileDialog kind);
    void ask_for_file_to_open(TutorApp& app);  // a session or state file
    void ask_for_obj_to_open();                // a model
    // A dialog is open or about to open: keys are for it (but Esc).
    bool asking() const {
        return kind_ != FileDialog::None || request_ != FileDialog::None || open_obj_ || name_dialog_.asking();
    }
    // The open file dialog's name ("" when none), for tests and the layout JSON.
    std::string dialog_name() const;
    const StudentNameDialog& name_dialog() const { return name_dialog_; }
    // The dialogs, when open; each once per frame (file_dialog draws the name's too).
    void file_dialog(TutorApp& app);
    void obj_dialog(TutorApp& app);

  private:
    std::string next_png_name(bool whole_window) const;

    std::function<void(const std::string&)> file_written_;
    std::function<void()> open_file_picker_;
    // The file dialog: which one, its fields and its last error.
    FileDialog kind_ = FileDialog::None, request_ = FileDialog::None;
    char path_[1024] = {};
    std::string error_, default_;
    int export_format_ = 0, export_size_[2] = {512, 512};  // export_format_: an ExportFormat
    std::string session_path_;  // the file Ctrl+S writes (opened from or last saved to)
    struct PendingPng {
        std::string path;
        bool whole_window = false;
        int requested_frame = 0;  // read back from a later frame, without the dialog
    };
    std::optional<PendingPng> pending_png_;
    bool open_obj_ = false;  // the OBJ dialog is to open
    bool obj_shown_ = false; // it was drawn this frame
    StudentNameDialog name_dialog_;
    char obj_path_[1024] = {};
};

}  // namespace gt::ui
