// background_loads.cpp: see background_loads.h.
#include "ui/shell/background_loads.h"

#include <filesystem>
#include <utility>

namespace gt::ui {

bool loads_from_file(const ModelChoice& m) { return !is_builtin_model(m.name); }

void BackgroundLoads::start(LoadKind kind, Tutor t, const ModelChoice& m, const std::string& lesson_path, int step) {
    retire();  // a new request replaces the one in progress
    cancelled_.reset();
    kind_ = kind;
    tutor_ = t;
    model_ = m;
    const std::string name = kind == LoadKind::OpenLesson ? lesson_path : m.name;
    what_ = std::filesystem::path(name).filename().string();
    if (what_.empty()) what_ = name;
    auto result = std::make_shared<FinishedLoad>();
    result->kind = kind;
    result->tutor = t;
    result->model = m;
    result->step = step;
    result_ = result;
    // The work owns what it reads and writes only `result`, which the UI thread reads after done().
    BackgroundJob::Work work = [result, lesson_path, step](Progress& p) {
        if (result->kind == LoadKind::OpenLesson) {
            Lesson l = load_lesson(lesson_path);
            if (step < 1 || step > static_cast<int>(l.steps.size()))
                throw LessonError(lesson_path + ": step " + std::to_string(step) + " is not in the lesson; legal: 1.." +
                                  std::to_string(l.steps.size()));
            result->lesson = std::move(l);
        } else {
            result->mesh = load_model(result->model, &p);
        }
    };
    job_ = std::make_unique<BackgroundJob>(mode_, std::move(work), wake_);
}

bool BackgroundLoads::cancel() {
    if (!job_) return false;
    FinishedLoad c;
    c.kind = kind_;
    c.tutor = tutor_;
    c.model = model_;
    c.cancelled = true;
    retire();
    cancelled_ = std::move(c);
    what_.clear();
    return true;
}

// The job is cancelled and left to end by itself (at its next check), unwaited for: its work
// shares nothing with the app. Jobs that ended are dropped here; the rest by the destructor.
void BackgroundLoads::retire() {
    if (job_) {
        job_->cancel();
        retiring_.push_back(std::move(job_));
    }
    result_.reset();
    std::erase_if(retiring_, [](const std::unique_ptr<BackgroundJob>& j) { return j->done(); });
}

std::optional<FinishedLoad> BackgroundLoads::take_finished() {
    if (!retiring_.empty()) std::erase_if(retiring_, [](const std::unique_ptr<BackgroundJob>& j) { return j->done(); });
    if (cancelled_) return std::exchange(cancelled_, std::nullopt);
    if (!job_) return std::nullopt;
    job_->poll();
    if (!job_->done()) return std::nullopt;
    FinishedLoad f = std::move(*result_);
    if (job_->error()) {
        f.mesh.reset();
        f.lesson.reset();
        f.cancelled = job_->was_cancelled();
        f.error = f.cancelled ? "" : job_->error_text();
    }
    job_.reset();
    result_.reset();
    what_.clear();
    return f;
}

}  // namespace gt::ui
