// grade.cpp: the targets and the untouched starts are rendered once per exercise, then every
// (file, exercise) pair is one job for the pool; each thread keeps its own OSMesa context.
#include "core/lessons/grade.h"

#include <algorithm>
#include <atomic>
#include <barrier>
#include <mutex>
#include <thread>

#include "core/lessons/answers.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"

namespace gt {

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
        if (answers[f]) out[f].steps.resize(ne);
    }

    // Phase 1: each exercise's target and start, whole and term by term. Phase 2: the answers.
    std::vector<RenderedScene> targets(ne), starts(ne);
    std::vector<std::pair<size_t, size_t>> jobs;  // (file, exercise)
    for (size_t f = 0; f < rq.files.size(); ++f)
        if (answers[f])
            for (size_t e = 0; e < ne; ++e) jobs.emplace_back(f, e);
    std::vector<std::atomic<int>> remaining(rq.files.size());
    for (size_t f = 0; f < rq.files.size(); ++f) remaining[f] = answers[f] ? static_cast<int>(ne) : 0;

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
        if (!answers[f] || ne == 0) file_finished();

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
            const int step_index = exercise_steps[e];
            const LessonStep& st = lesson.steps[static_cast<size_t>(step_index)];
            StepGrade g;
            g.step = step_index + 1;
            g.title = st.title;
            g.pass = st.pass;
            const auto it = answers[f]->states.find(g.step);
            g.answered = it != answers[f]->states.end();
            const Scene graded = st.apply_free(g.answered ? it->second : st.state);
            try {
                StepScore sc;
                if (graded == st.state) {  // untouched: the start was drawn already
                    sc = score_views(starts[e].whole, targets[e].whole, starts[e].terms, targets[e].terms, st.pass);
                } else {
                    sc = score_step(*r, st, graded, rq.width, rq.height, &targets[e]);
                }
                g.mean = sc.mean;
                g.passed = sc.passed;
                g.term = sc.diagnosis.term;
                g.advice = sc.diagnosis.advice;
            } catch (const std::exception& ex) {  // a model that does not load: this step fails
                g.advice = ex.what();
                g.mean = 255;
            }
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
    for (auto& fg : out)
        for (const auto& s : fg.steps) fg.passed += s.passed ? 1 : 0;
    return out;
}

}  // namespace gt
