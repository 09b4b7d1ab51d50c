// test_answers_start.cpp: a field an answer does not name always comes from the step's start,
// whatever tutor the answer names. Before, an answer of just {"tutor": "lightposition"} took
// the other tutor's defaults for every omitted field, free ones included, and so passed "smooth
// the teapot" without touching shade_model.
#include <gtest/gtest.h>

#include "core/lessons/answers.h"
#include "core/lessons/lesson.h"
#include "core/state/param_lock.h"
#include "core/state/params.h"

using namespace gt;

namespace {

std::string answer_naming(int step, const char* tutor) {
    return std::string(R"({"gltutor_answers": 1, "lesson": "Lecture 11: OpenGL lighting", "answers": [{"step": )") +
           std::to_string(step) + R"(, "state": {"tutor": ")" + tutor + R"("}}]})";
}

}  // namespace

TEST(AnswersStart, AnOmittedFieldComesFromTheStepsStartWhateverTutorTheAnswerNames) {
    const Lesson l = load_lesson("lecture11");
    // The fields in which the two tutors' defaults differ: each must still come from the start.
    const Scene lm = default_scene(Tutor::LightMaterial), lp = default_scene(Tutor::LightPosition);
    std::vector<std::string> differing;
    for (const ParamDesc& p : param_table())
        if (p.path != "tutor" && !first_locked_difference(lm, lp, [&](const ParamDesc& q, int) { return &q != &p; }).empty())
            differing.push_back(p.path);
    ASSERT_GE(differing.size(), 3u);  // the light, the camera, the model, ...
    int exercises = 0;
    for (size_t i = 0; i < l.steps.size(); ++i) {
        const LessonStep& st = l.steps[i];
        if (!st.is_exercise()) continue;
        ++exercises;
        for (const char* tutor : {"lightmaterial", "lightposition"}) {
            const Answers a = parse_answers(answer_naming(static_cast<int>(i) + 1, tutor), "a.json", l);
            const Scene& read = a.states.at(static_cast<int>(i) + 1);
            // What grading draws: the free components over the start. Untouched: the start.
            EXPECT_EQ(st.apply_free(read), st.state) << st.title << " (" << tutor << ")";
            for (const std::string& path : differing) {
                const ParamDesc& p = *find_param(path);
                EXPECT_EQ(first_locked_difference(read, st.state, [&](const ParamDesc& q, int) { return &q != &p; }), "")
                    << st.title << " (" << tutor << "): " << path << " not from the start";
            }
        }
    }
    EXPECT_GE(exercises, 14);
}

TEST(AnswersStart, AStepsOwnStateStillStartsFromTheTutorItNames) {
    const std::string lesson = R"({"gltutor_lesson": 1, "title": "t", "steps": [
        {"title": "a", "state": {"tutor": "lightposition"}}]})";
    const Lesson l = parse_lesson(lesson, "l.json");
    EXPECT_EQ(l.steps[0].state, default_scene(Tutor::LightPosition));
}
