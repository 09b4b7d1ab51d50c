// test_lessons_score.cpp: scoring through OSMesa and the built-in lesson lecture11: every
// exercise passes with its target's values for the free parameters and fails at its start, and
// the term named at the start is the one the exercise is about.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <glm/trigonometric.hpp>

#include "core/lessons/lesson.h"
#include "core/lessons/score.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"

using namespace gt;

namespace {

constexpr int kSize = 128;  // the mean hardly depends on the size (docs/lessons.md); the time does

struct Gl {
    OffscreenContext ctx{kSize, kSize};
    Renderer r;
    ~Gl() { r.clear_cache(); }
};

ScoredView flat_view(int w, int h, uint8_t grey, uint8_t covered) {
    ScoredView v;
    v.image.width = w;
    v.image.height = h;
    v.image.rgba.assign(static_cast<size_t>(w) * h * 4, grey);
    v.covered.assign(static_cast<size_t>(w) * h, covered);
    return v;
}

}  // namespace

TEST(LessonScore, MeanDifferenceCountsOnlyPixelsTheModelCovers) {
    ScoredView a = flat_view(10, 10, 100, 0), b = flat_view(10, 10, 100, 0);
    EXPECT_EQ(mean_difference(a, b), 0);  // nothing covered
    // The model covers 10 pixels in a and 10 others in b; where only one covers, the other shows
    // its clear colour, and the 80 pixels covered by neither do not dilute the mean.
    for (int i = 0; i < 10; ++i) {
        a.covered[static_cast<size_t>(i)] = 1;
        b.covered[static_cast<size_t>(50 + i)] = 1;
        for (int c = 0; c < 3; ++c) a.image.rgba[static_cast<size_t>(i) * 4 + c] = 130;
    }
    EXPECT_DOUBLE_EQ(mean_difference(a, b), 30.0 * 10 / 20);
    EXPECT_DOUBLE_EQ(mean_difference(a, a), 0);
    EXPECT_EQ(mean_difference(a, flat_view(5, 5, 0, 1)), 255);  // sizes differ: as far apart as can be
}

TEST(LessonScore, RenderedCoverageIsWhereTheModelIs) {
    Gl gl;
    Scene s = default_scene(Tutor::LightMaterial);
    const ScoredView v = render_scored(gl.r, s, kSize, kSize);
    size_t covered = 0;
    for (auto c : v.covered) covered += c;
    EXPECT_GT(covered, v.covered.size() / 10);
    EXPECT_LT(covered, v.covered.size() / 2);
    EXPECT_EQ(v.covered[0], 0);  // a corner is the clear colour
    const uint8_t* corner = v.image.at(0, 0);
    EXPECT_EQ(corner[0], 51);
    // The torus' ring, 0.5 to 1 from its centre: its right side, and the hole in the middle.
    const float pixels_per_unit = kSize / 2 / std::tan(glm::radians(s.camera.fovy / 2)) / s.camera.eye[2];
    const size_t row = static_cast<size_t>(kSize / 2) * kSize;
    EXPECT_EQ(v.covered[row + kSize / 2 + static_cast<size_t>(0.75f * pixels_per_unit)], 1);
    EXPECT_EQ(v.covered[row + kSize / 2], 0);
}

TEST(LessonScore, TheLockedParametersOfAnAnswerAreIgnored) {
    Gl gl;
    const Lesson l = load_lesson("lecture11");
    const LessonStep* shine = nullptr;
    for (const auto& st : l.steps)
        if (st.title == "Exercise: shininess") shine = &st;
    ASSERT_TRUE(shine);
    Scene answer = *shine->target;
    answer.front.diffuse = {1, 0, 0, 1};   // locked: a hand-edited file cannot change it
    answer.lights[0].enabled = false;
    EXPECT_TRUE(score_step(gl.r, *shine, answer, kSize, kSize).passed);
    answer.front.shininess = shine->state.front.shininess;
    const StepScore failed = score_step(gl.r, *shine, answer, kSize, kSize);
    EXPECT_FALSE(failed.passed);
    ASSERT_TRUE(failed.diagnosis.term);
    EXPECT_EQ(*failed.diagnosis.term, Term::Specular);
    EXPECT_EQ(failed.diagnosis.advice, "the highlight is too wide: the specular term differs most");
    // The other way round: too narrow.
    answer.front.shininess = 128;
    EXPECT_EQ(score_step(gl.r, *shine, answer, kSize, kSize).diagnosis.advice,
              "the highlight is too narrow: the specular term differs most");
}

TEST(Lecture11, FollowsTheLecturesOutline) {
    const Lesson l = load_lesson("lecture11");
    EXPECT_EQ(l.title, "Lecture 11: OpenGL lighting");
    EXPECT_GE(l.steps.size(), 14u);
    EXPECT_GE(l.exercises(), 8);
    std::string all;
    for (const auto& st : l.steps) {
        EXPECT_FALSE(st.text.empty()) << st.title;
        if (st.is_exercise()) {
            EXPECT_GE(st.hints.size(), 2u) << st.title;
        }
        all += st.title + " " + st.text + "\n";
    }
    for (const char* topic : {"GL_FLAT", "GL_SMOOTH", "GL_EMISSION", "create geometry", "GL_LIGHT_MODEL_AMBIENT",
                              "N.L", "half-angle", "GL_SHININESS", "jerky", "tessellation", "Phong", "w = 0",
                              "attenuation", "GL_SPOT_CUTOFF", "gluLookAt", "GLSL", "less shiny",
                              "ambient, diffuse and specular"})
        EXPECT_NE(all.find(topic), std::string::npos) << topic;
    // The lecture's source is the lecturer's template and reads back as the same lesson.
    const Lesson again = parse_lesson(*builtin_lesson_text("lecture11"), "copy.json");
    EXPECT_EQ(again.steps.size(), l.steps.size());
}

TEST(Lecture11, EveryExercisePassesAtItsTargetAndFailsAtItsStart) {
    Gl gl;
    const Lesson l = load_lesson("lecture11");
    for (size_t i = 0; i < l.steps.size(); ++i) {
        const LessonStep& st = l.steps[i];
        if (!st.is_exercise()) continue;
        SCOPED_TRACE("step " + std::to_string(i + 1) + ": " + st.title);
        // The target's values for the free parameters, over the start: drawn, not assumed.
        const Scene student = st.apply_free(*st.target);
        const RenderedScene target = render_with_terms(gl.r, *st.target, kSize, kSize);
        const ScoredView solved = render_scored(gl.r, student, kSize, kSize);
        EXPECT_EQ(mean_difference(solved, target.whole), 0);
        EXPECT_TRUE(score_step(gl.r, st, student, kSize, kSize, &target).passed);
        // The start fails, and by a margin a student sees.
        const StepScore start = score_step(gl.r, st, st.state, kSize, kSize, &target);
        EXPECT_FALSE(start.passed);
        EXPECT_GT(start.mean, 1.5 * st.pass);
        EXPECT_TRUE(start.diagnosis.term);
        EXPECT_NE(start.diagnosis.advice.find("term differs most"), std::string::npos);
    }
}

TEST(Lecture11, TheTermNamedAtTheStartIsTheExercisesOwn) {
    Gl gl;
    const Lesson l = load_lesson("lecture11");
    const std::map<std::string, std::pair<Term, std::string>> expected = {
        {"Exercise: colour comes from the material", {Term::Diffuse, "the lit side has the wrong colour"}},
        {"Exercise: emission, a glow of its own", {Term::Emission, "the model should glow"}},
        {"Exercise: ambient light everywhere", {Term::Ambient, "the unlit side should not be black"}},
        {"Exercise: the ambient of a light", {Term::Ambient, "the unlit side should not be black"}},
        {"Exercise: diffuse, N dot L", {Term::Diffuse, "the light falls from another direction"}},
        {"Exercise: shininess", {Term::Specular, "the highlight is too wide"}},
        {"Exercise: attenuation", {Term::Diffuse, "the lit side is too bright"}},
        {"Exercise: a spotlight", {Term::Diffuse, "the lit area is too large"}},
        {"Exercise: smooth the teapot", {Term::Diffuse, "the lit side differs in shape"}},
    };
    int seen = 0;
    for (const auto& st : l.steps) {
        const auto it = expected.find(st.title);
        if (it == expected.end()) continue;
        ++seen;
        const StepScore sc = score_step(gl.r, st, st.state, kSize, kSize);
        ASSERT_TRUE(sc.diagnosis.term) << st.title;
        EXPECT_EQ(*sc.diagnosis.term, it->second.first) << st.title << ": " << sc.diagnosis.advice;
        EXPECT_EQ(sc.diagnosis.advice.rfind(it->second.second, 0), 0u) << st.title << ": " << sc.diagnosis.advice;
    }
    EXPECT_EQ(seen, static_cast<int>(expected.size()));
}
