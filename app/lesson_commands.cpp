// lesson_commands.cpp: `gltutor lesson list|show`, `gltutor grade`, and the --lesson options of
// `render` and of the window. Bad input throws (app/cli.cpp prints it, exit status 2).
//
// grade runs a student's shader in a process of its own: each file whose answers draw one has
// those steps graded by a child gltutor-headless (a grading worker, below), one file at a time,
// under a wall-clock limit per file (SIGKILL after it) and a memory limit (limit_student_code).
// A worker that hangs or crashes is that file's error row; the other files are graded.
#include "app/lesson_commands.h"

#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cstring>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "core/lessons/lesson.h"
#ifdef GLTUTOR_HEADLESS
#include "app/grade_report.h"
#include "app/shader_commands.h"
#include "core/lessons/grade.h"
#include "core/lessons/grade_csv.h"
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
    lc.grade->add_option("--format", lc.grade_format, "text, json or csv (a row per file, a column per exercise)")
        ->capture_default_str();
    lc.grade->add_option("--report", lc.grade_report,
                         "Also write the class report: one self-contained HTML page (pass rates, pictures, a row per student)")
        ->type_name("FILE.html");
    lc.grade->add_option("--size", lc.grade_size, "The WIDTHxHEIGHT each picture is rendered at")->capture_default_str();
    lc.grade->add_option("--jobs", lc.grade_jobs, "Threads, each with its own OSMesa context (default: every core)")
        ->check(CLI::Range(1, 64));
    // Hidden: the limit of a child that grades a student's shader (the tests shorten it), and
    // what makes gltutor-headless that child.
    lc.grade->add_option("--shader-seconds", lc.grade_shader_seconds)->check(CLI::Range(0.1, 3600.0))->group("");
    lc.grade->add_flag("--isolated-worker", lc.grade_isolated_worker)->group("");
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
//
// A grading worker is a child gltutor-headless (`grade --isolated-worker --lesson L -- -`,
// hidden) that grades one file's shader steps at a time: the parent sends {"file", "steps"} as
// a line on a socket, the child answers that file's report (core/lessons/grade.h) as one line.
// Each request has the whole wall-clock limit; a worker that passes it is killed (SIGKILL), one
// that dies has crashed, and either is that file's one error, the next file getting a fresh
// worker. A worker serves file after file (IsolatedGrader: one GL context, the lesson's
// pictures drawn once), so that a class does not pay a process start (OSMesa, LLVM) and the
// targets' pictures per student; one file at a time, so that a failure is that file's.

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", s);
    return buf;
}

// Far above the report of a file of 500 steps.
constexpr size_t kMaxReport = 16u << 20;

class GradingWorker {
public:
    explicit GradingWorker(const LessonCommands& lc) : lc_(lc) {}
    GradingWorker(const GradingWorker&) = delete;
    GradingWorker& operator=(const GradingWorker&) = delete;
    ~GradingWorker() { stop(false); }

    IsolatedGrade grade(const std::string& file, const std::vector<int>& steps) {
        IsolatedGrade g;
        if (pid_ < 0) start();  // throws: the file's error
        const std::string request = json{{"file", file}, {"steps", steps}}.dump() + "\n";
        // MSG_NOSIGNAL: a worker that died is a crash to report, not a SIGPIPE for this process.
        for (size_t sent = 0; sent < request.size();) {
            const ssize_t n = ::send(sock_, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;  // it is gone: reading says how
            sent += static_cast<size_t>(n);
        }
        err_.clear();
        // First what is not the student's: the process's start, the answers file, the lesson's
        // own pictures (a generous deadline, so that a loaded machine is no timeout); then the
        // student's shader, under the limit. An unreadable file is reported at once.
        std::string line;
        Read got = read_line(kSetupSeconds, line);
        const bool students = got == Read::Line && line == kDrawnLine;
        if (students) got = read_line(lc_.grade_shader_seconds, line);
        const std::string timeout = "timeout: the shader ran past " + seconds_text(lc_.grade_shader_seconds) + " s";
        if (got == Read::Timeout || got == Read::TooMuch) {
            stop(true);
            g.error = got == Read::TooMuch ? "the grading process wrote more than " + std::to_string(kMaxReport >> 20) + " MB"
                      : students          ? timeout
                                          : "timeout: the grading process did not get to the student's shader in " +
                                       seconds_text(kSetupSeconds) + " s";
            return g;
        }
        if (got == Read::Closed) {
            const int st = stop(false);
            if (WIFSIGNALED(st)) {
                g.error = "crashed (signal " + std::to_string(WTERMSIG(st)) + ") while drawing the student's shader";
            } else {
                // Its own error line (gltutor: error: ...) without the prefix; its alarm is a timeout.
                std::string last = err_;
                while (!last.empty() && (last.back() == '\n' || last.back() == '\r')) last.pop_back();
                if (const size_t nl = last.rfind('\n'); nl != std::string::npos) last = last.substr(nl + 1);
                if (last.rfind("gltutor: error: ", 0) == 0) last = last.substr(16);
                if (last.find("timeout") != std::string::npos)
                    g.error = timeout;
                else if (!last.empty())
                    g.error = "the grading process failed: " + last;
                else
                    g.error = "the grading process ended (status " + std::to_string(WIFEXITED(st) ? WEXITSTATUS(st) : -1) +
                              ") before it reported";
            }
            return g;
        }
        FileGrade fg = read_isolated_report(line);  // throws: that file's error
        if (fg.file != file) {
            stop(true);
            throw std::runtime_error("the grading process reported " + fg.file + ", not " + file);
        }
        if (!fg.error.empty())
            g.error = fg.error;
        else
            g.steps = std::move(fg.steps);
        return g;
    }

    // What the worker prints once the lesson's pictures are drawn, before the student's scene.
    static constexpr const char* kDrawnLine = "{\"drawn\":true}";
    static constexpr double kSetupSeconds = 120;

private:
    enum class Read { Line, Timeout, Closed, TooMuch };

    // The next line the worker prints (without its '\n'), its messages drained meanwhile so
    // that it never blocks on them. `line` is left as it was unless one came.
    Read read_line(double seconds, std::string& line) {
        using clock = std::chrono::steady_clock;
        const auto deadline =
            clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(seconds));
        char buf[1 << 16];
        for (;;) {
            if (const size_t nl = pending_.find('\n'); nl != std::string::npos) {
                line = pending_.substr(0, nl);
                pending_.erase(0, nl + 1);
                return Read::Line;
            }
            if (pending_.size() > kMaxReport) return Read::TooMuch;
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
            if (left <= 0) return Read::Timeout;
            pollfd fds[2] = {{sock_, POLLIN, 0}, {err_fd_, POLLIN, 0}};
            const int n = ::poll(fds, 2, static_cast<int>(std::min<long long>(left, 1000)));
            if (n < 0 && errno != EINTR) return Read::Closed;
            if (n <= 0) continue;
            if (fds[1].revents && err_fd_ >= 0) {
                const ssize_t got = ::read(err_fd_, buf, sizeof buf);
                if (got > 0) {
                    err_.append(buf, static_cast<size_t>(got));
                    if (err_.size() > 8192) err_.erase(0, err_.size() - 4096);
                } else if (got == 0) {
                    ::close(err_fd_);
                    err_fd_ = -1;  // poll passes it over
                }
            }
            if (fds[0].revents) {
                const ssize_t got = ::recv(sock_, buf, sizeof buf, 0);
                if (got > 0)
                    pending_.append(buf, static_cast<size_t>(got));
                else if (got == 0 || (errno != EINTR && errno != EAGAIN))
                    return Read::Closed;  // it died (or closed its end): how, waitpid says
            }
        }
    }

    void start() {
        // SOCK_CLOEXEC, O_CLOEXEC: a worker started meanwhile by another grading thread must not
        // hold this one's ends open. dup2 clears the flag on the child's 0, 1 and 2.
        int sv[2], ep[2];
        if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
            throw std::runtime_error(std::string("cannot make a socket for the grading process: ") + std::strerror(errno));
        if (::pipe2(ep, O_CLOEXEC) != 0) {
            const int saved = errno;
            ::close(sv[0]);
            ::close(sv[1]);
            throw std::runtime_error(std::string("cannot make a pipe for the grading process: ") + std::strerror(saved));
        }
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_adddup2(&fa, sv[1], STDIN_FILENO);
        posix_spawn_file_actions_adddup2(&fa, sv[1], STDOUT_FILENO);
        posix_spawn_file_actions_adddup2(&fa, ep[1], STDERR_FILENO);
        std::vector<std::string> args = {"gltutor-headless", "grade", "--isolated-worker", "--lesson", lc_.grade_lesson,
                                         "--size", lc_.grade_size, "--shader-seconds",
                                         seconds_text(lc_.grade_shader_seconds), "--", "-"};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        // posix_spawn, not fork: safe in a process with many threads (OSMesa's among them).
        const int rc = ::posix_spawn(&pid_, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&fa);
        ::close(sv[1]);
        ::close(ep[1]);
        if (rc != 0) {
            ::close(sv[0]);
            ::close(ep[0]);
            pid_ = -1;
            throw std::runtime_error(std::string("cannot start the grading process: ") + std::strerror(rc));
        }
        sock_ = sv[0];
        err_fd_ = ep[0];
        pending_.clear();
    }

    // Ends the worker: killed, or told to finish (its input closes) and given a moment. Its
    // wait status (0 when none was running).
    int stop(bool kill) {
        if (pid_ < 0) return 0;
        if (kill) ::kill(pid_, SIGKILL);
        if (sock_ >= 0) ::close(sock_);
        sock_ = -1;
        int st = 0;
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        for (;;) {
            const pid_t w = ::waitpid(pid_, &st, WNOHANG);
            if (w == pid_ || (w < 0 && errno != EINTR)) break;
            if (std::chrono::steady_clock::now() >= until) {
                ::kill(pid_, SIGKILL);
                while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
                }
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        if (err_fd_ >= 0) ::close(err_fd_);
        err_fd_ = -1;
        pid_ = -1;
        return st;
    }

    const LessonCommands& lc_;
    pid_t pid_ = -1;
    int sock_ = -1, err_fd_ = -1;
    std::string pending_, err_;
};

// The workers of one grade: at most one per grading thread, each lent to one call at a time.
class GradingWorkers {
public:
    explicit GradingWorkers(const LessonCommands& lc) : lc_(lc) {}
    IsolatedGrade grade(const std::string& file, const std::vector<int>& steps) {
        std::unique_ptr<GradingWorker> w;
        {
            std::lock_guard<std::mutex> lk(m_);
            if (!idle_.empty()) {
                w = std::move(idle_.back());
                idle_.pop_back();
            }
        }
        if (!w) w = std::make_unique<GradingWorker>(lc_);
        IsolatedGrade g = w->grade(file, steps);  // a worker that failed starts afresh next time
        std::lock_guard<std::mutex> lk(m_);
        idle_.push_back(std::move(w));
        return g;
    }

private:
    const LessonCommands& lc_;
    std::mutex m_;
    std::vector<std::unique_ptr<GradingWorker>> idle_;
};

// The worker: requests on standard input, one report line each on standard output, until the
// input ends. The student's shader runs here, under a memory limit, an alarm per request (a
// backstop for the parent's wall-clock limit, should the parent be gone) and no core file of a
// crash in the lecturer's folder.
int grade_worker(const LessonCommands& lc, const Lesson& l, int width, int height) {
    const unsigned backstop = static_cast<unsigned>(std::ceil(lc.grade_shader_seconds)) + 5;
    limit_student_code(static_cast<int>(backstop), "grade");
    ::alarm(0);  // armed per request, not while it waits for one
    struct rlimit no_core {};
    ::setrlimit(RLIMIT_CORE, &no_core);
    IsolatedGrader grader(l, width, height);
    std::string line;
    while (std::getline(std::cin, line)) {
        const json req = json::parse(line);  // the parent's: a bad one ends the worker (exit 2)
        const FileGrade g = grader.grade(req.at("file").get<std::string>(), req.at("steps").get<std::vector<int>>(), [&] {
            write_output("-", std::string(GradingWorker::kDrawnLine) + "\n");  // the student's part begins
            ::alarm(backstop);
        });
        write_output("-", isolated_report(g));  // flushed: the parent waits for it
        ::alarm(0);
    }
    return 0;
}

int grade(const LessonCommands& lc) {
    if (lc.grade_format != "text" && lc.grade_format != "json" && lc.grade_format != "csv")
        throw std::runtime_error("--format " + lc.grade_format + ": legal: text, json, csv");
    if (!lc.grade_report.empty()) check_report_path(lc.grade_report);
    GradeRequest rq;
    parse_grade_size(lc.grade_size, rq.width, rq.height);
    const Lesson l = load_lesson(lc.grade_lesson);  // the one error that stops grading (exit 2)
    // Each picture scored is a few fresh buffers of 256 KB; glibc would map and unmap each one
    // (a page fault per 4 KB, a sixth of the run). Kept in the heap, they are reused.
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    if (lc.grade_isolated_worker) return grade_worker(lc, l, rq.width, rq.height);
    rq.files = lc.grade_files;
    rq.keep_scenes = !lc.grade_report.empty();
    rq.threads = lc.grade_jobs > 0 ? lc.grade_jobs
                                   : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
    GradingWorkers workers(lc);  // ended (and waited for) before grade returns
    rq.isolate = [&workers](const std::string& file, const std::vector<int>& steps) { return workers.grade(file, steps); };
    const bool terminal = ::isatty(STDERR_FILENO) == 1;
    if (terminal)
        rq.progress = [](int done, int total) {
            std::fprintf(stderr, "\rgltutor: graded %d of %d answers files", done, total);
            std::fflush(stderr);
        };
    const auto grades = grade_answers(l, rq);
    if (terminal) std::fprintf(stderr, "\r\033[K");
    write_output("-", lc.grade_format == "json" ? grade_json(l, grades)
                      : lc.grade_format == "csv" ? grade_csv(l, grades)
                                                 : grade_text(grades));
    if (!lc.grade_report.empty()) write_grade_report(lc.grade_report, l, grades, lc.grade_size);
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
