// test_grade_shader.cpp: `gltutor grade` of answers that hold the student's own shader, through
// the real executables. Each such file's shader steps are graded in a process of its own under a
// wall-clock limit: a class of 30 answers files for lecture11, one with a shader that crashes
// the grading process and one whose shader hangs it (the fault-injection hook of
// core/lessons/grade.h, GLTUTOR_TEST_SHADER_FAULTS=1), is graded in full with exactly those two
// error rows. A real `for (;;) {}` is bounded (core/shader/glsl_source.h): graded, not an error.
#include <gtest/gtest.h>

#include <chrono>

#include <nlohmann/json.hpp>

#include "core/lessons/answers.h"
#include "core/lessons/lesson.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

constexpr int kShaderStep = 21;  // lecture11's "Write the highlight": free shader.fragment

// Where the answers of this test go.
std::string class_dir() {
    static const std::string d = [] {
        const std::string dir = temp_dir() + "/grade-shader";
        std::filesystem::create_directories(dir);
        return dir;
    }();
    return d;
}

// An answers file answering step 21 with this fragment shader (and, when given, step 3 with a
// state of its own).
std::string write_answers(const std::string& name, const Lesson& l, const std::string& fragment,
                          const Scene* step3 = nullptr) {
    Answers a;
    a.lesson = l.title;
    Scene s = l.steps[kShaderStep - 1].state;
    s.shader.fragment = fragment;
    a.states[kShaderStep] = s;
    if (step3) a.states[3] = *step3;
    const std::string path = class_dir() + "/" + name;
    save_answers(path, a);
    return path;
}

// The target's fragment shader with `line` put at the start of main's body.
std::string with_line_in_main(const std::string& fragment, const std::string& line) {
    const std::string at = "void main()\n{\n";
    const size_t p = fragment.find(at);
    EXPECT_NE(p, std::string::npos) << fragment;
    std::string f = fragment;
    f.insert(p + at.size(), line + "\n");
    return f;
}

}  // namespace

TEST(GradeShader, AClassWithACrashAndAHangIsGradedInFullWithTwoErrorRows) {
    const Lesson l = load_lesson("lecture11");
    const std::string answer = l.steps[kShaderStep - 1].target->shader.fragment;  // the model answer
    std::vector<std::string> files;
    std::string crash, hang, loop, locked;
    for (int i = 0; i < 30; ++i) {
        const std::string name = "student" + std::to_string(i) + ".json";
        if (i == 7) {
            files.push_back(crash = write_answers(name, l, answer + "// gltutor-test-fault: crash\n"));
        } else if (i == 13) {
            files.push_back(hang = write_answers(name, l, answer + "// gltutor-test-fault: hang\n"));
        } else if (i == 21) {
            files.push_back(loop = write_answers(name, l, with_line_in_main(answer, "    for (;;) {}")));
        } else if (i == 25) {
            // A shader in a step that locks it is not the student's to draw: apply_free drops it
            // (step 3 frees only shade_model), so even the crash fault is never drawn.
            Scene s3 = l.steps[2].state;
            s3.shade_model = ShadeModel::Smooth;
            s3.shader = l.steps[kShaderStep - 1].state.shader;
            s3.shader.fragment += "// gltutor-test-fault: crash\n";
            files.push_back(locked = write_answers(name, l, answer, &s3));
        } else {
            files.push_back(write_answers(name, l, answer));
        }
    }
    std::string cmd = "GLTUTOR_TEST_SHADER_FAULTS=1 " + gltutor() +
                      " grade --lesson lecture11 --format json --jobs 2 --shader-seconds 2";
    for (const auto& f : files) cmd += " " + f;
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult r = run(cmd);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto j = nlohmann::json::parse(r.out);
    const auto& res = j["results"];
    ASSERT_EQ(res.size(), 30u);
    int errors = 0;
    for (size_t i = 0; i < res.size(); ++i) {
        const auto& row = res[i];
        SCOPED_TRACE(row.dump().substr(0, 400));
        EXPECT_EQ(row["file"], files[i]);  // in the order given
        if (row.contains("error")) {
            ++errors;
            EXPECT_EQ(row["steps"].size(), 0u);
            EXPECT_EQ(row["passed"], 0);
            if (files[i] == crash)
                EXPECT_EQ(row["error"], "crashed (signal 6) while drawing the student's shader");
            else if (files[i] == hang)
                EXPECT_EQ(row["error"], "timeout: the shader ran past 2 s");
            else
                ADD_FAILURE() << "an error row for " << files[i];
            continue;
        }
        // Graded in full: every exercise, step 21 answered and drawn by the student's shader.
        ASSERT_EQ(row["steps"].size(), static_cast<size_t>(l.exercises()));
        EXPECT_EQ(row["exercises"], l.exercises());
        bool seen = false;
        for (const auto& s : row["steps"]) {
            if (s["step"] != kShaderStep) continue;
            seen = true;
            EXPECT_TRUE(s["answered"].get<bool>());
            if (files[i] == loop) {
                // Bounded: every pixel's loop is cut and painted magenta, which is far from the
                // target, and reported as a mean like any other.
                EXPECT_FALSE(s["passed"].get<bool>());
                EXPECT_GT(s["mean"].get<double>(), 50);
                EXPECT_TRUE(s["term"].is_string());
            } else {
                EXPECT_TRUE(s["passed"].get<bool>());
                EXPECT_EQ(s["mean"], 0);
            }
        }
        EXPECT_TRUE(seen);
        EXPECT_EQ(row["passed"], files[i] == loop ? 0 : files[i] == locked ? 2 : 1);
    }
    EXPECT_EQ(errors, 2);
    std::cout << "[ grade shader ] 30 answers files, each one's shader step in a process of its own (a 2 s limit): "
              << seconds << " s\n";
    RecordProperty("seconds", std::to_string(seconds));

    // The text form shows such an error row as it shows an unreadable file's (the same row for a
    // timeout: not waited for twice).
    const RunResult t = run("GLTUTOR_TEST_SHADER_FAULTS=1 " + gltutor() + " grade --lesson lecture11 " + files[0] + " " +
                            crash + " " + class_dir() + "/no-such.json");
    ASSERT_EQ(t.status, 0) << t.err;
    EXPECT_NE(t.out.find(files[0] + ": 1 of 17 exercises passed\n"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find(crash + ": error: crashed (signal 6) while drawing the student's shader\n"), std::string::npos)
        << t.out;
    EXPECT_NE(t.out.find(class_dir() + "/no-such.json: error: "), std::string::npos) << t.out;
}

// Without GLTUTOR_TEST_SHADER_FAULTS the comments are comments: the same files grade normally,
// and so does a shader-less file, in this process.
TEST(GradeShader, TheFaultCommentsAreInertWithoutTheTestVariable) {
    const Lesson l = load_lesson("lecture11");
    const std::string answer = l.steps[kShaderStep - 1].target->shader.fragment;
    const std::string crash = write_answers("inert-crash.json", l, answer + "// gltutor-test-fault: crash\n");
    const std::string hang = write_answers("inert-hang.json", l, answer + "// gltutor-test-fault: hang\n");
    const RunResult r = run("env -u GLTUTOR_TEST_SHADER_FAULTS " + gltutor() + " grade --lesson lecture11 --format json " +
                            crash + " " + hang);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["results"].size(), 2u);
    for (const auto& row : j["results"]) {
        EXPECT_FALSE(row.contains("error")) << row.dump();
        EXPECT_EQ(row["passed"], 1);
    }
}

// The hidden options (the child's, the tests' limit) stay out of --help.
TEST(GradeShader, TheChildsOptionsAreHidden) {
    const RunResult h = run(gltutor() + " grade --help");
    ASSERT_EQ(h.status, 0) << h.err;
    EXPECT_EQ(h.out.find("--isolated-steps"), std::string::npos) << h.out;
    EXPECT_EQ(h.out.find("--shader-seconds"), std::string::npos) << h.out;
}
