// lesson_commands.cpp: `gltutor lesson list|show`, `gltutor grade`, and the --lesson options of
// `render` and of the window. Bad input throws (app/cli.cpp prints it, exit status 2).
#include "app/lesson_commands.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "core/lessons/lesson.h"
#ifdef GLTUTOR_HEADLESS
#include "core/lessons/grade.h"
#endif

namespace gt {

using json = nlohmann::json;

void add_lesson_commands(CLI::App& app, LessonCommands& lc) {
    lc.lesson = app.add_subcommand("lesson", "The lessons: `lesson list`, `lesson show LESSON`");
    lc.lesson->require_subcommand(1, 1);
    lc.list = lc.lesson->add_subcommand("list", "List the built-in lessons, one per line: name, steps, title");
    lc.show = lc.lesson->add_subcommand("show", "Show a lesson's steps: which are exercises, their free parameters");
    lc.show->add_option("LESSON", lc.show_name, "A built-in lesson's name (lesson list) or a lesson file")->required();
    lc.show->add_option("--format", lc.show_format,
                        "text, json (the steps as JSON) or source (the lesson file itself: a template to edit)")
        ->capture_default_str();

    lc.grade = app.add_subcommand("grade", "Grade answers files of a lesson: each exercise re-rendered headless "
                                           "and compared with its target");
    lc.grade->add_option("--lesson", lc.grade_lesson, "A built-in lesson's name or a lesson file")
        ->type_name("LESSON")
        ->required();
    lc.grade->add_option("ANSWERS", lc.grade_files, "Answers files (Save answers in the lesson panel)")
        ->type_name("FILE.json")
        ->required();
    lc.grade->add_option("--format", lc.grade_format, "text or json")->capture_default_str();
    lc.grade->add_option("--size", lc.grade_size, "The WIDTHxHEIGHT each picture is rendered at")->capture_default_str();
    lc.grade->add_option("--jobs", lc.grade_jobs, "Threads, each with its own OSMesa context (default: every core)")
        ->check(CLI::Range(1, 64));
}

void add_render_lesson_options(CLI::App& render, LessonCommands& lc) {
    lc.render_lesson_option =
        render.add_option("--lesson", lc.render_lesson, "Render a lesson's step (a built-in's name or a file)")
            ->type_name("LESSON");
    render.add_option("--step", lc.render_step, "With --lesson: the step, from 1")->type_name("N");
    render.add_flag("--target", lc.render_target, "With --lesson: the exercise's target instead of its start");
}

void add_window_lesson_options(CLI::App& app, LessonCommands& lc) {
    app.add_option("--lesson", lc.window_lesson, "Open the lesson panel on a lesson (a built-in's name or a file)")
        ->type_name("LESSON");
    lc.window_step_option = app.add_option("--step", lc.window_step, "With --lesson: the step to open, from 1")
                                ->type_name("N");
}

namespace {

int step_in(const Lesson& l, int step, const std::string& option) {
    const int n = static_cast<int>(l.steps.size());
    if (step < 1 || step > n)
        throw std::runtime_error(option + " " + std::to_string(step) + ": " + l.source + " has no such step; legal: 1.." +
                                 std::to_string(n));
    return step;
}

std::string free_list(const LessonStep& st) {
    std::string out;
    for (const auto& f : st.free) out += (out.empty() ? "" : ", ") + f.path;
    return out;
}

double rounded(double v) { return std::round(v * 1000) / 1000; }

int show_lesson(const LessonCommands& lc) {
    const Lesson l = load_lesson(lc.show_name);
    if (lc.show_format == "source") {
        if (auto text = builtin_lesson_text(lc.show_name))
            write_output("-", *text + "\n");
        else
            write_output("-", read_text_file(lc.show_name));
        return 0;
    }
    if (lc.show_format == "json") {
        json steps = json::array();
        for (size_t i = 0; i < l.steps.size(); ++i) {
            const LessonStep& st = l.steps[i];
            json s = {{"step", i + 1}, {"title", st.title}, {"exercise", st.is_exercise()}, {"hints", st.hints.size()}};
            json fr = json::array();
            for (const auto& f : st.free) fr.push_back(f.path);
            s["free"] = fr;
            if (st.is_exercise()) s["pass"] = rounded(st.pass);
            steps.push_back(s);
        }
        write_output("-", json{{"title", l.title}, {"steps", steps}, {"exercises", l.exercises()}}.dump(2) + "\n");
        return 0;
    }
    if (lc.show_format != "text") throw std::runtime_error("--format " + lc.show_format + ": legal: text, json, source");
    std::string out = l.title + " (" + lc.show_name + "): " + std::to_string(l.steps.size()) + " steps, " +
                      std::to_string(l.exercises()) + " exercises\n";
    for (size_t i = 0; i < l.steps.size(); ++i) {
        const LessonStep& st = l.steps[i];
        char head[64];
        std::snprintf(head, sizeof head, "%3zu  %-10s", i + 1, st.is_exercise() ? "exercise" : "");
        out += head + st.title + "\n";
        if (st.is_exercise()) {
            char pass[32];
            std::snprintf(pass, sizeof pass, "%.1f", static_cast<double>(st.pass));
            out += "                 free: " + free_list(st) + "; pass: mean difference <= " + pass + "/255\n";
        } else if (!st.free.empty()) {
            out += "                 free: " + free_list(st) + "\n";
        }
    }
    write_output("-", out);
    return 0;
}

#ifdef GLTUTOR_HEADLESS
void parse_grade_size(const std::string& s, int& w, int& h) {
    int a = 0, b = 0;
    char x = 0, extra = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X') || a < 16 || b < 16 ||
        a > 2048 || b > 2048)
        throw std::runtime_error("--size " + s + ": expected WIDTHxHEIGHT, each side 16..2048 pixels");
    w = a;
    h = b;
}

std::string grade_text(const Lesson& l, const std::vector<FileGrade>& grades) {
    std::string out;
    for (const auto& fg : grades) {
        if (!fg.error.empty()) {
            out += fg.file + ": error: " + fg.error + "\n";
            continue;
        }
        out += fg.file + ": " + std::to_string(fg.passed) + " of " + std::to_string(fg.exercises) +
               " exercises passed\n";
        for (const auto& s : fg.steps) {
            char line[160];
            std::snprintf(line, sizeof line, "  step %2d  %-44.44s %7.2f  %-6s", s.step, s.title.c_str(), s.mean,
                          s.passed ? "passed" : "failed");
            out += line;
            if (!s.answered) out += "  (not answered)";
            if (!s.passed && !s.advice.empty()) out += "  " + s.advice;
            out += "\n";
        }
    }
    (void)l;
    return out;
}

std::string grade_json(const Lesson& l, const std::vector<FileGrade>& grades) {
    json results = json::array();
    for (const auto& fg : grades) {
        json r = {{"file", fg.file}, {"passed", fg.passed}, {"exercises", fg.exercises}};
        json steps = json::array();
        for (const auto& s : fg.steps)
            steps.push_back({{"step", s.step}, {"title", s.title}, {"answered", s.answered}, {"mean", rounded(s.mean)},
                             {"pass", rounded(s.pass)}, {"passed", s.passed},
                             {"term", s.term ? json(term_name(*s.term)) : json(nullptr)}, {"advice", s.advice}});
        r["steps"] = steps;
        if (!fg.error.empty()) r["error"] = fg.error;
        results.push_back(r);
    }
    return json{{"lesson", l.title}, {"results", results}}.dump(2) + "\n";
}

int grade(const LessonCommands& lc) {
    if (lc.grade_format != "text" && lc.grade_format != "json")
        throw std::runtime_error("--format " + lc.grade_format + ": legal: text, json");
    GradeRequest rq;
    parse_grade_size(lc.grade_size, rq.width, rq.height);
    const Lesson l = load_lesson(lc.grade_lesson);  // the one error that stops grading (exit 2)
    // Each picture scored is a few fresh buffers of 256 KB; glibc would map and unmap each one
    // (a page fault per 4 KB, a sixth of the run). Kept in the heap, they are reused.
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    rq.files = lc.grade_files;
    rq.threads = lc.grade_jobs > 0 ? lc.grade_jobs
                                   : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
    const bool terminal = ::isatty(STDERR_FILENO) == 1;
    if (terminal)
        rq.progress = [](int done, int total) {
            std::fprintf(stderr, "\rgltutor: graded %d of %d answers files", done, total);
            std::fflush(stderr);
        };
    const auto grades = grade_answers(l, rq);
    if (terminal) std::fprintf(stderr, "\r\033[K");
    write_output("-", lc.grade_format == "json" ? grade_json(l, grades) : grade_text(l, grades));
    return 0;
}
#endif

}  // namespace

std::optional<int> run_lesson_commands(const LessonCommands& lc) {
    if (lc.list && *lc.list) {
        std::string out;
        for (const auto& name : builtin_lesson_names()) {
            const Lesson l = load_lesson(name);
            out += name + "\t" + std::to_string(l.steps.size()) + " steps, " + std::to_string(l.exercises()) +
                   " exercises\t" + l.title + "\n";
        }
        write_output("-", out);
        return 0;
    }
    if (lc.show && *lc.show) return show_lesson(lc);
    if (lc.grade && *lc.grade) {
#ifdef GLTUTOR_HEADLESS
        return grade(lc);
#else
        return kRunInHeadless;
#endif
    }
    return std::nullopt;
}

std::optional<Scene> lesson_render_scene(const LessonCommands& lc) {
    if (lc.render_lesson.empty()) {
        if (lc.render_step || lc.render_target) throw std::runtime_error("--step and --target go with --lesson LESSON");
        return std::nullopt;
    }
    const Lesson l = load_lesson(lc.render_lesson);
    if (!lc.render_step) throw std::runtime_error("--lesson " + lc.render_lesson + ": which step? legal: --step 1.." +
                                                  std::to_string(l.steps.size()));
    const LessonStep& st = l.steps[static_cast<size_t>(step_in(l, lc.render_step, "--step")) - 1];
    if (!lc.render_target) return st.state;
    if (!st.target)
        throw std::runtime_error("--target: step " + std::to_string(lc.render_step) + " of " + l.source +
                                 " is not an exercise (it has no target)");
    return *st.target;
}

void check_window_lesson(const LessonCommands& lc) {
    if (lc.window_lesson.empty()) {
        if (lc.window_step_option && lc.window_step_option->count())
            throw std::runtime_error("--step goes with --lesson LESSON");
        return;
    }
    step_in(load_lesson(lc.window_lesson), lc.window_step, "--step");
}

}  // namespace gt
