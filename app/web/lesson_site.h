// lesson_site.h: the web page on a course's site. `?lesson=PATH` opens a lesson file the site
// serves beside the page (app/web/site_paths.h says which paths may be asked for), fetched by
// the browser within the lesson file's size limit and read by the lesson parser, whose errors
// the status line shows; a refused or broken lesson leaves the page as it was. Each lesson's
// progress (the step, the steps passed, each step's state) is kept in the browser's storage
// under the lesson's path and title, written a moment after each change (and when the page is
// hidden), and comes back when the lesson is opened again. Copy link (Export menu) makes an
// address that opens this state on this step: the state file's JSON, deflated and base64url'd,
// in the address's fragment (#s=...&step=N); opening one reads it with the state file's limits
// and parser, so a hostile link is refused as a hostile file is.
//
// It touches the app only through SiteHost (the lesson panel, the session, the status line),
// and the browser only through this file's EM_JS functions. Emscripten only.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/state/state_json.h"

namespace gt::ui {
class LessonPanel;
}

namespace gt::web {

// What the site needs of the app, wired once by the page (app/web_main.cpp).
struct SiteHost {
    std::function<ui::LessonPanel&()> lessons;
    std::function<Session()> session;
    std::function<void(const Session&, const std::string& label)> apply_session;
    std::function<void(const Scene&)> check_model;  // throws when the scene's model does not load
    std::function<void(const std::string&)> status;  // an error, in the status line
    std::function<void(const std::string&)> note;    // a note there
    std::function<void()> redraw;                    // something changed outside a frame
};

class LessonSite {
public:
    // The address's ?lesson= and ?step= and whether it asked for a fresh start, before the app
    // starts. A session whose lesson came from the site (a path, not a built-in) gives it up
    // here: the file is fetched again (when the address names no other), and its progress is
    // the browser's.
    void take_address(const std::string& lesson, const std::string& step, bool fresh);
    void take_session(std::optional<Session>& session);
    // Starts fetching the lesson and reading the address's link; `host` lives as long as this.
    void start(SiteHost host);
    // After every frame: a change of the lesson's progress is written a moment later.
    void after_frame();
    void flush();      // the progress now (the page is hidden or closing)
    void copy_link();  // Export > Copy link

    // The browser's answers (the EM_JS functions' callbacks).
    void lesson_fetched(const std::string& path, int http_status, const char* text, const std::string& error);
    void link_read(const char* text, const std::string& error, const std::string& step);
    void link_copied(const std::string& url, bool to_clipboard);
    void write_progress();

private:
    struct Link {
        std::string text;  // the state's JSON
        std::string step;  // as the address gives it
    };
    struct Fetched {
        std::string source;  // the file's path, or the built-in's name
        std::string text;
        bool builtin = false;
    };
    void finish();  // the lesson and the link both known: open them
    void say();     // what happened, in the status line: the errors, else the note
    bool open_lesson(const Fetched& f);  // false: it did not open (errors_ says why)
    std::optional<LessonProgress> stored_progress(const std::string& source, const std::string& title);
    std::optional<Scene> link_scene(Tutor fallback);
    bool link_step(int steps, int& step);

    SiteHost host_;
    std::string asked_, asked_step_;
    bool fresh_ = false;
    std::string session_lesson_;  // the session's site lesson, opened when the address names none
    bool lesson_pending_ = false, link_pending_ = false;
    std::string fallback_builtin_;
    std::optional<Fetched> fetched_;
    std::vector<std::string> errors_;  // said together once the lesson and the link are known
    std::string note_;
    std::optional<Link> link_;
    bool link_failed_ = false;
    // The progress: as last seen after a frame, as last written, and the key of the lesson.
    std::optional<LessonProgress> seen_, written_;
    std::string seen_key_;
    long timer_ = 0;
    bool storage_failed_ = false;  // said once, until it works again
};

}  // namespace gt::web
