// grade_bench.cpp: the wall time of `gltutor grade` over a class: 200 answers files of
// lecture11 (a benchmark, not a test). Each student answers every exercise somewhere between its
// start and its target (solved, nearly, half-way, untouched, in turn), as a lab's files would
// be. Runs the real executable several times and prints the median, and the verdicts' totals.
// Goal: under 30 s on a 2-core machine.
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
    const std::string out = (dir / "grades.json").string();
    const std::string cmd = std::string(GLTUTOR_BINARY_DIR) + "/gltutor grade --format json --size " + size + " --lesson " + lesson_name +
                            list + " > " + out;
    // The CPU time too: on a shared machine the wall time says as much about the neighbours.
    auto child_cpu = [] {
        rusage ru{};
        getrusage(RUSAGE_CHILDREN, &ru);
        return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
               static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
    };
    std::vector<double> seconds, cpu;
    for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = child_cpu();
        const int rc = std::system(cmd.c_str());
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        cpu.push_back(child_cpu() - c0);
        if (!WIFEXITED(rc) || WEXITSTATUS(rc) != 0) {
            std::fprintf(stderr, "gltutor grade failed (status %d)\n", rc);
            return 1;
        }
        std::printf("run %d: %.2f s wall, %.2f s CPU\n", r + 1, seconds.back(), cpu.back());
    }
    std::ifstream in(out);
    const auto grades = nlohmann::json::parse(in);
    int passed = 0, exercises = 0;
    for (const auto& r : grades["results"]) {
        passed += r["passed"].get<int>();
        exercises += r["exercises"].get<int>();
    }
    std::sort(seconds.begin(), seconds.end());
    std::sort(cpu.begin(), cpu.end());
    std::printf("gltutor grade, %d answers files of %s (%d exercises each): median %.2f s wall over %d runs "
                "(min %.2f, max %.2f), median %.2f s CPU; %d of %d exercises passed\n",
                files, lesson_name.c_str(), lesson.exercises(), seconds[seconds.size() / 2], runs, seconds.front(),
                seconds.back(), cpu[cpu.size() / 2], passed, exercises);
    if (!std::getenv("GLTUTOR_BENCH_KEEP")) std::filesystem::remove_all(dir);
    return 0;
}
