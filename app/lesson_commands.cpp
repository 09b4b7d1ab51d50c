// lesson_commands.cpp: `gltutor lesson list|show`, `gltutor grade`, and the --lesson options of
// `render` and of the window. Bad input throws (app/cli.cpp prints it, exit status 2).
//
// grade runs a student's shader in a process of its own: each file whose answers draw one has
// those steps graded by a child gltutor-headless (`grade --isolated-steps S -- FILE`, hidden),
// which prints their grades as JSON on a pipe, under a wall-clock limit (SIGKILL after it) and
// a memory limit (limit_student_code). A child that hangs or crashes is that file's error row.
#include "app/lesson_commands.h"

#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cstring>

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
#include "app/shader_commands.h"
#include "core/lessons/grade.h"
#endif

extern char** environ;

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
    // Hidden: the limit of a child that grades a student's shader (the tests shorten it), and
    // what makes gltutor-headless that child.
    lc.grade->add_option("--shader-seconds", lc.grade_shader_seconds)->check(CLI::Range(0.1, 3600.0))->group("");
    lc.grade->add_option("--isolated-steps", lc.grade_isolated_steps)->delimiter(',')->group("");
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

std::string grade_text(const std::vector<FileGrade>& grades) {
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

// ---- a student's shader in a process of its own -------------------------------------------

// What a child process did.
struct ChildRun {
    std::string out, err;
    bool timed_out = false;
    bool too_much = false;  // wrote more than kMaxChildOutput: killed
    int status = -1;        // its exit status, when it exited
    int signal = 0;         // the signal that ended it, when one did
};

// Far above a report of 500 steps.
constexpr size_t kMaxChildOutput = 16u << 20;

// Runs this very executable with `args` (args[0] is its name), its standard output and error
// read through pipes, and kills it (SIGKILL) once `seconds` of wall-clock time have passed.
ChildRun run_self(const std::vector<std::string>& args, double seconds) {
    // O_CLOEXEC: a child started meanwhile by another grading thread must not hold these pipes
    // open (its parent would wait for its end as for this one's). dup2 clears it on 1 and 2.
    int out_pipe[2], err_pipe[2];
    if (::pipe2(out_pipe, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
    if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
        const int saved = errno;
        ::close(out_pipe[0]);
        ::close(out_pipe[1]);
        throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(saved));
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&fa, out_pipe[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&fa, err_pipe[1], STDERR_FILENO);
    std::vector<std::string> held = args;
    std::vector<char*> argv;
    for (std::string& a : held) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    // posix_spawn, not fork: safe in a process with many threads (OSMesa's among them).
    const int rc = ::posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    ::close(out_pipe[1]);
    ::close(err_pipe[1]);
    if (rc != 0) {
        ::close(out_pipe[0]);
        ::close(err_pipe[0]);
        throw std::runtime_error(std::string("cannot start the grading process: ") + std::strerror(rc));
    }

    using clock = std::chrono::steady_clock;
    const auto deadline = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(seconds));
    auto ms_left = [&] {
        return std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
    };
    ChildRun r;
    pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
    std::string* into[2] = {&r.out, &r.err};
    int open = 2;
    char buf[1 << 16];
    while (open > 0 && !r.too_much) {
        const auto left = ms_left();
        if (left <= 0) {
            r.timed_out = true;
            break;
        }
        const int n = ::poll(fds, 2, static_cast<int>(std::min<long long>(left, 1000)));
        if (n < 0 && errno != EINTR) break;
        for (int k = 0; k < 2 && n > 0; ++k) {
            if (fds[k].fd < 0 || !fds[k].revents) continue;
            const ssize_t got = ::read(fds[k].fd, buf, sizeof buf);
            if (got > 0) {
                into[k]->append(buf, static_cast<size_t>(got));
                r.too_much |= into[k]->size() > kMaxChildOutput;
            } else if (got == 0 || (errno != EINTR && errno != EAGAIN)) {
                ::close(fds[k].fd);
                fds[k].fd = -1;  // poll passes it over
                --open;
            }
        }
    }
    for (pollfd& p : fds)
        if (p.fd >= 0) ::close(p.fd);
    // Its pipes are closed; it may still be running (or hang on its way out): the same deadline.
    int st = 0;
    bool reaped = false;
    while (!r.timed_out && !r.too_much) {
        const pid_t w = ::waitpid(pid, &st, WNOHANG);
        if (w == pid || (w < 0 && errno != EINTR)) {
            reaped = w == pid;
            break;
        }
        if (ms_left() <= 0) {
            r.timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!reaped) {
        if (r.timed_out || r.too_much) ::kill(pid, SIGKILL);
        while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
        }
    }
    if (WIFEXITED(st)) r.status = WEXITSTATUS(st);
    if (WIFSIGNALED(st)) r.signal = WTERMSIG(st);
    return r;
}

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", s);
    return buf;
}

// The steps of one file graded by a child gltutor-headless (grade --isolated-steps).
IsolatedGrade grade_in_child(const LessonCommands& lc, const std::string& file, const std::vector<int>& steps) {
    std::string list;
    for (int s : steps) list += (list.empty() ? "" : ",") + std::to_string(s);
    const ChildRun r = run_self({"gltutor-headless", "grade", "--lesson", lc.grade_lesson, "--size", lc.grade_size,
                                 "--format", "json", "--jobs", "1", "--shader-seconds",
                                 seconds_text(lc.grade_shader_seconds), "--isolated-steps", list, "--", file},
                                lc.grade_shader_seconds);
    IsolatedGrade g;
    const std::string timeout = "timeout: the shader ran past " + seconds_text(lc.grade_shader_seconds) + " s";
    if (r.timed_out) {
        g.error = timeout;
    } else if (r.too_much) {
        g.error = "the grading process wrote more than " + std::to_string(kMaxChildOutput >> 20) + " MB";
    } else if (r.signal) {
        g.error = "crashed (signal " + std::to_string(r.signal) + ") while drawing the student's shader";
    } else if (r.status != 0) {
        // Its own error line (gltutor: error: ...), without the prefix; its alarm is a timeout.
        std::string line = r.err;
        while (!line.empty() && (line.back() == '
' || line.back() == '')) line.pop_back();
        line = line.substr(line.rfind('
') == std::string::npos ? 0 : line.rfind('
') + 1);
        if (line.rfind("gltutor: error: ", 0) == 0) line = line.substr(16);
        if (line.find("timeout") != std::string::npos)
            g.error = timeout;
        else
            g.error = line.empty() ? "the grading process exited with status " + std::to_string(r.status)
                                   : "the grading process failed: " + line;
    } else {
        FileGrade fg = read_isolated_report(r.out);  // throws: that file's error
        if (!fg.error.empty())
            g.error = fg.error;
        else
            g.steps = std::move(fg.steps);
    }
    return g;
}

// The child: this process grades `steps` of one file and prints the report (grade.h).
int grade_isolated(const LessonCommands& lc, const Lesson& l, GradeRequest rq) {
    if (lc.grade_files.size() != 1)
        throw std::runtime_error("--isolated-steps grades one answers file; legal: exactly one FILE");
    // The student's shader runs here: a backstop for the parent's wall-clock limit (should the
    // parent be gone), a memory limit, and no core file of a crash in the lecturer's folder.
    limit_student_code(static_cast<int>(std::ceil(lc.grade_shader_seconds)) + 5, lc.grade_files[0]);
    struct rlimit no_core {};
    ::setrlimit(RLIMIT_CORE, &no_core);
    rq.files = lc.grade_files;
    rq.threads = 1;
    rq.only_steps = lc.grade_isolated_steps;
    rq.isolated = true;
    const auto grades = grade_answers(l, rq);
    write_output("-", isolated_report(grades.at(0)));
    return 0;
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
    if (!lc.grade_isolated_steps.empty()) return grade_isolated(lc, l, rq);
    rq.files = lc.grade_files;
    rq.threads = lc.grade_jobs > 0 ? lc.grade_jobs
                                   : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
    rq.isolate = [&lc](const std::string& file, const std::vector<int>& steps) { return grade_in_child(lc, file, steps); };
    const bool terminal = ::isatty(STDERR_FILENO) == 1;
    if (terminal)
        rq.progress = [](int done, int total) {
            std::fprintf(stderr, "\rgltutor: graded %d of %d answers files", done, total);
            std::fflush(stderr);
        };
    const auto grades = grade_answers(l, rq);
    if (terminal) std::fprintf(stderr, "\r\033[K");
    write_output("-", lc.grade_format == "json" ? grade_json(l, grades) : grade_text(grades));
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
