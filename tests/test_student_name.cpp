// test_student_name.cpp: Save answers asks the student's name once, offscreen (tests/
// ui_harness.h): the "Your name" dialog first, a refused name kept with the reason below it, an
// accepted one (UTF-8, commas and quotes) written in the answers file, kept in the session, and
// not asked again; a session's name checked as an answers file's is. A screenshot of the dialog
// with a refused name goes to the build tree (name-shots/).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/image/image.h"
#include "core/lessons/answers.h"
#include "core/state/state_json.h"
#include "test_helpers.h"
#include "test_lesson_data.h"
#include "ui/file_dialogs.h"
#include "ui/lessons/lesson_panel.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

Lesson name_test_lesson() { return parse_lesson(kTestLesson, "test-lesson.json"); }

void type_utf8(UiHarness& ui, const std::string& text) {
    ImGui::GetIO().AddInputCharactersUTF8(text.c_str());
    ui.frames(2);
}

}  // namespace

TEST(StudentName, SaveAnswersAsksOnceThenWritesIt) {
    const std::string name = "Zoë \"Ada\" Łukasz, 学生";
    Session ses;
  {
    ui::AppOptions o;
    o.lesson = LessonOpen{name_test_lesson(), 2};
    UiHarness ui(1280, 800, o);
    ui::TutorApp& app = ui.app();
    EXPECT_FALSE(app.lesson_panel().student());

    app.files().open_dialog(app, ui::FileDialog::SaveAnswers);
    ui.frames(3);
    ASSERT_EQ(app.dialog_name(), "Your name");
    // 201 characters: refused, with the reason, and the dialog stays.
    type_utf8(ui, std::string(201, 'a'));
    ui.key(kEnterKey);
    ui.frames(2);
    EXPECT_EQ(app.dialog_name(), "Your name");
    EXPECT_NE(app.files().name_dialog().error().find("is 201 characters long; legal: at most 200"), std::string::npos)
        << app.files().name_dialog().error();
    EXPECT_FALSE(app.lesson_panel().student());
    {
        const std::string dir = std::string(GLTUTOR_BINARY_DIR) + "/name-shots";
        std::filesystem::create_directories(dir);
        write_png(dir + "/refused.png", ui.pixels());
    }
    // Cancel: nothing kept, and the next Save answers asks again, from an empty field.
    ui.key(kEscapeKey);
    ui.frames(2);
    EXPECT_EQ(app.dialog_name(), "");
    EXPECT_FALSE(app.lesson_panel().student());

    app.files().open_dialog(app, ui::FileDialog::SaveAnswers);
    ui.frames(3);
    ASSERT_EQ(app.dialog_name(), "Your name");
    type_utf8(ui, name);
    {
        const std::string dir = std::string(GLTUTOR_BINARY_DIR) + "/name-shots";
        write_png(dir + "/typed.png", ui.pixels());
    }
    ui.key(kEnterKey);
    ui.frames(3);
    // Then where to save.
    EXPECT_EQ(app.dialog_name(), "Save answers");
    ASSERT_TRUE(app.lesson_panel().student());
    EXPECT_EQ(*app.lesson_panel().student(), name);
    ui.key(kEscapeKey);
    ui.frames(2);

    const std::string path = temp_dir() + "/named-answers.json";
    ASSERT_TRUE(app.lesson_panel().save_answers(path));
    EXPECT_EQ(load_answers(path, name_test_lesson()).student, name);

    // Asked once: the next Save answers goes straight to the path.
    app.files().open_dialog(app, ui::FileDialog::SaveAnswers);
    ui.frames(3);
    EXPECT_EQ(app.dialog_name(), "Save answers");
    ui.key(kEscapeKey);
    ui.frames(2);

    // The session keeps it; a session read back gives it to the next start.
    ses = app.session();
  }
    ASSERT_TRUE(ses.student);
    EXPECT_EQ(*ses.student, name);
    const Session back = session_from_json(session_to_json(ses), "s.json");
    EXPECT_EQ(back.student, ses.student);
    ui::AppOptions again;
    again.session = back;
    UiHarness next(1280, 800, again);
    ASSERT_TRUE(next.app().lesson_panel().student());
    EXPECT_EQ(*next.app().lesson_panel().student(), name);
}

TEST(StudentName, EmptyIsAllowedAndWritesNoField) {
    ui::AppOptions o;
    o.lesson = LessonOpen{name_test_lesson(), 2};
    UiHarness ui(1280, 800, o);
    ui::TutorApp& app = ui.app();
    app.files().open_dialog(app, ui::FileDialog::SaveAnswers);
    ui.frames(3);
    ASSERT_EQ(app.dialog_name(), "Your name");
    ui.key(kEnterKey);
    ui.frames(3);
    EXPECT_EQ(app.dialog_name(), "Save answers");
    ASSERT_TRUE(app.lesson_panel().student());
    EXPECT_EQ(*app.lesson_panel().student(), "");
    const std::string path = temp_dir() + "/unnamed-answers.json";
    ASSERT_TRUE(app.lesson_panel().save_answers(path));
    EXPECT_EQ(slurp(path).find("\"student\""), std::string::npos);
    // Asked, left empty: the session says so, and the next save does not ask.
    EXPECT_NE(session_to_json(app.session()).find("\"student\": \"\""), std::string::npos);
}

TEST(StudentName, ASessionsNameIsCheckedAsAnAnswersFiles) {
    Session ses;
    ses.student = "x";
    std::string text = session_to_json(ses);
    const size_t at = text.find("\"student\": \"x\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 14, "\"student\": \"a\\u0007b\"");
    try {
        session_from_json(text, "bell.json");
        FAIL() << "a control character was taken";
    } catch (const StateError& e) {
        EXPECT_NE(std::string(e.what()).find("bell.json:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("student"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("control character"), std::string::npos) << e.what();
    }
}

// The page offers a saved answers file as a download (AppOptions::file_written, which the page
// sets to its Blob download): the dialog's Save calls it with the file it wrote.
TEST(StudentName, SavedAnswersAreOfferedAsADownloadOnThePage) {
    std::vector<std::string> offered;
    ui::AppOptions o;
    o.lesson = LessonOpen{name_test_lesson(), 2};
    o.file_written = [&](const std::string& path) { offered.push_back(path); };
    Session ses;
    ses.student = "Ada";  // asked before: the dialog goes straight to the path
    o.session = ses;
    UiHarness ui(1280, 800, o);
    ui::TutorApp& app = ui.app();
    app.lesson_panel().open(name_test_lesson(), 2);
    ui.frames(2);
    app.files().open_dialog(app, ui::FileDialog::SaveAnswers);
    ui.frames(3);
    ASSERT_EQ(app.dialog_name(), "Save answers");
    ui.key(kEnterKey);  // the proposed name, <lesson>-answers.json
    ui.frames(3);
    ASSERT_EQ(offered.size(), 1u) << app.status();
    EXPECT_NE(offered[0].find("-answers.json"), std::string::npos) << offered[0];
    ASSERT_TRUE(std::filesystem::exists(offered[0]));
    EXPECT_EQ(load_answers(offered[0], name_test_lesson()).student, "Ada");
    std::filesystem::remove(offered[0]);
}
