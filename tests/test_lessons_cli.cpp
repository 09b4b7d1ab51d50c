// test_lessons_cli.cpp: the lesson commands through the real executables: lesson list|show,
// render --lesson, grade on a class's answers files (its JSON parsed), and each bad input as one
// line with exit status 2 (only a lesson that does not read stops grading).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/lessons/answers.h"
#include "core/lessons/lesson.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

std::string path_in_temp(const std::string& name) { return temp_dir() + "/" + name; }

// An answers file with the target's values for the first `solved` exercises; the others left
// at their start (not even written, when `write_unsolved` is false).
std::string write_answers(const std::string& name, const Lesson& l, int solved, bool write_unsolved = true) {
    Answers a;
    a.lesson = l.title;
    int e = 0;
    for (size_t i = 0; i < l.steps.size(); ++i) {
        const LessonStep& st = l.steps[i];
        if (!st.is_exercise()) continue;
        if (e++ < solved)
            a.states[static_cast<int>(i) + 1] = *st.target;
        else if (write_unsolved)
            a.states[static_cast<int>(i) + 1] = st.state;
    }
    const std::string path = path_in_temp(name);
    save_answers(path, a);
    return path;
}

}  // namespace

TEST(LessonCli, ListAndShow) {
    const auto list = run(gltutor() + " lesson list");
    ASSERT_EQ(list.status, 0) << list.err;
    EXPECT_EQ(list.out.rfind("lecture11\t23 steps, 17 exercises\tLecture 11: OpenGL lighting\n", 0), 0u) << list.out;

    const auto show = run(gltutor() + " lesson show lecture11");
    ASSERT_EQ(show.status, 0) << show.err;
    EXPECT_NE(show.out.find("exercise  Exercise: shininess"), std::string::npos) << show.out;
    EXPECT_NE(show.out.find("free: material.front.shininess; pass: mean difference <= 3.0/255"), std::string::npos);

    const auto js = run(gltutor() + " lesson show lecture11 --format json");
    ASSERT_EQ(js.status, 0) << js.err;
    const auto j = nlohmann::json::parse(js.out);
    EXPECT_EQ(j["exercises"], 17);
    EXPECT_EQ(j["steps"][2]["free"][0], "shade_model");
    EXPECT_EQ(j["steps"][2]["exercise"], true);

    // The source is a lesson file: a lecturer's template that reads back.
    const std::string copy = path_in_temp("lecture-copy.json");
    const auto source = run(gltutor() + " lesson show lecture11 --format source");
    ASSERT_EQ(source.status, 0) << source.err;
    write_text(copy, source.out);
    const auto again = run(gltutor() + " lesson show " + copy);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_NE(again.out.find("23 steps, 17 exercises"), std::string::npos);
}

TEST(LessonCli, RenderTheStartOrTheTargetOfAStep) {
    const std::string start = path_in_temp("step10.png"), target = path_in_temp("step10-target.png");
    auto r = run(gltutor() + " render --lesson lecture11 --step 10 --size 96x96 --out " + start);
    ASSERT_EQ(r.status, 0) << r.err;
    r = run(gltutor() + " render --lesson lecture11 --step 10 --target --size 96x96 --out " + target);
    ASSERT_EQ(r.status, 0) << r.err;
    const Image a = read_png(start), b = read_png(target);
    ASSERT_EQ(a.width, 96);
    EXPECT_NE(a.rgba, b.rgba);  // the dull highlight and the sharp one

    r = run(gltutor() + " render --lesson lecture11 --step 1 --target --out " + path_in_temp("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--target: step 1 of lecture11 is not an exercise"), std::string::npos) << r.err;
    r = run(gltutor() + " render --lesson lecture11 --step 24 --out " + path_in_temp("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--step 24: lecture11 has no such step; legal: 1..23"), std::string::npos) << r.err;
    r = run(gltutor() + " render --lesson lecture11 --step 2 --state x.json --out " + path_in_temp("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("no --tutor, --state or --model with it"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(path_in_temp("x.png")));
}

TEST(LessonCli, GradeSolvedHalfAndUntouchedAnswersWithTheirVerdicts) {
    const Lesson l = load_lesson("lecture11");
    const int n = l.exercises();
    const std::string solved = write_answers("solved.json", l, n);
    const std::string half = write_answers("half.json", l, n / 2);
    const std::string untouched = write_answers("untouched.json", l, 0, false);
    const std::string broken = path_in_temp("broken.json");
    write_text(broken, "{\"gltutor_answers\": 1,\n\"lesson\": \"Lecture 11: OpenGL lighting\",\n\"answers\": [{\"step\": 99}]}");
    const std::string other = path_in_temp("other.json");
    write_text(other, R"({"gltutor_answers": 1, "lesson": "Lecture 12: textures", "answers": []})");
    const std::string missing = path_in_temp("no-such-answers.json");

    const auto r = run(gltutor() + " grade --lesson lecture11 --format json " + solved + " " + half + " " + untouched +
                       " " + broken + " " + other + " " + missing);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");  // no progress line: stderr is not a terminal
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["lesson"], l.title);
    const auto& res = j["results"];
    ASSERT_EQ(res.size(), 6u);

    EXPECT_EQ(res[0]["file"], solved);
    EXPECT_EQ(res[0]["passed"], n);
    EXPECT_EQ(res[0]["exercises"], n);
    ASSERT_EQ(res[0]["steps"].size(), static_cast<size_t>(n));
    for (const auto& s : res[0]["steps"]) {
        EXPECT_EQ(s["passed"], true);
        EXPECT_EQ(s["mean"], 0);
        EXPECT_TRUE(s["term"].is_null());
    }

    EXPECT_EQ(res[1]["passed"], n / 2);
    for (int e = 0; e < n; ++e) {
        const auto& s = res[1]["steps"][static_cast<size_t>(e)];
        EXPECT_EQ(s["passed"], e < n / 2) << s.dump();
        EXPECT_TRUE(s["answered"].get<bool>());
        if (e >= n / 2) {
            EXPECT_GT(s["mean"].get<double>(), s["pass"].get<double>());
            EXPECT_TRUE(s["term"].is_string());
            EXPECT_NE(s["advice"].get<std::string>().find("term differs most"), std::string::npos);
        }
    }
    // Step 16, the attenuation exercise, is in the unsolved half: its words say what is wrong.
    bool attenuation_seen = false;
    for (const auto& s : res[1]["steps"])
        if (s["step"] == 16) {
            attenuation_seen = true;
            EXPECT_EQ(s["term"], "diffuse");
            EXPECT_EQ(s["advice"], "the lit side is too bright: the diffuse term differs most");
        }
    EXPECT_TRUE(attenuation_seen);

    EXPECT_EQ(res[2]["passed"], 0);
    EXPECT_EQ(res[2]["exercises"], n);
    for (const auto& s : res[2]["steps"]) EXPECT_FALSE(s["answered"].get<bool>());

    EXPECT_NE(res[3]["error"].get<std::string>().find(broken + ":3: field answers[0].step: 99 is not a step of this lesson; legal: 1..23"),
              std::string::npos) << res[3].dump();
    EXPECT_EQ(res[3]["steps"].size(), 0u);
    EXPECT_NE(res[4]["error"].get<std::string>().find("answers for another lesson, \"Lecture 12: textures\", not for \"Lecture 11: OpenGL lighting\""),
              std::string::npos) << res[4].dump();
    EXPECT_NE(res[5]["error"].get<std::string>().find("No such file or directory"), std::string::npos) << res[5].dump();

    // The text form: a total per file, a row per exercise, the error rows.
    const auto t = run(gltutor() + " grade --lesson lecture11 " + half + " " + broken);
    ASSERT_EQ(t.status, 0) << t.err;
    EXPECT_NE(t.out.find(half + ": " + std::to_string(n / 2) + " of " + std::to_string(n) + " exercises passed\n"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("failed  the lit side is too bright: the diffuse term differs most"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find(broken + ": error: " + broken + ":3:"), std::string::npos) << t.out;
}

TEST(LessonCli, OnlyALessonThatDoesNotReadStopsGrading) {
    const std::string bad = path_in_temp("bad-lesson.json");
    write_text(bad, "{\"gltutor_lesson\": 1, \"title\": \"T\",\n\"steps\": [{\"title\": \"x\", \"free\": [\"colour\"]}]}");
    const std::string answers = path_in_temp("some-answers.json");
    write_text(answers, R"({"gltutor_answers": 1, "lesson": "T", "answers": []})");
    auto r = run(gltutor() + " grade --lesson " + bad + " " + answers);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "gltutor: error: " + bad + ":2: field steps[0].free[0]: \"colour\" is not a parameter; legal: a field "
                     "of the state file or one component of it, e.g. material.front.diffuse, lights[0].position[3]\n");
    r = run(gltutor() + " grade --lesson lecture12 " + answers);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("lecture12: not a built-in lesson and no such file; legal: lecture11"), std::string::npos);
    r = run(gltutor() + " grade --lesson lecture11 --format xml " + answers);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--format xml: legal: text, json"), std::string::npos);
    r = run(gltutor() + " lesson show " + bad);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(bad + ":2: field steps[0].free[0]"), std::string::npos);
}

TEST(LessonCli, TheWindowsLessonOptionsAreCheckedBeforeAWindowOpens) {
    // No display is needed: a bad lesson or step fails first, as a bad --state does.
    auto r = run("DISPLAY= " + gltutor() + " --lesson lecture11 --step 0");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--step 0: lecture11 has no such step; legal: 1..23"), std::string::npos) << r.err;
    r = run("DISPLAY= " + gltutor() + " --lesson nope.json");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("nope.json: not a built-in lesson"), std::string::npos) << r.err;
    r = run("DISPLAY= " + gltutor() + " --step 3");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--step goes with --lesson LESSON"), std::string::npos) << r.err;
    r = run("DISPLAY= " + gltutor() + " --lesson lecture11 --step 4 --fresh");  // reads; then there is no display
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
}
