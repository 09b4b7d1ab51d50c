// test_authoring.cpp: writing a lesson, GL-free. The lesson writer's file reads back to the same
// lesson (and `gltutor lesson show` passes it); OBJ models go beside the lesson, never above its
// folder; a state written over its base reads back to itself; each authoring change is one undo
// step, in one history with the Editor's; Set target frees what differs; clicks free and lock
// components and rows; the checks that need no picture, and the pass advice from given numbers;
// the draft in the session file.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "core/lessons/authoring.h"
#include "core/lessons/authoring_checks.h"
#include "core/lessons/lesson_writer.h"
#include "core/state/json_document.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

const ParamDesc& param(const std::string& path) { return *find_param(path); }

Scene teapot() {
    Scene s = default_scene(Tutor::LightMaterial);
    s.model.name = "teapot";
    s.model.tessellation = 8;
    return s;
}

// A three-step draft: a text step, a colour exercise, and a lightposition exercise with a
// student shader freed as a whole.
LessonDraft three_steps() {
    LessonDraft d;
    d.title = "Written in the window";
    DraftStep look;
    look.title = "Look";
    look.text = "A teapot.\n\nIt is lit.";
    look.state = teapot();
    DraftStep gold;
    gold.title = "Make it gold";
    gold.state = teapot();
    gold.target = teapot();
    gold.target->front.diffuse = {0.75f, 0.61f, 0.23f, 1};
    gold.free = {"material.front.diffuse"};
    gold.pass = 2.5f;
    gold.hints = {"Gold is red and green.", "Hardly any blue."};
    DraftStep light;
    light.title = "Move the light";
    light.state = default_scene(Tutor::LightPosition);
    light.state.shader.fragment = "void main() { gl_FragColor = gl_Color; }\n";
    light.state.shader.vertex = "void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color; }\n";
    light.target = light.state;
    light.target->lights[0].position[0] = 1.5f;
    light.target->shader = {};
    light.free = {"lights[0].position[0]", "shader.vertex", "shader.fragment"};
    d.steps = {look, gold, light};
    return d;
}

std::string fresh_dir(const std::string& name) {
    const std::string dir = temp_dir() + "/" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

bool says(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(LessonWriter, TheSavedFileReadsBackToTheSameLesson) {
    const std::string dir = fresh_dir("writer-roundtrip");
    const std::string path = dir + "/lesson.json";
    LessonDraft d = three_steps();
    d.path = path;
    const Lesson back = save_lesson(d, path);
    EXPECT_EQ(back.steps.size(), 3u);
    EXPECT_EQ(back.exercises(), 2);
    EXPECT_EQ(draft_of(load_lesson(path), path), d) << slurp(path);
    // Only what differs is written: the text step's state names the teapot and little else.
    const std::string text = slurp(path);
    EXPECT_TRUE(says(text, "\"teapot\"")) << text;
    EXPECT_FALSE(says(text, "quadratic_attenuation")) << text;
    EXPECT_TRUE(says(text, "\"tutor\": \"lightposition\"")) << text;
    // The lesson show of the command line passes it.
    const RunResult r = run(gltutor() + " lesson show " + path);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(says(r.out, "3 steps, 2 exercises")) << r.out;
}

TEST(LessonWriter, RandomDraftsReadBackToThemselves) {
    std::mt19937 rng(11);
    const std::string dir = fresh_dir("writer-random");
    for (int n = 0; n < 40; ++n) {
        LessonDraft d;
        d.title = "Random " + std::to_string(n);
        d.path = dir + "/l" + std::to_string(n) + ".json";
        const int steps = 1 + static_cast<int>(rng() % 4);
        for (int i = 0; i < steps; ++i) {
            DraftStep s;
            s.title = "Step " + std::to_string(i);
            s.state = default_scene(rng() % 2 ? Tutor::LightMaterial : Tutor::LightPosition);
            const ParamDesc& p = param_table()[rng() % param_table().size()];
            if (p.kind == ParamKind::Float && may_be_free(p)) {
                s.target = s.state;
                for (int c = 0; c < p.count; ++c)
                    set_param(*s.target, p, c, p.clamp(p.floats_of(s.state)[c] + 0.25f * static_cast<float>(1 + c)));
                if (*s.target == s.state) s.target.reset();
                else s.free = {p.path};
            }
            d.steps.push_back(s);
        }
        const std::string text = lesson_text(d, d.path);
        Lesson back;
        try {
            back = save_lesson(d, d.path);
        } catch (const std::exception& e) {
            ADD_FAILURE() << e.what() << "\n" << text;
            continue;
        }
        EXPECT_EQ(draft_of(back, d.path), d) << text;
    }
}

TEST(LessonWriter, ObjModelsAreBesideTheLessonNeverAbove) {
    const std::string dir = fresh_dir("writer-models");
    std::filesystem::create_directories(dir + "/lesson/models");
    std::filesystem::copy_file(std::string(GLTUTOR_MODELS_DIR) + "/al.obj", dir + "/lesson/models/al.obj");
    std::filesystem::copy_file(std::string(GLTUTOR_MODELS_DIR) + "/al.obj", dir + "/outside.obj");
    LessonDraft d = three_steps();
    d.steps[1].state.model.name = dir + "/lesson/models/al.obj";
    d.steps[1].target->model.name = d.steps[1].state.model.name;
    const std::string path = dir + "/lesson/lesson.json";
    save_lesson(d, path);
    const std::string text = slurp(path);
    EXPECT_TRUE(says(text, "\"name\": \"models/al.obj\"")) << text;  // relative to the lesson
    EXPECT_FALSE(says(text, dir)) << "no absolute path in the file";
    // Read back from another working directory, the model is the same file.
    const Lesson back = load_lesson(path);
    EXPECT_EQ(std::filesystem::weakly_canonical(back.steps[1].state.model.name),
              std::filesystem::weakly_canonical(dir + "/lesson/models/al.obj"));
    // A model outside the lesson's folder is refused before anything is written.
    d.steps[1].state.model.name = dir + "/outside.obj";
    d.steps[1].target->model.name = d.steps[1].state.model.name;
    try {
        save_lesson(d, dir + "/lesson/other.json");
        ADD_FAILURE() << "saved a lesson whose model is above its folder";
    } catch (const LessonError& e) {
        EXPECT_TRUE(says(e.what(), "step 2")) << e.what();
        EXPECT_TRUE(says(e.what(), "is not in the lesson's folder")) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/lesson/other.json"));
    // A lesson file naming a model above its folder, or by an absolute path: one error, its line.
    write_text(dir + "/lesson/up.json", R"({"gltutor_lesson": 1, "title": "T",
  "steps": [ { "title": "S",
    "state": { "model": { "name": "../outside.obj" } } } ] })");
    try {
        load_lesson(dir + "/lesson/up.json");
        ADD_FAILURE() << "read a model above the lesson's folder";
    } catch (const LessonError& e) {
        EXPECT_TRUE(says(e.what(), "up.json:3: field steps[0].state.model.name: \"../outside.obj\" is above the lesson's folder"))
            << e.what();
    }
    write_text(dir + "/lesson/abs.json", R"({"gltutor_lesson": 1, "title": "T",
  "steps": [ { "title": "S", "state": { "model": { "name": ")" + dir + R"(/outside.obj" } } } ] })");
    EXPECT_THROW(load_lesson(dir + "/lesson/abs.json"), LessonError);
}

TEST(SceneDiff, AStateWrittenOverItsBaseReadsBackToItself) {
    std::mt19937 rng(5);
    for (int n = 0; n < 200; ++n) {
        const Scene base = default_scene(n % 2 ? Tutor::LightPosition : Tutor::LightMaterial);
        Scene s = base;
        for (int k = 0; k < 1 + n % 5; ++k) {
            const ParamDesc& p = param_table()[rng() % param_table().size()];
            if (p.kind != ParamKind::Float) continue;
            const int c = static_cast<int>(rng() % static_cast<unsigned>(p.count));
            set_param(s, p, c, p.clamp(p.floats_of(s)[c] + static_cast<float>(rng() % 100) / 37.0f));
        }
        if (n % 7 == 0) s.lights[5].enabled = !s.lights[5].enabled;
        if (s.camera.znear >= s.camera.zfar || s.camera.eye == s.camera.center) continue;
        const std::string text = scene_diff_json(base, s);
        const JsonDocument doc = parse_json_document(text, "diff.json");
        EXPECT_EQ(scene_from_document(doc, doc.root, "", base, StateBase::OverStart), s) << text;
        if (s == base) {
            EXPECT_EQ(text, "{}\n");
        }
    }
    // A shader the base has and the state has not is written as "".
    Scene with = default_scene(Tutor::LightMaterial);
    with.shader.fragment = "void main() { gl_FragColor = vec4(1.0); }\n";
    with.shader.vertex = "void main() { gl_Position = ftransform(); }\n";
    const Scene without = default_scene(Tutor::LightMaterial);
    const std::string text = scene_diff_json(with, without);
    const JsonDocument doc = parse_json_document(text, "diff.json");
    EXPECT_EQ(scene_from_document(doc, doc.root, "", with, StateBase::OverStart), without) << text;
}

TEST(Authoring, EveryChangeIsOneUndoStepInOneHistoryWithTheEditors) {
    Editor ed(teapot());
    Authoring a;
    std::vector<LessonDraft> seen{a.draft()};
    const auto changed = [&](const char* what) {
        EXPECT_EQ(a.changes(), seen.size()) << what;
        EXPECT_NE(a.draft(), seen.back()) << what;
        seen.push_back(a.draft());
    };
    a.add_step(ed.scene(), ed);
    changed("add step");
    a.add_exercise(ed.scene(), ed);
    changed("add exercise");
    ed.set(param("material.front.diffuse"), 0, 0.3f);  // an edit of the scene between
    a.set_target(ed.scene(), ed);
    changed("set target");
    a.toggle_free(param("material.front.shininess"), 0, ed);
    changed("free");
    a.set_step_title("Colour", ed);
    changed("title");
    a.begin_typing();
    a.set_step_text("R", ed);
    a.set_step_text("Re", ed);
    a.set_step_text("Red", ed);
    a.end_typing();
    changed("typing: one step");
    a.set_hints({"One", "Two"}, ed);
    changed("hints");
    a.set_pass(2.0f, ed);
    changed("pass");
    a.duplicate(1, ed);
    changed("duplicate");
    a.move(2, -2, ed);
    changed("move");
    a.remove(0, ed);
    changed("delete");
    a.set_title("Lesson", ed);
    changed("lesson title");
    // Undo walks back one change at a time, the scene's edit in its place between them.
    for (size_t i = seen.size() - 1; i >= 1; --i) {
        EXPECT_EQ(a.draft(), seen[i]);
        if (i == 3) {  // set target came after the edit: undone first, then the edit
            ASSERT_TRUE(a.undo(ed));
            EXPECT_EQ(a.draft(), seen[2]);
            EXPECT_EQ(ed.scene().front.diffuse[0], 0.3f);
            ASSERT_TRUE(a.undo(ed));
            EXPECT_EQ(ed.scene(), teapot()) << "the edit, undone in its turn";
            EXPECT_EQ(a.draft(), seen[2]);
            continue;
        }
        ASSERT_TRUE(a.undo(ed)) << i;
        EXPECT_EQ(a.draft(), seen[i - 1]) << i;
    }
    EXPECT_FALSE(a.can_undo(ed));
    // Redo walks forward in the same order.
    for (size_t i = 1; i < seen.size(); ++i) {
        if (i == 3) {
            ASSERT_TRUE(a.redo(ed));
            EXPECT_EQ(ed.scene().front.diffuse[0], 0.3f);
            EXPECT_EQ(a.draft(), seen[2]);
        }
        ASSERT_TRUE(a.redo(ed)) << i;
        EXPECT_EQ(a.draft(), seen[i]) << i;
    }
    // A new edit after an undo ends the redo of both.
    ASSERT_TRUE(a.undo(ed));
    ed.set(param("material.front.shininess"), 0, 40);
    EXPECT_FALSE(a.can_redo(ed));
}

TEST(Authoring, SetTargetFreesTheParametersThatDifferAndClicksFreeOrLockNumbers) {
    Editor ed(teapot());
    Authoring a;
    a.add_exercise(ed.scene(), ed);
    Scene t = ed.scene();
    t.front.diffuse[1] = 0.1f;
    t.lights[0].position[0] = 2;
    t.shader.fragment = "void main() { gl_FragColor = vec4(1.0); }\n";
    t.shader.vertex = "void main() { gl_Position = ftransform(); }\n";
    ASSERT_TRUE(a.set_target(t, ed));
    const std::vector<std::string> want{"material.front.diffuse", "lights[0].position", "shader.vertex", "shader.fragment"};
    for (const std::string& w : want)
        EXPECT_NE(std::find(a.selected_step()->free.begin(), a.selected_step()->free.end(), w), a.selected_step()->free.end()) << w;
    EXPECT_EQ(a.selected_step()->free.size(), want.size());
    EXPECT_TRUE(check_step(*a.selected_step(), 1).empty());
    // A click on one channel of a free colour locks that channel only; a click again frees it,
    // and the row is named whole again.
    a.toggle_free(param("material.front.diffuse"), 2, ed);
    EXPECT_FALSE(Authoring::is_free(*a.selected_step(), param("material.front.diffuse"), 2));
    EXPECT_TRUE(Authoring::is_free(*a.selected_step(), param("material.front.diffuse"), 1));
    a.toggle_free(param("material.front.diffuse"), 2, ed);
    EXPECT_NE(std::find(a.selected_step()->free.begin(), a.selected_step()->free.end(), "material.front.diffuse"),
              a.selected_step()->free.end());
    // A number never freed: one component; the shader: both stages at once.
    a.toggle_free(param("material.front.specular"), 0, ed);
    EXPECT_EQ(a.selected_step()->free.back(), "material.front.specular[0]");
    a.toggle_free(param("shader.fragment"), 0, ed);
    EXPECT_FALSE(Authoring::shader_free(*a.selected_step()));
    EXPECT_FALSE(Authoring::is_free(*a.selected_step(), param("shader.vertex"), 0));
    // The tutor and the model's name are never free.
    const size_t n = a.changes();
    a.toggle_free(param("model.name"), 0, ed);
    EXPECT_EQ(a.changes(), n);
}

TEST(AuthoringChecks, WhatNeedsNoPicture) {
    LessonDraft d = three_steps();
    EXPECT_TRUE(check_draft(d).empty());
    const auto first = [](const LessonDraft& x) { const auto p = check_draft(x); return p.empty() ? std::string() : p.front().what; };
    // A target that no free parameter can reach.
    d.steps[1].free = {"material.front.specular"};
    EXPECT_TRUE(says(first(d), "no free parameter can reach the target: material.front.diffuse[0] differs")) << first(d);
    EXPECT_EQ(check_draft(d).front().step, 2);
    // A target still at its start; an exercise with nothing free; a path that is no parameter.
    d = three_steps();
    d.steps[1].target = d.steps[1].state;
    EXPECT_TRUE(says(first(d), "the target is still the start")) << first(d);
    d = three_steps();
    d.steps[1].free.clear();
    EXPECT_TRUE(says(first(d), "has no free parameters")) << first(d);
    d = three_steps();
    d.steps[1].free = {"material.front.colour", "material.front.diffuse"};
    EXPECT_TRUE(says(first(d), "material.front.colour is not a parameter")) << first(d);
    d = three_steps();
    d.steps[0].title.clear();
    d.title.clear();
    EXPECT_EQ(check_draft(d).size(), 2u);
    EXPECT_TRUE(check_draft(LessonDraft{"T", "", {}, 0}).front().what.find("no steps") != std::string::npos);
}

TEST(AuthoringChecks, PassAdviceFromMeasurements) {
    StepMeasurements m;
    m.start_score = 40;
    m.nudges = {{"material.front.diffuse", "-0.02 each", 2.2}, {"material.front.shininess", "+2", 0.7}};
    PassAdvice a = advise_pass(m, 3, 2);
    EXPECT_EQ(a.suggested, 3.0f);  // 2.2 x 1.25 = 2.75, up to 3
    EXPECT_TRUE(a.problems.empty());
    EXPECT_TRUE(says(a.why, "the start scores 40.0")) << a.why;
    EXPECT_TRUE(says(a.why, "at most 2.2 (material.front.diffuse -0.02 each)")) << a.why;
    // So loose that the start passes.
    a = advise_pass(m, 45, 2);
    ASSERT_EQ(a.problems.size(), 1u);
    EXPECT_TRUE(says(a.problems[0].what, "pass 45.0 is so loose that the start passes")) << a.problems[0].what;
    EXPECT_EQ(a.problems[0].level, ProblemLevel::Error);
    // So tight that a change a student cannot see fails.
    a = advise_pass(m, 1, 2);
    ASSERT_EQ(a.problems.size(), 1u);
    EXPECT_TRUE(says(a.problems[0].what, "pass 1.0 is so tight that a change a student cannot see fails")) << a.problems[0].what;
    EXPECT_EQ(a.problems[0].level, ProblemLevel::Warning);
    // A start that already passes: the target is as close to it as an unseen change.
    m.start_score = 1.5;
    a = advise_pass(m, 3, 2);
    ASSERT_FALSE(a.problems.empty());
    EXPECT_TRUE(says(a.problems[0].what, "the start already passes")) << a.problems[0].what;
    // Nothing measurable to nudge (a switch): at least 1.
    m = {};
    m.start_score = 20;
    EXPECT_EQ(advise_pass(m, 3, 1).suggested, 1.0f);
}

TEST(AuthoringChecks, TheDraftIsPartOfTheSessionFile) {
    Session ses;
    ses.authoring = three_steps();
    ses.authoring->selected = 2;
    ses.authoring->path = "somewhere/lesson.json";
    ses.authoring->steps[1].target = ses.authoring->steps[1].state;  // unfinished: kept as it is
    const std::string text = session_to_json(ses);
    const Session back = session_from_json(text, "session.json");
    ASSERT_TRUE(back.authoring);
    EXPECT_EQ(back.authoring->title, ses.authoring->title);
    EXPECT_EQ(back.authoring->path, ses.authoring->path);
    EXPECT_EQ(back.authoring->selected, ses.authoring->selected);
    ASSERT_EQ(back.authoring->steps.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        const DraftStep &a = back.authoring->steps[i], &b = ses.authoring->steps[i];
        EXPECT_EQ(a.state, b.state) << i << "\n" << scene_diff_json(a.state, b.state);
        EXPECT_EQ(a.target, b.target) << i;
        if (a.target && b.target) {
            EXPECT_EQ(*a.target, *b.target) << i << "\n" << scene_diff_json(*a.target, *b.target);
        }
        EXPECT_EQ(a.free, b.free) << i;
        EXPECT_EQ(a.pass, b.pass) << i;
        EXPECT_EQ(a.hints, b.hints) << i;
    }
    EXPECT_EQ(back, ses);
    // A bad field is one error naming it and its line.
    std::string bad = text;
    bad.replace(bad.find("\"selected\": 2"), 13, "\"selected\": -4");
    try {
        session_from_json(bad, "session.json");
        ADD_FAILURE();
    } catch (const StateError& e) {
        EXPECT_TRUE(says(e.what(), "field authoring.selected: -4 is not a step")) << e.what();
    }
}
