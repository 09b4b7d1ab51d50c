// site_host.h: the app's side of the course site (app/web/lesson_site.h): a SiteHost over the
// TutorApp, so that the site itself sees only the lesson panel, the session and the status line.
#pragma once

#include <functional>

#include "app/web/lesson_site.h"

namespace gt::ui {
class TutorApp;
}

namespace gt::web {

// `redraw`: the page's request for a frame. The app must outlive the host.
SiteHost site_host(ui::TutorApp& app, std::function<void()> redraw);

}  // namespace gt::web
