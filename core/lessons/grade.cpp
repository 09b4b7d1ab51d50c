// grade.cpp: the targets and the untouched starts are rendered once per exercise, then every
// (file, exercise) pair is one job for the pool; each thread keeps its own OSMesa context. The
// steps of a file that draw the student's own shader are one job instead, handed to
// GradeRequest::isolate when it is set (grade.h).
#include "core/lessons/grade.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <cstdlib>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/lessons/answers.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"

namespace gt {

namespace {

// The fault-injection hook of grade.h: a crash and a hang where the student's shader is drawn.
void test_shader_faults(const Scene& graded) {
    const char* on = std::getenv("GLTUTOR_TEST_SHADER_FAULTS");
    if (!on || std::string(on) != "1") return;
    if (graded.shader.fragment.find("// gltutor-test-fault: crash") != std::string::npos) std::abort();
    if (graded.shader.fragment.find("// gltutor-test-fault: hang") != std::string::npos)
        for (;;) ::pause();  // until a signal ends the process: the parent's SIGKILL, or its alarm
}

constexpr size_t kIsolatedJob = std::numeric_limits<size_t>::max();

// What an answers file grades for a step: its free parameters over the step's start (or the
// start itself when the file does not answer it).
Scene graded_scene(const LessonStep& st, const Answers& a, int step, bool* answered) {
    const auto it = a.states.find(step);
    if (answered) *answered = it != a.states.end();
    return st.apply_free(it != a.states.end() ? it->second : st.state);
}

// One exercise of one file, scored against the target's pictures (and the start's, which an
// untouched answer is).
StepGrade grade_step(Renderer& r, const LessonStep& st, int step, const Scene& graded, bool answered,
                     const RenderedScene& target, const RenderedScene& start, int width, int height) {
    StepGrade g;
    g.step = step;
    g.title = st.title;
    g.pass = st.pass;
    g.answered = answered;
    try {
        StepScore sc;
        if (graded == st.state)  // untouched: the start was drawn already
            sc = score_views(start.whole, target.whole, start.terms, target.terms, st.pass);
        else
            sc = score_step(r, st, graded, width, height, &target);
        g.mean = sc.mean;
        g.passed = sc.passed;
        g.term = sc.diagnosis.term;
        g.advice = sc.diagnosis.advice;
    } catch (const std::exception& ex) {  // a model that does not load: this step fails
        g.advice = ex.what();
        g.mean = 255;
    }
    return g;
}

}  // namespace

bool draws_students_shader(const LessonStep& step, const Scene& graded) {
    return graded.shader.active() && !(graded == step.state);
}

std::vector<FileGrade> grade_answers(const Lesson& lesson, const GradeRequest& rq) {
    std::vector<int> exercise_steps;  // 0-based indices of the exercises
    for (size_t i = 0; i < lesson.steps.size(); ++i)
        if (lesson.steps[i].is_exercise()) exercise_steps.push_back(static_cast<int>(i));
    const size_t ne = exercise_steps.size();

    // Reading is quick and needs no GL: every file first, so that a broken one is only a row.
    std::vector<FileGrade> out(rq.files.size());
    std::vector<std::optional<Answers>> answers(rq.files.size());
    for (size_t f = 0; f < rq.files.size(); ++f) {
        out[f].file = rq.files[f];
        out[f].exercises = static_cast<int>(ne);
        try {
            answers[f] = load_answers(rq.files[f], lesson);
        } catch (const std::exception& e) {
            out[f].error = e.what();
            out[f].exercises = 0;
        }
        if (!answers[f]) continue;
        out[f].student = answers[f]->student;
        out[f].steps.resize(ne);
        if (rq.keep_scenes)
            for (size_t e = 0; e < ne; ++e) {
                const int step_index = exercise_steps[e];
                out[f].graded.push_back(graded_scene(lesson.steps[static_cast<size_t>(step_index)], *answers[f], step_index + 1, nullptr));
            }
    }

    // Phase 1: each exercise's target and start, whole and term by term. Phase 2: the answers;
    // a file's steps that draw the student's shader are one job first in the queue when they go
    // elsewhere, so that their processes start while this one grades the rest.
    std::vector<RenderedScene> targets(ne), starts(ne);
    std::vector<std::pair<size_t, size_t>> jobs;  // (file, exercise), or (file, kIsolatedJob)
    std::vector<std::vector<size_t>> isolated(rq.files.size());  // the exercises sent elsewhere
    std::vector<std::pair<size_t, size_t>> here;
    std::vector<int> remaining_init(rq.files.size(), 0);
    for (size_t f = 0; f < rq.files.size(); ++f) {
        if (!answers[f]) continue;
        for (size_t e = 0; e < ne; ++e) {
            const LessonStep& st = lesson.steps[static_cast<size_t>(exercise_steps[e])];
            const Scene graded = graded_scene(st, *answers[f], exercise_steps[e] + 1, nullptr);
            if (rq.isolate && draws_students_shader(st, graded))
                isolated[f].push_back(e);
            else
                here.emplace_back(f, e);
        }
        if (!isolated[f].empty()) {
            jobs.emplace_back(f, kIsolatedJob);
            ++remaining_init[f];
        }
        remaining_init[f] += static_cast<int>(ne - isolated[f].size());
    }
    jobs.insert(jobs.end(), here.begin(), here.end());
    std::vector<std::atomic<int>> remaining(rq.files.size());
    for (size_t f = 0; f < rq.files.size(); ++f) remaining[f] = remaining_init[f];
    std::vector<std::string> isolated_error(rq.files.size());  // written by the file's one job

    std::atomic<size_t> next_setup{0}, next_job{0};
    std::atomic<int> files_done{0};
    std::mutex progress_mutex;
    auto file_finished = [&] {
        const int done = ++files_done;
        if (rq.progress) {
            std::lock_guard<std::mutex> lk(progress_mutex);
            rq.progress(done, static_cast<int>(rq.files.size()));
        }
    };
    for (size_t f = 0; f < rq.files.size(); ++f)
        if (remaining_init[f] == 0) file_finished();

    auto isolated_job = [&](size_t f) {
        std::vector<int> steps;
        for (size_t e : isolated[f]) steps.push_back(exercise_steps[e] + 1);
        IsolatedGrade got;
        try {
            got = rq.isolate(rq.files[f], steps);
        } catch (const std::exception& ex) {
            got.error = ex.what();
        }
        if (got.error.empty()) {
            // Every step asked for, once: anything else is a report that is not this file's.
            std::vector<StepGrade> by_exercise(isolated[f].size());
            std::vector<bool> seen(isolated[f].size(), false);
            for (StepGrade& g : got.steps) {
                const auto at = std::find(steps.begin(), steps.end(), g.step);
                const size_t k = static_cast<size_t>(at - steps.begin());
                if (at == steps.end() || seen[k]) {
                    got.error = "the grading process reported step " + std::to_string(g.step) + ", not asked for";
                    break;
                }
                seen[k] = true;
                by_exercise[k] = std::move(g);
            }
            if (got.error.empty() && std::find(seen.begin(), seen.end(), false) != seen.end())
                got.error = "the grading process did not report every step asked for";
            if (got.error.empty())
                for (size_t k = 0; k < isolated[f].size(); ++k) out[f].steps[isolated[f][k]] = std::move(by_exercise[k]);
        }
        isolated_error[f] = got.error;
    };

    const int threads = std::max(1, rq.threads);
    std::barrier setup_done(threads);
    std::vector<std::string> errors(static_cast<size_t>(threads));
    auto worker = [&](int id) {
        std::optional<OffscreenContext> ctx;
        std::optional<Renderer> r;
        try {
            ctx.emplace(rq.width, rq.height);
            r.emplace();
            for (size_t i = next_setup++; i < 2 * ne; i = next_setup++) {
                const LessonStep& st = lesson.steps[static_cast<size_t>(exercise_steps[i / 2])];
                (i % 2 ? starts : targets)[i / 2] = render_with_terms(*r, i % 2 ? st.state : *st.target, rq.width, rq.height);
            }
        } catch (const std::exception& e) {
            errors[static_cast<size_t>(id)] = e.what();
        }
        setup_done.arrive_and_wait();
        if (!errors[static_cast<size_t>(id)].empty()) return;
        for (size_t j = next_job++; j < jobs.size(); j = next_job++) {
            const auto [f, e] = jobs[j];
            if (e == kIsolatedJob) {
                isolated_job(f);
                if (--remaining[f] == 0) file_finished();
                continue;
            }
            const int step_index = exercise_steps[e];
            const LessonStep& st = lesson.steps[static_cast<size_t>(step_index)];
            bool answered = false;
            const Scene graded = graded_scene(st, *answers[f], step_index + 1, &answered);
            StepGrade g = grade_step(*r, st, step_index + 1, graded, answered, targets[e], starts[e], rq.width, rq.height);
            out[f].steps[e] = std::move(g);
            if (--remaining[f] == 0) file_finished();
        }
        r->clear_cache();
    };
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) pool.emplace_back(worker, i);
    for (auto& th : pool) th.join();
    for (const auto& e : errors)
        if (!e.empty()) throw std::runtime_error(e);
    for (size_t f = 0; f < out.size(); ++f) {
        if (!isolated_error[f].empty()) {  // that file's one error: no step of it is reported
            out[f].error = isolated_error[f];
            out[f].steps.clear();
            out[f].graded.clear();
            out[f].exercises = 0;
        }
    }
    for (auto& fg : out)
        for (const auto& s : fg.steps) fg.passed += s.passed ? 1 : 0;
    return out;
}

// ---- the isolated process ------------------------------------------------------------------

struct IsolatedGrader::Impl {
    const Lesson& lesson;
    int width, height;
    OffscreenContext ctx;
    Renderer r;
    // The lesson's pictures, drawn once for every file: step index -> (target, start).
    std::map<size_t, std::pair<RenderedScene, RenderedScene>> drawn;
    Impl(const Lesson& l, int w, int h) : lesson(l), width(w), height(h), ctx(w, h) {}
};

IsolatedGrader::IsolatedGrader(const Lesson& lesson, int width, int height)
    : impl_(std::make_unique<Impl>(lesson, width, height)) {}

IsolatedGrader::~IsolatedGrader() {
    if (impl_) impl_->r.clear_cache();  // with its context still current
}

FileGrade IsolatedGrader::grade(const std::string& file, const std::vector<int>& steps,
                                const std::function<void()>& student_begins) {
    Impl& m = *impl_;
    FileGrade out;
    out.file = file;
    Answers answers;
    try {
        answers = load_answers(file, m.lesson);
    } catch (const std::exception& e) {
        out.error = e.what();
        return out;
    }
    // The lesson's pictures of these steps first: the student's part is only what comes after.
    std::vector<size_t> exercises;
    for (const int step : steps) {
        if (step < 1 || static_cast<size_t>(step) > m.lesson.steps.size()) continue;
        const size_t i = static_cast<size_t>(step) - 1;
        const LessonStep& st = m.lesson.steps[i];
        if (!st.is_exercise()) continue;
        exercises.push_back(i);
        if (!m.drawn.count(i))
            m.drawn.emplace(i, std::make_pair(render_with_terms(m.r, *st.target, m.width, m.height),
                                              render_with_terms(m.r, st.state, m.width, m.height)));
    }
    if (student_begins) student_begins();
    for (const size_t i : exercises) {
        const LessonStep& st = m.lesson.steps[i];
        const auto& [target, start] = m.drawn.at(i);
        const int step = static_cast<int>(i) + 1;
        bool answered = false;
        const Scene graded = graded_scene(st, answers, step, &answered);
        if (draws_students_shader(st, graded)) test_shader_faults(graded);
        out.steps.push_back(grade_step(m.r, st, step, graded, answered, target, start, m.width, m.height));
        out.passed += out.steps.back().passed ? 1 : 0;
    }
    out.exercises = static_cast<int>(out.steps.size());
    return out;
}

// ---- the isolated process's report ---------------------------------------------------------

using json = nlohmann::json;

std::string isolated_report(const FileGrade& g) {
    json steps = json::array();
    for (const StepGrade& s : g.steps)
        steps.push_back({{"step", s.step}, {"title", s.title}, {"answered", s.answered}, {"mean", s.mean},
                         {"pass", s.pass}, {"passed", s.passed},
                         {"term", s.term ? json(term_name(*s.term)) : json(nullptr)}, {"advice", s.advice}});
    json r = {{"file", g.file}, {"steps", steps}};
    if (!g.error.empty()) r["error"] = g.error;
    // The parent reads it back: every double printed so that it reads back exactly.
    return r.dump() + "\n";
}

FileGrade read_isolated_report(const std::string& text) {
    try {
        const json r = json::parse(text);
        FileGrade g;
        g.file = r.at("file").get<std::string>();
        if (r.contains("error")) g.error = r.at("error").get<std::string>();
        for (const json& s : r.at("steps")) {
            StepGrade sg;
            sg.step = s.at("step").get<int>();
            sg.title = s.at("title").get<std::string>();
            sg.answered = s.at("answered").get<bool>();
            sg.mean = s.at("mean").get<double>();
            sg.pass = s.at("pass").get<float>();
            sg.passed = s.at("passed").get<bool>();
            if (!s.at("term").is_null()) {
                const std::string t = s.at("term").get<std::string>();
                for (Term k : kAllTerms)
                    if (t == term_name(k)) sg.term = k;
                if (!sg.term) throw std::runtime_error("term " + t + " is no term of the equation");
            }
            sg.advice = s.at("advice").get<std::string>();
            g.steps.push_back(std::move(sg));
        }
        return g;
    } catch (const std::exception& e) {
        std::string what = e.what();
        for (char& ch : what)
            if (ch == '\n' || ch == '\r') ch = ' ';
        throw std::runtime_error("the grading process's report does not read: " + what);
    }
}

}  // namespace gt
