// lesson_commands.h: the command line's lesson commands, for lecturers: `gltutor lesson list`,
// `gltutor lesson show LESSON`, `gltutor grade --lesson LESSON ANSWERS.json...`, the
// `--lesson LESSON --step N [--target]` options of `render`, and `--lesson LESSON [--step N]` of
// the window. app/cli.cpp declares the other subcommands and calls these.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/state/scene.h"

namespace gt {

struct LessonCommands {
    CLI::App* lesson = nullptr;  // `lesson` with its subcommands `list` and `show`
    CLI::App* list = nullptr;
    CLI::App* show = nullptr;
    CLI::App* grade = nullptr;
    std::string show_name, show_format = "text";
    std::string grade_lesson, grade_format = "text", grade_size = "256x256";
    std::string grade_report;  // --report FILE.html: the class report too (app/grade_report.h)
    std::vector<std::string> grade_files;
    int grade_jobs = 0;  // 0: every core
    // The wall-clock limit for grading one file's answers that hold the student's own shader,
    // in a process of its own (hidden --shader-seconds: the tests shorten it), and whether this
    // process is that one (hidden --isolated-worker; core/lessons/grade.h).
    double grade_shader_seconds = 10;
    bool grade_isolated_worker = false;

    // render --lesson LESSON --step N [--target]
    std::string render_lesson;
    int render_step = 0;
    bool render_target = false;
    CLI::Option* render_lesson_option = nullptr;

    // the window: --lesson LESSON [--step N]
    std::string window_lesson;
    int window_step = 1;
    CLI::Option* window_step_option = nullptr;
};

void add_lesson_commands(CLI::App& app, LessonCommands& lc);
void add_render_lesson_options(CLI::App& render, LessonCommands& lc);
void add_window_lesson_options(CLI::App& app, LessonCommands& lc);

// What run_lesson_commands returns when the command needs OSMesa: the caller runs
// gltutor-headless with the same arguments.
constexpr int kRunInHeadless = -1;

// Runs `lesson ...` or `grade` when one was given: the exit status (or kRunInHeadless); nullopt
// when neither was. Throws std::runtime_error for bad input (exit status 2).
std::optional<int> run_lesson_commands(const LessonCommands& lc);

// The scene `render --lesson` draws (the step's start, or its target); nullopt without --lesson.
// Throws for a lesson that does not read, a step out of range, or --target on a step that is not
// an exercise.
std::optional<Scene> lesson_render_scene(const LessonCommands& lc);

// Checks the window's --lesson and --step (the lesson reads, the step is in it); throws.
void check_window_lesson(const LessonCommands& lc);

}  // namespace gt
