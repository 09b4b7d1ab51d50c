// tutor_app_loading.cpp: TutorApp's models and lesson files, read off the UI thread (the loads
// of ui/shell/ and their progress bar): a request, its cancel, and on the UI thread the finished
// load's GL upload and its one change of the state; the model drawn meanwhile.
#include "tutor_app.h"

#include <imgui.h>

#include "core/models/mesh.h"
#include "core/state/params.h"
#include "ui/ui_params.h"

namespace gt::ui {

void TutorApp::open_model(const std::string& path) {
    TutorState& ts = active();
    ModelChoice choice = ts.scene().model;
    choice.name = path;
    if (loads_from_file(choice) && !renderer().holds(choice)) {
        loads_.open_model(active_, choice);
        loads_.set_started_at(ImGui::GetCurrentContext() ? ImGui::GetTime() : 0);
        if (!loads_in_background()) apply_finished_loads();  // read already (JobMode::Inline)
        return;
    }
    try {
        const Mesh& m = renderer().mesh(choice);
        command_.cancel(ts.editor);
        ts.editor.set_text(param("model.name"), path);
        ts.last_good_model = path;
        set_status(m.warnings.empty() ? std::string() : m.warnings.front());
    } catch (const std::exception& e) {
        set_status(e.what());
    }
}

bool TutorApp::open_lesson_file(const std::string& path) {
    if (!loads_in_background()) return lesson_panel_.open_named(path);
    loads_.open_lesson(path, 1);
    loads_.set_started_at(ImGui::GetTime());
    return true;
}

bool TutorApp::cancel_load() {
    if (!loads_.cancel()) return false;
    apply_finished_loads();
    return true;
}

void TutorApp::apply_finished_loads() {
    while (std::optional<FinishedLoad> f = loads_.take_finished()) apply_load(*f);
}

// A load that ended, on the UI thread: its GL upload and its one change of the state.
void TutorApp::apply_load(FinishedLoad& f) {
    TutorState& ts = state(f.tutor);
    const std::string& name = f.kind == LoadKind::OpenLesson ? std::string() : f.model.name;
    if (f.kind == LoadKind::OpenLesson) {
        if (f.lesson) {
            lesson_panel_.open(std::move(*f.lesson), f.step);
            clear_status();
        } else if (!f.cancelled) {
            set_status(f.error);
        }
        return;
    }
    if (f.mesh) {
        const Mesh& m = views_.adopt(f.model, std::move(*f.mesh));
        if (f.kind == LoadKind::OpenModel) {
            if (f.tutor == active_) command_.cancel(ts.editor);
            ts.editor.set_text(param("model.name"), name);
        }
        if (ts.scene().model.name == name) ts.last_good_model = name;
        if (f.kind == LoadKind::OpenModel || !m.warnings.empty())  // a startup note stays
            set_status(m.warnings.empty() ? std::string() : m.warnings.front());
        extra_frames_ = 2;
        return;
    }
    if (f.kind == LoadKind::OpenModel) {
        if (f.cancelled)
            set_note("Cancelled: " + name + " was not opened (nothing changed)");
        else
            set_status(f.error);
        return;
    }
    // The scene named a model that did not load, or whose loading was cancelled: back to the
    // last one that loaded, as a bad state file's model falls back (one undo step).
    if (ts.scene().model.name == name && name != ts.last_good_model) {
        ts.editor.set_text(param("model.name"), ts.last_good_model);
        if (f.cancelled)
            set_note("Cancelled: " + name + " was not loaded; the model is " + ts.last_good_model + " (Ctrl+Z: try again)");
        else
            set_status(f.error);
    }
}

ModelChoice TutorApp::drawn_model(const TutorState& ts, const ModelChoice& m) {
    if (!loads_in_background() || !loads_from_file(m) || renderer().holds(m)) return m;
    ModelChoice instead = m;
    instead.name = ts.last_good_model;
    if (instead.name == m.name || (loads_from_file(instead) && !renderer().holds(instead)))
        instead.name = default_scene(ts.scene().tutor).model.name;
    return instead;
}

// A state file may name a model that does not load; fall back rather than draw nothing.
void TutorApp::check_model(TutorState& ts) {
    const ModelChoice& model = ts.scene().model;
    if (loads_in_background() && loads_from_file(model) && !renderer().holds(model)) {
        // Read off the UI thread; the last model that loaded draws meanwhile (drawn_model).
        if (!loads_.busy()) {
            loads_.load_scene_model(active_, model);
            loads_.set_started_at(ImGui::GetTime());
        }
        return;
    }
    try {
        renderer().mesh(ts.scene().model);
        ts.last_good_model = ts.scene().model.name;
    } catch (const std::exception& e) {
        ts.editor.set_text(param("model.name"), ts.last_good_model);
        set_status(e.what());
    }
}

}  // namespace gt::ui
