// background_loads.h: the model or lesson file being read off the UI thread, one at a time,
// and what it gives back to the UI thread when it is done.
//
// Touches nothing of the app: it owns the job (core/jobs/background_job.h), whose work owns
// copies of what it reads (a path, a ModelChoice), and hands a finished load back through
// take_finished(); TutorApp applies it (the GL upload, the one undo step, the status line).
// Until then nothing changes: the old model stays and draws, and Cancel (the progress
// overlay's button, Esc) drops the job with the state, the undo history and the model as they
// were. A new request replaces the one in progress.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/jobs/background_job.h"
#include "core/lessons/lesson.h"
#include "core/models/mesh.h"
#include "core/state/scene.h"

namespace gt::ui {

// What a load was for, and so what TutorApp does with it when it is done.
enum class LoadKind {
    OpenModel,    // File > Open model, a drop, the model list: the scene names it once loaded
    SceneModel,   // the scene names it already (--model, a session, undo): drawn once loaded
    OpenLesson,   // a lesson file from the dialog: the panel opens it once read
};

struct FinishedLoad {
    LoadKind kind = LoadKind::OpenModel;
    Tutor tutor = Tutor::LightMaterial;  // the tutor it was asked for
    ModelChoice model;                   // the model loaded (the model kinds)
    std::optional<Mesh> mesh;            // the model kinds, when it loaded
    std::optional<Lesson> lesson;        // OpenLesson, when it was read
    int step = 1;                        // OpenLesson: the step to open on
    std::string error;                   // one line when it failed ("" when it did not)
    bool cancelled = false;              // the student cancelled it
};

class BackgroundLoads {
  public:
    // mode: how jobs run (JobMode::Inline: at once, as before; Thread: the desktop; Deferred:
    // the page). wake: called on the worker thread when a job ends (a GLFW empty event).
    explicit BackgroundLoads(JobMode mode = JobMode::Inline, std::function<void()> wake = {})
        : mode_(mode), wake_(std::move(wake)) {}

    void open_model(Tutor t, const ModelChoice& m) { start(LoadKind::OpenModel, t, m, {}, 1); }
    void load_scene_model(Tutor t, const ModelChoice& m) { start(LoadKind::SceneModel, t, m, {}, 1); }
    void open_lesson(const std::string& path, int step) { start(LoadKind::OpenLesson, Tutor::LightMaterial, {}, path, step); }

    bool busy() const { return job_ != nullptr; }
    // What is being read, for the progress bar: a file's name, "" when idle.
    const std::string& what() const { return what_; }
    LoadKind kind() const { return kind_; }
    Tutor tutor() const { return tutor_; }
    const ModelChoice& model() const { return model_; }
    double fraction() const { return job_ ? job_->fraction() : 0.0; }
    // Seconds since it was asked for (the UI's clock: ImGui's time), to show it.
    double started_at() const { return started_at_; }
    void set_started_at(double t) { started_at_ = t; }
    // Drops the job in progress at once (its worker stops by itself at its next check, unseen):
    // take_finished() then gives a cancelled load once. Returns whether one was in progress.
    bool cancel();

    // Once per frame, on the UI thread: runs a deferred job, and gives a job that ended.
    std::optional<FinishedLoad> take_finished();

  private:
    void start(LoadKind kind, Tutor t, const ModelChoice& m, const std::string& lesson_path, int step);
    void retire();

    JobMode mode_;
    std::function<void()> wake_;
    std::unique_ptr<BackgroundJob> job_;
    std::vector<std::unique_ptr<BackgroundJob>> retiring_;  // cancelled, ending by themselves
    std::shared_ptr<FinishedLoad> result_;  // shared with the job's work
    std::optional<FinishedLoad> cancelled_;
    LoadKind kind_ = LoadKind::OpenModel;
    Tutor tutor_ = Tutor::LightMaterial;
    ModelChoice model_;
    std::string what_;
    double started_at_ = 0;
};

// A model that gltutor reads from a file (an OBJ path, a classic model), and so through a
// BackgroundLoads job, not one it builds itself at once (the built-ins).
bool loads_from_file(const ModelChoice& m);

}  // namespace gt::ui
