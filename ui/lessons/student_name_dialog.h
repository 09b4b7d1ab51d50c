// student_name_dialog.h: the modal that asks a student's name before their first Save answers
// ("Your name", a text field, OK and Cancel). The name is checked as answers files check it
// (student_name_problem, core/lessons/answers.h): a refused name stays in the field with the
// reason below it. Empty is allowed (no name is written). Knows nothing of the app: it is given
// the name to start from and what to do with an accepted one (FileDialogs: keep it in the lesson
// panel, then ask where to save).
#pragma once

#include <functional>
#include <string>

namespace gt::ui {

class StudentNameDialog {
public:
    // Opens the dialog at the next draw, `current` in its field.
    void ask(const std::string& current, std::function<void(const std::string&)> accepted);
    // Once per frame, outside any window; `error_colour` is the theme's (an ImU32).
    void draw(unsigned error_colour);
    bool asking() const { return requested_ || open_; }
    // The reason the last name was refused ("" when none).
    const std::string& error() const { return error_; }
    static constexpr const char* kTitle = "Your name";

private:
    bool requested_ = false, open_ = false;
    // Room for kMaxStudentNameChars characters of 4 bytes and more, so that a too long name
    // reaches the check (and its message) rather than being cut.
    char name_[1024] = {};
    std::string error_;
    std::function<void(const std::string&)> accepted_;
};

}  // namespace gt::ui
