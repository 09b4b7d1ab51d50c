// grade_report.cpp: the pictures of the class report, and the page written (grade_report.h).
#include "app/grade_report.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/image/image.h"
#include "core/lessons/class_summary.h"
#include "core/lessons/report_html.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/state/state_json.h"

extern char** environ;

namespace gt {

namespace {

// Far above the time a 128x128 picture takes, even on a loaded machine; the child's own limit
// (10 s of the student's code) comes first.
constexpr double kChildSeconds = 60;

// The picture of a scene that draws the student's shader, by a child `render`: its PNG, or ""
// with `why`.
std::string child_render(const Scene& s, std::string& why) {
    const auto state = std::filesystem::temp_directory_path() / ("gltutor-report-" + std::to_string(::getpid()) + ".json");
    try {
        write_file_atomic(state.string(), scene_to_json(s));
    } catch (const std::exception& e) {
        why = e.what();
        return "";
    }
    int out[2];
    if (::pipe(out) != 0) {
        why = std::string("cannot draw it: ") + std::strerror(errno);
        std::filesystem::remove(state);
        return "";
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, out[0]);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    const std::string size = std::to_string(kReportPictureSize) + "x" + std::to_string(kReportPictureSize);
    std::vector<std::string> args = {"gltutor-headless", "render", "--state", state.string(), "--size", size, "--out", "-"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = ::posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    ::close(out[1]);
    std::string png;
    bool timed_out = false;
    if (rc == 0) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kChildSeconds);
        char buf[1 << 16];
        for (;;) {
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
            if (left <= 0) {
                timed_out = true;
                ::kill(pid, SIGKILL);
                break;
            }
            pollfd fd{out[0], POLLIN, 0};
            const int n = ::poll(&fd, 1, static_cast<int>(std::min<long long>(left, 1000)));
            if (n < 0 && errno != EINTR) break;
            if (n <= 0) continue;
            const ssize_t got = ::read(out[0], buf, sizeof buf);
            if (got < 0 && errno == EINTR) continue;
            if (got <= 0) break;
            png.append(buf, static_cast<size_t>(got));
        }
        int st = 0;
        while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
        }
        if (timed_out)
            why = "the student's shader did not draw in " + std::to_string(static_cast<int>(kChildSeconds)) + " s";
        else if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
            why = "the student's shader did not draw (it does not build, or it ran too long)";
    } else {
        why = std::string("cannot start the process that draws it: ") + std::strerror(rc);
    }
    ::close(out[0]);
    std::filesystem::remove(state);
    if (!why.empty()) return "";
    try {
        decode_png(png);  // a picture, not whatever the child printed
    } catch (const std::exception&) {
        why = "the process that draws it printed no picture";
        return "";
    }
    return png;
}

}  // namespace

void check_report_path(const std::string& path) {
    const std::filesystem::path p(path);
    const auto dir = p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw std::runtime_error("--report " + path + ": its folder " + dir.string() + " does not exist");
    if (std::filesystem::is_directory(p, ec))
        throw std::runtime_error("--report " + path + ": is a folder; legal: a file name, e.g. report.html");
}

void write_grade_report(const std::string& path, const Lesson& lesson, const std::vector<FileGrade>& grades,
                        const std::string& graded_size) {
    ClassReport report;
    report.lesson = &lesson;
    report.grades = &grades;
    report.exercises = summarize_class(lesson, grades);
    report.graded_size = graded_size;
    report.picture_size = kReportPictureSize;
    {
        const int n = kReportPictureSize;
        OffscreenContext ctx(n, n);
        Renderer r;
        auto draw = [&](const Scene& s, std::string& why) -> std::string {
            try {
                r.draw_screen_view(s, {0, 0, n, n});
                return encode_png(ctx.read_pixels());
            } catch (const std::exception& e) {
                why = e.what();
                return "";
            }
        };
        for (const ExerciseSummary& s : report.exercises) {
            const LessonStep& st = lesson.steps[static_cast<size_t>(s.step) - 1];
            ExercisePictures p;
            std::string why;
            p.target_png = draw(*st.target, why);  // the lesson's own: drawn here, as grading does
            if (s.wrong)
                p.wrong_png = draws_students_shader(st, *s.wrong) ? child_render(*s.wrong, p.wrong_why) : draw(*s.wrong, p.wrong_why);
            report.pictures.push_back(std::move(p));
        }
        r.clear_cache();
    }
    write_file_atomic(path, class_report_html(report));
}

}  // namespace gt
