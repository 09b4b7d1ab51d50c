// grade.h: grading a class: every answers file of a lesson re-rendered headless, each exercise
// scored against its target (core/lessons/score.h) on as many threads as asked, each with its own
// OSMesa context. Only an answer's free parameters are taken over the step's start, and no score
// is ever read from a file. Needs OSMesa: gltutor-headless and the tests only.
//
// A student's shader is code, which may hang or crash the driver and the process with it. So an
// answer that draws a shader of the student's (its graded scene, the answer's free parameters
// over the step's start, has an active shader and is not the start itself, which the lesson
// draws) can be graded outside this process: GradeRequest::isolate, which `gltutor-headless
// grade` sets to a child process (app/lesson_commands.cpp: a worker that grades file after file,
// one at a time, in IsolatedGrader below) under a memory limit and a wall-clock limit per file,
// counted from where the student's part begins. A hang or a crash there is that file's one error
// row; the other files are graded as ever. A shader in a locked step is not the student's:
// apply_free drops it.
//
// Fault injection, for the tests of that isolation (tests/test_grade_shader.cpp): only in a
// process that grades isolated files (IsolatedGrader, below) and only while the environment
// variable GLTUTOR_TEST_SHADER_FAULTS is 1, a graded shader whose fragment source contains the
// comment `// gltutor-test-fault: crash` calls abort() where it would be drawn, and one with
// `// gltutor-test-fault: hang` sleeps there for ever: a crash and a hang of the driver without
// a driver bug. Anywhere else the comment is a comment.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/lessons/lesson.h"
#include "core/lessons/score.h"

namespace gt {

struct StepGrade {
    int step = 0;          // 1-based
    std::string title;
    bool answered = false; // the file has a state for this step (else its start is graded)
    double mean = 0;       // in /255 over the model
    float pass = 0;
    bool passed = false;
    std::optional<Term> term;  // the term that differs most (none when the pictures match)
    std::string advice;        // "the highlight is too wide: the specular term differs most"
};

struct FileGrade {
    std::string file;
    std::string student;  // the answers file's "student" (empty: none, or the file did not read)
    std::string error;  // set: the file did not read (one line); steps is empty
    std::vector<StepGrade> steps;  // one per exercise, in lesson order
    // With GradeRequest::keep_scenes: what was graded for each exercise (its free parameters
    // over the step's start), in lesson order; empty for an error row. For the report's pictures.
    std::vector<Scene> graded;
    int passed = 0;
    int exercises = 0;
};

// What grading some steps of one file elsewhere gave: those steps' grades, or one line saying
// why there are none ("timeout: the shader ran past 10 s"), which makes the file an error row.
struct IsolatedGrade {
    std::vector<StepGrade> steps;
    std::string error;
};

struct GradeRequest {
    std::vector<std::string> files;
    int width = kScoreSize, height = kScoreSize;
    int threads = 2;
    // Called after each file is graded (from any thread, one call at a time): files done, total.
    std::function<void(int done, int total)> progress;
    // When set, the steps (1-based) of a file whose answers draw the student's own shader are
    // graded by this instead of in this process, called from a grading thread (at most
    // `threads` at once); the file's other steps are graded here.
    std::function<IsolatedGrade(const std::string& file, const std::vector<int>& steps)> isolate;
    // Keep each file's graded scenes in FileGrade::graded (the class report draws some of them).
    bool keep_scenes = false;
};

// Grades every file; an unreadable one is an error row, the others are still graded. Throws
// only when no OSMesa context can be made (std::runtime_error).
std::vector<FileGrade> grade_answers(const Lesson& lesson, const GradeRequest& rq);

// Whether the graded scene of this step draws a shader of the student's: an active shader, and
// not the step's own start (which the lesson's author wrote and grading draws in any case).
bool draws_students_shader(const LessonStep& step, const Scene& graded);

// The other side of GradeRequest::isolate: the process that grades those steps, file after file
// (one at a time), in one GL context of its own, keeping the pictures of the lesson's targets
// and starts between files. The fault-injection hook above lives here and nowhere else.
class IsolatedGrader {
public:
    IsolatedGrader(const Lesson& lesson, int width, int height);  // throws without OSMesa
    ~IsolatedGrader();
    IsolatedGrader(const IsolatedGrader&) = delete;
    IsolatedGrader& operator=(const IsolatedGrader&) = delete;
    // Those steps of the file (exercises only; others are left out); an unreadable file: error.
    // `student_begins` is called once the lesson's own pictures are drawn and the answers read,
    // before anything of the student's is drawn (where a wall-clock limit for it starts).
    FileGrade grade(const std::string& file, const std::vector<int>& steps,
                    const std::function<void()>& student_begins = {});

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The report an isolated process prints for its one file, every number exact (JSON), and its
// reading back; a report that does not read throws std::runtime_error (one line).
std::string isolated_report(const FileGrade& g);
FileGrade read_isolated_report(const std::string& text);

}  // namespace gt
