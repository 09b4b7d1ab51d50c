// site_host.cpp: SiteHost over the TutorApp (site_host.h).
#include "app/web/site_host.h"

#include "ui/tutor_app.h"

namespace gt::web {

SiteHost site_host(ui::TutorApp& app, std::function<void()> redraw) {
    SiteHost h;
    h.lessons = [&app]() -> ui::LessonPanel& { return app.lesson_panel(); };
    h.session = [&app] { return app.session(); };
    h.apply_session = [&app](const Session& s, const std::string& label) { app.apply_session(s, label); };
    h.check_model = [&app](const Scene& s) { app.renderer().mesh(s.model); };
    h.status = [&app](const std::string& s) { app.set_status(s); };
    h.note = [&app](const std::string& s) { app.set_note(s); };
    h.redraw = std::move(redraw);
    return h;
}

}  // namespace gt::web
