// test_lessons.cpp: the lesson and answers formats (every bad input is one line naming the file,
// the line and the field, with the legal range) and the Editor's lock. No GL.
#include <gtest/gtest.h>

#include <string>

#include "core/lessons/answers.h"
#include "core/lessons/lesson.h"
#include "core/state/editor.h"

using namespace gt;

namespace {

// A lesson of one demonstration and one exercise, with each field on its own line.
std::string small_lesson(const std::string& exercise_extra = "", const std::string& target = R"({ "material": { "front": { "shininess": 60 } } })") {
    return R"({
  "gltutor_lesson": 1,
  "title": "Small",
  "steps": [
    { "title": "Look", "text": "Just look.", "state": { "model": { "name": "teapot" } } },
    {
      "title": "Shine",
      "state": { "model": { "name": "teapot" }, "material": { "front": { "shininess": 5 } } },
      "target": )" + target + R"(,
      "free": ["material.front.shininess", "lights[0].position[3]"])" + exercise_extra + R"(
    }
  ]
})";
}

// The error parse_lesson throws for `text`, or "" when it reads.
std::string lesson_error(const std::string& text) {
    try {
        parse_lesson(text, "bad.json");
    } catch (const LessonError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
        return e.what();
    }
    return "";
}

::testing::AssertionResult says(const std::string& err, const std::string& part) {
    if (err.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "\"" << err << "\" does not say \"" << part << "\"";
}

}  // namespace

TEST(LessonFormat, ReadsStepsWithDefaultsAndATargetOverTheState) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    EXPECT_EQ(l.title, "Small");
    ASSERT_EQ(l.steps.size(), 2u);
    EXPECT_EQ(l.exercises(), 1);
    const LessonStep& demo = l.steps[0];
    EXPECT_FALSE(demo.is_exercise());
    EXPECT_FALSE(demo.lock());
    Scene expected = default_scene(Tutor::LightMaterial);
    expected.model.name = "teapot";
    EXPECT_EQ(demo.state, expected);  // omitted fields: the tutor's defaults
    const LessonStep& ex = l.steps[1];
    ASSERT_TRUE(ex.is_exercise());
    EXPECT_EQ(ex.pass, kDefaultPass);
    EXPECT_EQ(ex.state.front.shininess, 5);
    Scene target = ex.state;  // omitted fields of the target: the step's state
    target.front.shininess = 60;
    EXPECT_EQ(*ex.target, target);
}

TEST(LessonFormat, FreePathsNameAWholeRowOrOneComponent) {
    const auto whole = parse_free_path("material.front.diffuse");
    ASSERT_TRUE(whole);
    EXPECT_EQ(whole->component, -1);
    const auto w = parse_free_path("lights[0].position[3]");
    ASSERT_TRUE(w);
    EXPECT_EQ(w->param, find_param("lights[0].position"));
    EXPECT_EQ(w->component, 3);
    EXPECT_FALSE(parse_free_path("lights[0].position[4]"));
    EXPECT_FALSE(parse_free_path("material.front.shininess[0]"));  // one number has no components
    EXPECT_FALSE(parse_free_path("material.front.colour"));
    EXPECT_FALSE(parse_free_path("lights[8].position"));

    const Lesson l = parse_lesson(small_lesson(), "small.json");
    const LessonStep& ex = l.steps[1];
    const ParamDesc& pos = *find_param("lights[0].position");
    EXPECT_TRUE(ex.is_free(*find_param("material.front.shininess"), 0));
    EXPECT_TRUE(ex.is_free(pos, 3));
    EXPECT_FALSE(ex.is_free(pos, 0));
    EXPECT_FALSE(ex.is_free(*find_param("material.front.diffuse"), 1));
}

TEST(LessonFormat, ApplyFreeTakesOnlyTheFreeComponents) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    const LessonStep& ex = l.steps[1];
    Scene student = ex.state;
    student.front.shininess = 42;            // free
    student.lights[0].position = {9, 9, 9, 0};  // only w is free
    student.front.diffuse = {1, 0, 0, 1};    // locked
    student.model.name = "torus";            // locked
    const Scene graded = ex.apply_free(student);
    EXPECT_EQ(graded.front.shininess, 42);
    EXPECT_EQ(graded.lights[0].position, (Vec4{-2, 2, 2, 0}));
    EXPECT_EQ(graded.front.diffuse, ex.state.front.diffuse);
    EXPECT_EQ(graded.model.name, "teapot");
}

TEST(LessonFormat, TheLockExplainsItselfInTermsOfWhatIsFree) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    const auto lock = l.steps[1].lock();
    ASSERT_TRUE(lock);
    EXPECT_TRUE(says(lock->reason, "locked in this exercise: only material.front.shininess, lights[0].position[3] may change"));
    const std::string material = R"(, "free": ["material.front.ambient", "material.front.diffuse"])";
    const std::string text = R"({"gltutor_lesson": 1, "title": "M", "steps": [{"title": "Gold",
        "target": {"material": {"front": {"diffuse": [1, 0.8, 0, 1]}}})" + material + "}]}";
    EXPECT_TRUE(says(parse_lesson(text, "m.json").steps[0].lock()->reason, "only the material may change"));
}

TEST(LessonBadInput, UnknownFreePathNamesFileLineAndField) {
    std::string text = small_lesson();
    text.replace(text.find("lights[0].position[3]"), 21, "lights[0].positon[3]");
    const std::string err = lesson_error(text);
    EXPECT_TRUE(says(err, "bad.json:10: field steps[1].free[1]: \"lights[0].positon[3]\" is not a parameter; legal:"));
}

TEST(LessonBadInput, TooManyStepsAndTooLargeAFile) {
    auto steps = [](int n) {
        std::string t = R"({"gltutor_lesson": 1, "title": "Many", "steps": [)";
        for (int i = 0; i < n; ++i) t += std::string(i ? "," : "") + R"({"title": "s"})";
        return t + "]}";
    };
    EXPECT_EQ(lesson_error(steps(kMaxLessonSteps)), "");
    EXPECT_TRUE(says(lesson_error(steps(kMaxLessonSteps + 1)), "field steps: 501 steps; legal: 1..500"));
    // 100 000 steps do not even fit the state file's size limit: refused before parsing.
    EXPECT_TRUE(says(lesson_error(steps(100000)), "bad.json: 1500050 bytes is too large for a lesson file; legal: at most 262144 bytes"));
    EXPECT_TRUE(says(lesson_error(steps(0)), "field steps: 0 steps; legal: 1..500"));
}

TEST(LessonBadInput, NanOrNegativeOrHugePass) {
    EXPECT_TRUE(says(lesson_error(small_lesson(R"(, "pass": -1)")), "bad.json:10: field steps[1].pass: -1 is out of range; legal: [0, 255]"));
    EXPECT_TRUE(says(lesson_error(small_lesson(R"(, "pass": 1e999)")), "bad.json:10: number overflow"));
    EXPECT_TRUE(says(lesson_error(small_lesson(R"(, "pass": "3")")), "field steps[1].pass: expected a number"));
    // JSON has no NaN: the parser stops at it, naming the line.
    EXPECT_TRUE(says(lesson_error(small_lesson(R"(, "pass": NaN)")), "bad.json:10: syntax error"));
    EXPECT_EQ(parse_lesson(small_lesson(R"(, "pass": 1.5)"), "ok.json").steps[1].pass, 1.5f);
}

TEST(LessonBadInput, ATargetThatIsNotAValidStateNamesTheFieldInside) {
    const std::string err = lesson_error(small_lesson("", R"({ "lights": [ { "spot_cutoff": 95 } ] })"));
    EXPECT_TRUE(says(err, "bad.json:9: field steps[1].target.lights[0].spot_cutoff: 95 is out of range; legal: [0, 90] or exactly 180"));
    EXPECT_TRUE(says(lesson_error(small_lesson("", "[1, 2]")), "field steps[1].target: expected a JSON object"));
    EXPECT_TRUE(says(lesson_error(small_lesson("", R"({ "colour": 1 })")), "field steps[1].target.colour: unknown field"));
}

TEST(LessonBadInput, TargetsMustBeReachableThroughTheFreeParameters) {
    const std::string err = lesson_error(small_lesson("", R"({ "material": { "front": { "diffuse": [1, 0, 0, 1] } } })"));
    EXPECT_TRUE(says(err, "field steps[1].target: material.front.diffuse[0] differs from the state but is not free"));
    EXPECT_TRUE(says(lesson_error(small_lesson("", R"({ "material": { "front": { "shininess": 5 } } })")),
                     "field steps[1].target: equals the state"));
    const std::string no_free = R"({"gltutor_lesson": 1, "title": "T", "steps": [{"title": "x",
        "target": {"shade_model": "flat"}}]})";
    EXPECT_TRUE(says(lesson_error(no_free), "field steps[0].free: an exercise needs free parameters"));
    const std::string pass_alone = R"({"gltutor_lesson": 1, "title": "T", "steps": [{"title": "x", "pass": 2}]})";
    EXPECT_TRUE(says(lesson_error(pass_alone), "field steps[0].pass: a step without a target is not scored"));
    const std::string model_free = R"({"gltutor_lesson": 1, "title": "T", "steps": [{"title": "x", "free": ["model.name"]}]})";
    EXPECT_TRUE(says(lesson_error(model_free), "field steps[0].free[0]: model.name cannot be free"));
}

TEST(LessonBadInput, UnknownFieldsVersionsAndShapes) {
    std::string text = small_lesson();
    text.replace(text.find("\"text\""), 6, "\"txet\"");
    EXPECT_TRUE(says(lesson_error(text), "bad.json:5: field steps[0].txet: unknown field; legal: title, text, state"));
    EXPECT_TRUE(says(lesson_error(R"({"gltutor_lesson": 1, "title": "T", "steps": [{"title": "x"}], "author": "me"})"),
                     "field author: unknown field"));
    EXPECT_TRUE(says(lesson_error(R"({"gltutor_lesson": 2, "title": "T", "steps": []})"), "field gltutor_lesson: 2 is not a version"));
    EXPECT_TRUE(says(lesson_error(R"({"tutor": "lightmaterial"})"), "bad.json:1: not a gltutor lesson"));
    EXPECT_TRUE(says(lesson_error(R"({"gltutor_lesson": 1, "title": "", "steps": [{"title": "x"}]})"), "field title: is empty"));
    EXPECT_TRUE(says(lesson_error(R"({"gltutor_lesson": 1, "title": "T", "steps": [{"text": "x"}]})"), "field steps[0]: has no title"));
    EXPECT_TRUE(says(lesson_error(R"({"gltutor_lesson": 1, "title": "T", "title": "U", "steps": []})"), "field title appears twice"));
    EXPECT_TRUE(says(lesson_error(R"({"gltutor_lesson": 1, "title": "T", "steps": [{"title": "x", "hints": "one"}]})"),
                     "field steps[0].hints: expected an array of strings"));
    std::string deep = R"({"gltutor_lesson": 1, "title": "T", "steps": [{"title": "x", "text": )";
    deep += std::string(40, '[') + std::string(40, ']') + "}]}";
    EXPECT_TRUE(says(lesson_error(deep), "nested more than 32 deep"));
    EXPECT_TRUE(says(lesson_error("{\"gltutor_lesson\": 1,\n\"title\": \"T\",\n\"steps\": [{\"title\": \"x\"}"), "bad.json:3: syntax error"));
}

TEST(LessonBadInput, AMissingFileOrUnknownNameSaysWhatIsLegal) {
    try {
        load_lesson("no-such-lesson");
        FAIL();
    } catch (const LessonError& e) {
        EXPECT_TRUE(says(e.what(), "no-such-lesson: not a built-in lesson and no such file; legal: lecture11"));
    }
}

// ---- answers files -------------------------------------------------------------------------

namespace {

std::string answers_error(const std::string& text, const Lesson& l) {
    try {
        parse_answers(text, "answers.json", l);
    } catch (const LessonError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(AnswersFile, WritesAndReadsBackExactly) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    Answers a;
    a.lesson = "Small";
    Scene s = l.steps[1].state;
    s.front.shininess = 33.3f;
    s.lights[0].position[3] = 0;
    a.states[2] = s;
    a.states[1] = l.steps[0].state;
    const Answers back = parse_answers(answers_to_json(a), "answers.json", l);
    EXPECT_EQ(back.lesson, a.lesson);
    EXPECT_EQ(back.states, a.states);
}

TEST(AnswersFile, TheStudentsNameIsKeptExactlyAndChecked) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    Answers a;
    a.lesson = "Small";
    a.student = "Zo\u00eb \"=HYPERLINK(1)\", \u5f20\u4f1f";
    a.states[1] = l.steps[0].state;
    const std::string text = answers_to_json(a);
    EXPECT_NE(text.find("\"student\": "), std::string::npos);
    EXPECT_EQ(parse_answers(text, "answers.json", l).student, a.student);
    a.student.clear();  // no name: no field
    EXPECT_EQ(answers_to_json(a).find("student"), std::string::npos);
    const std::string long_name(201, 'x');
    EXPECT_TRUE(says(answers_error(R"({"gltutor_answers": 1, "lesson": "Small", "student": ")" + long_name + R"("})", l),
                     "field student: the name is 201 characters long; legal: at most 200"));
    EXPECT_TRUE(answers_error(R"({"gltutor_answers": 1, "lesson": "Small", "student": ")" + std::string(200, 'x') + R"("})", l).empty());
    EXPECT_TRUE(says(answers_error(R"({"gltutor_answers": 1, "lesson": "Small", "student": "a\tb"})", l),
                     "field student: the name holds a control character"));
    EXPECT_TRUE(says(answers_error(R"({"gltutor_answers": 1, "lesson": "Small", "student": 7})", l),
                     "field student: expected the student's name as a string"));
}

TEST(AnswersFile, OmittedFieldsTakeTheStepsStart) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    const Answers a = parse_answers(R"({"gltutor_answers": 1, "lesson": "Small",
        "answers": [{"step": 2, "state": {"material": {"front": {"shininess": 50}}}}]})", "a.json", l);
    Scene expected = l.steps[1].state;
    expected.front.shininess = 50;
    EXPECT_EQ(a.states.at(2), expected);
}

TEST(AnswersBadInput, AnotherLessonStepsOutOfRangeAndTwice) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    EXPECT_TRUE(says(answers_error(R"({"gltutor_answers": 1, "lesson": "Big", "answers": []})", l),
                     "answers.json:1: field lesson: answers for another lesson, \"Big\", not for \"Small\" (small.json)"));
    const std::string step3 = "{\"gltutor_answers\": 1, \"lesson\": \"Small\",\n\"answers\": [\n{\"step\": 3}]}";
    EXPECT_TRUE(says(answers_error(step3, l), "answers.json:3: field answers[0].step: 3 is not a step of this lesson; legal: 1..2"));
    EXPECT_TRUE(says(answers_error(R"({"gltutor_answers": 1, "lesson": "Small", "answers": [{"step": 0}]})", l), "legal: 1..2"));
    EXPECT_TRUE(says(answers_error(R"({"gltutor_answers": 1, "lesson": "Small", "answers": [{"step": 1.5}]})", l), "legal: 1..2"));
    EXPECT_TRUE(says(answers_error(R"({"gltutor_answers": 1, "lesson": "Small", "answers": [{"step": 2}, {"step": 2}]})", l),
                     "field answers[1].step: step 2 is answered twice"));
    EXPECT_TRUE(says(answers_error(R"({"gltutor_answers": 1, "lesson": "Small", "answers": [{"step": 2, "score": 100}]})", l),
                     "field answers[0].score: unknown field"));
    EXPECT_TRUE(says(answers_error(R"({"gltutor_answers": 1, "lesson": "Small", "answers": [{"step": 2, "state": {"material": {"front": {"shininess": 200}}}}]})", l),
                     "field answers[0].state.material.front.shininess: 200 is out of range; legal: [0, 128]"));
    EXPECT_TRUE(says(answers_error(R"({"gltutor_lesson": 1})", l), "not a gltutor answers file"));
}

// ---- the Editor's lock ---------------------------------------------------------------------

namespace {

Editor locked_editor(const LessonStep& st) {
    Editor ed(st.state);
    ed.set_lock(st.lock());
    return ed;
}

}  // namespace

TEST(EditorLock, ALockedNumberDoesNotMoveAndTheEditorSaysWhy) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    Editor ed = locked_editor(l.steps[1]);
    const ParamDesc& diffuse = *find_param("material.front.diffuse");
    const float before = ed.scene().front.diffuse[0];
    EXPECT_EQ(ed.set(diffuse, 0, 0.1f), before);
    EXPECT_EQ(ed.scene().front.diffuse[0], before);
    EXPECT_FALSE(ed.can_undo());
    EXPECT_TRUE(says(ed.refusal(), "material.front.diffuse[0] is locked in this exercise: only material.front.shininess"));
    ASSERT_TRUE(ed.locked_reason(diffuse, 0));
    EXPECT_TRUE(ed.is_locked(diffuse, 0));

    const ParamDesc& shininess = *find_param("material.front.shininess");
    EXPECT_FALSE(ed.locked_reason(shininess, 0));
    EXPECT_EQ(ed.set(shininess, 0, 77), 77);
    EXPECT_EQ(ed.refusal(), "");
    EXPECT_TRUE(ed.can_undo());

    const ParamDesc& pos = *find_param("lights[0].position");
    EXPECT_EQ(ed.set(pos, 0, 5), -2);  // x is locked
    EXPECT_EQ(ed.set(pos, 3, 0), 0);   // w is free
    EXPECT_EQ(ed.scene().lights[0].position, (Vec4{-2, 2, 2, 0}));
}

TEST(EditorLock, ADragOverALockedNumberMakesNoUndoStep) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    Editor ed = locked_editor(l.steps[1]);
    const ParamDesc& cutoff = *find_param("lights[0].spot_cutoff");
    ed.begin("drag lights[0].spot_cutoff");
    for (float v : {170.f, 90.f, 45.f}) ed.set(cutoff, 0, v);
    ed.end();
    EXPECT_EQ(ed.scene(), l.steps[1].state);
    EXPECT_FALSE(ed.can_undo());
}

TEST(EditorLock, ReplaceAndSetTextKeepLockedComponents) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    const LessonStep& st = l.steps[1];
    Editor ed = locked_editor(st);
    Scene preset = default_scene(Tutor::LightPosition);  // a preset, a reset or a file: all of it
    preset.front.shininess = 99;
    preset.lights[0].position = {1, 2, 3, 0};
    ed.replace(preset, "open file");
    Scene expected = st.state;
    expected.front.shininess = 99;
    expected.lights[0].position[3] = 0;
    EXPECT_EQ(ed.scene(), expected);
    EXPECT_TRUE(says(ed.refusal(), "is locked in this exercise"));

    ed.set_text(*find_param("model.name"), "sphere");
    EXPECT_EQ(ed.scene().model.name, "teapot");
    EXPECT_TRUE(says(ed.refusal(), "model.name is locked"));

    // Undo goes back through the lock too; clearing the lock frees everything.
    EXPECT_TRUE(ed.undo());
    EXPECT_EQ(ed.scene(), st.state);
    ed.set_lock(std::nullopt);
    ed.set_text(*find_param("model.name"), "sphere");
    EXPECT_EQ(ed.scene().model.name, "sphere");
    EXPECT_EQ(ed.refusal(), "");
}

TEST(EditorLock, UndoOfHistoryFromBeforeTheLockChangesOnlyFreeComponents) {
    const Lesson l = parse_lesson(small_lesson(), "small.json");
    const LessonStep& st = l.steps[1];
    Scene other = st.state;
    other.front.diffuse = {1, 0, 0, 1};
    other.front.shininess = 20;
    Editor ed(other);
    ed.replace(st.state, "open the step");  // no lock yet: the step's start, whole
    ed.set_lock(st.lock());
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(ed.scene().front.diffuse, st.state.front.diffuse);  // locked: kept
    EXPECT_EQ(ed.scene().front.shininess, 20);                     // free: undone
}
