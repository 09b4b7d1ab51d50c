// test_student_name_window.cpp: in the real window (GLFW, GLX) under a virtual X server, driven
// with xdotool: Lesson > Save answers... asks the student's name, then where to save; the answers
// file holds the name; the second Save answers does not ask again, and the session the tutor
// keeps holds the name. Every wait is for the event itself (the layout file) with a generous
// deadline. A screenshot of the name dialog is kept in the build tree (name-shots/).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/lessons/answers.h"
#include "core/state/state_json.h"
#include "running_tutor.h"
#include "test_lesson_data.h"

using namespace gt;
using namespace gt::test;

namespace {

json rect_of(const json& list, const std::string& label) {
    for (const json& m : list)
        if (m["label"] == label) return m["rect"];
    return json();
}

// Lesson > Save answers..., clicked until `dialog` is the dialog open.
bool click_save_answers(RunningTutor& t, const std::string& dialog) {
    return wait_until([&] {
        const json menu = rect_of(t.layout()["menus"], "Lesson");
        if (menu.is_null()) return false;
        t.mouse(cx(menu), cy(menu));
        t.xdo("click 1");
        if (!t.wait_layout([](const json& j) { return !rect_of(j["menu_items"], "Save answers...").is_null(); }, 3))
            return false;
        const json item = rect_of(t.layout()["menu_items"], "Save answers...");
        t.mouse(cx(item), cy(item));
        t.xdo("click 1");
        return t.wait_layout([&](const json& j) { return j["dialog"] == dialog; }, 3);
    });
}

}  // namespace

TEST(StudentNameWindow, SaveAnswersAsksTheNameOnceAndTheFileHoldsIt) {
    REQUIRE_X();
    const std::string dir = temp_dir() + "/name-window-config";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir + "/gltutor");
    const std::string lesson = dir + "/lesson.json";
    std::ofstream(lesson) << kTestLesson;
    Session ses;
    ses.lesson = LessonProgress{lesson, 2, {}, {}};
    save_session_file(dir + "/gltutor/session.json", ses);

    RunningTutor t(xserver, "--window-size 1280x800", "name-window", "", dir);
    ASSERT_TRUE(t.started()) << t.err();
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j.contains("lesson") && j["lesson"]["step"] == 2; }))
        << t.err();

    ASSERT_TRUE(click_save_answers(t, "Your name")) << t.layout()["menu_items"].dump();
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["text_input"] == true; }, 60));
    t.xdo("type --delay 5 'Ada Lovelace'");
    {
        const std::string shots = std::string(GLTUTOR_BINARY_DIR) + "/name-shots";
        std::filesystem::create_directories(shots);
        t.screenshot_when("name-dialog", [](const Image& img) { return img.width > 0; });
        std::filesystem::copy_file(temp_dir() + "/name-window/name-dialog.png", shots + "/window-name-dialog.png",
                                   std::filesystem::copy_options::overwrite_existing);
    }
    ASSERT_TRUE(t.hold_key_until("Return", [&] { return t.layout()["dialog"] == "Save answers"; }))
        << t.layout()["dialog"];
    const std::string path = temp_dir() + "/name-window/answers.json";
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["text_input"] == true; }, 60));
    t.xdo("type --delay 5 '" + path + "'");
    ASSERT_TRUE(t.hold_key_until("Return", [&] { return std::filesystem::exists(path); })) << t.layout()["status"];
    EXPECT_EQ(load_answers(path, parse_lesson(kTestLesson, lesson)).student, "Ada Lovelace");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["dialog"] == ""; }));

    // Asked once: the second Save answers asks only where.
    ASSERT_TRUE(click_save_answers(t, "Save answers")) << t.layout()["dialog"];
    ASSERT_TRUE(t.hold_key_until("Escape", [&] { return t.layout()["dialog"] == ""; }));
    // The session the tutor keeps holds the name (saved a second after the change).
    EXPECT_TRUE(wait_until([&] { return t.session_text().find("\"student\": \"Ada Lovelace\"") != std::string::npos; }))
        << t.session_text();
    const Session kept = load_session_file(dir + "/gltutor/session.json");
    ASSERT_TRUE(kept.student);
    EXPECT_EQ(*kept.student, "Ada Lovelace");
}
