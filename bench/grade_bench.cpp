// grade_bench.cpp: the wall time of `gltutor grade` over a class: 200 answers files of
// lecture11 (a benchmark, not a test). Each student answers every exercise somewhere between its
// start and its target (solved, nearly, half-way, untouched, in turn), as a lab's files would
// be, and has a name. Runs the real executable several times, alternating plain `grade` and
// `grade --report` (the class report with its pictures), and prints each one's median, their
// ratio, and the verdicts' totals. Goal: each under 30 s on a 2-core machine.
//
//   build/bench/gltutor_grade_bench [--files N] [--runs R] [--lesson LESSON] [--size WxH]
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/lessons/answers.h"
#include "core/lessons/lesson.h"
#include "core/state/param_lock.h"

using namespace gt;

namespace {

// start + f (target - start), row by row; a choice, a switch or a model name flips at f = 0.5.
Scene between(const Scene& start, const Scene& target, float f) {
    Scene out = start;
    Scene& t = const_cast<Scene&>(target);
    for (const auto& p : param_table()) {
        switch (p.kind) {
        case ParamKind::Float:
            for (int c = 0; c < p.count; ++c) {
                const float a = p.floats_of(start)[c], b = p.floats(t)[c];
                p.floats(out)[c] = p.clamp(a + f * (b - a));
            }
            break;
        case ParamKind::Int:
            p.set_int(out, static_cast<int>(std::lround(p.get_int(start) + f * (p.get_int(target) - p.get_int(start)))));
            break;
        case ParamKind::Choice:
            if (f >= 0.5f) p.set_int(out, p.get_int(target));
            break;
        case ParamKind::Bool:
            if (f >= 0.5f) *p.flag(out) = *p.flag(t);
            break;
        case ParamKind::String:
            if (f >= 0.5f) *p.text(out) = *p.text(t);
            break;
        }
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    int files = 200, runs = 3;
    std::string lesson_name = "lecture11", size = "256x256";
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--files") files = std::max(1, std::atoi(argv[i + 1]));
        else if (a == "--runs") runs = std::max(1, std::atoi(argv[i + 1]));
        else if (a == "--lesson") lesson_name = argv[i + 1];
        else if (a == "--size") size = argv[i + 1];
    }
    const Lesson lesson = load_lesson(lesson_name);
    const auto dir = std::filesystem::temp_directory_path() / ("gltutor-grade-bench-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const float fractions[] = {1.0f, 0.97f, 0.5f, 0.0f};
    std::string list;
    for (int k = 0; k < files; ++k) {
        Answers a;
        a.lesson = lesson.title;
        a.student = "Student " + std::to_string(k + 1);
        int e = 0;
        for (size_t i = 0; i < lesson.steps.size(); ++i) {
            const LessonStep& st = lesson.steps[i];
            if (!st.target) continue;
            const float f = fractions[(k + e++) % 4];
            a.states[static_cast<int>(i) + 1] = st.apply_free(between(st.state, *st.target, f));
        }
        const auto path = dir / ("student" + std::to_string(k) + ".json");
        save_answers(path.string(), a);
        list += " " + path.string();
    }
    const std::string out = (dir / "grades.json").string(), report = (dir / "report.html").string();
    const std::string cmd = std::string(GLTUTOR_BINARY_DIR) + "/gltutor grade --format json --size " + size + " --lesson " + lesson_name +
                            list + " > " + out;
    // The CPU time too: on a shared machine the wall time says as much about the neighbours.
    auto child_cpu = [] {
        rusage ru{};
        getrusage(RUSAGE_CHILDREN, &ru);
        return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
               static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
    };
    // Plain and with --report in turn, so that both see the same neighbours.
    std::vector<double> seconds[2], cpu[2];
    for (int r = 0; r < runs; ++r) {
        for (int with_report = 0; with_report < 2; ++with_report) {
            const std::string c = with_report ? std::string(GLTUTOR_BINARY_DIR) + "/gltutor grade --format json --report " + report +
                                                    " --size " + size + " --lesson " + lesson_name + list + " > " + out
                                              : cmd;
            const auto t0 = std::chrono::steady_clock::now();
            const double c0 = child_cpu();
            const int rc = std::system(c.c_str());
            seconds[with_report].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            cpu[with_report].push_back(child_cpu() - c0);
            if (!WIFEXITED(rc) || WEXITSTATUS(rc) != 0) {
                std::fprintf(stderr, "gltutor grade failed (status %d)\n", rc);
                return 1;
            }
            std::printf("run %d%s: %.2f s wall, %.2f s CPU\n", r + 1, with_report ? " --report" : "", seconds[with_report].back(),
                        cpu[with_report].back());
            std::fflush(stdout);
        }
    }
    std::ifstream in(out);
    const auto grades = nlohmann::json::parse(in);
    int passed = 0, exercises = 0;
    for (const auto& r : grades["results"]) {
        passed += r["passed"].get<int>();
        exercises += r["exercises"].get<int>();
    }
    double median[2];
    for (int k = 0; k < 2; ++k) {
        std::sort(seconds[k].begin(), seconds[k].end());
        std::sort(cpu[k].begin(), cpu[k].end());
        median[k] = seconds[k][seconds[k].size() / 2];
        std::printf("gltutor grade%s, %d answers files of %s (%d exercises each): median %.2f s wall over %d runs "
                    "(min %.2f, max %.2f), median %.2f s CPU\n",
                    k ? " --report" : "", files, lesson_name.c_str(), lesson.exercises(), median[k], runs,
                    seconds[k].front(), seconds[k].back(), cpu[k][cpu[k].size() / 2]);
    }
    std::printf("--report / plain: %.3f (median wall); report %.0f KB; %d of %d exercises passed\n", median[1] / median[0],
                static_cast<double>(std::filesystem::file_size(report)) / 1024, passed, exercises);
    if (!std::getenv("GLTUTOR_BENCH_KEEP")) std::filesystem::remove_all(dir);
    return 0;
}
