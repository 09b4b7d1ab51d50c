// lesson_site.cpp: the page on a course site (lesson_site.h): the browser's side (fetch, the
// storage, the link's deflate and base64url, the clipboard) in EM_JS, the rest in C++ over the
// lesson and state parsers.
#include "app/web/lesson_site.h"

#include <emscripten.h>
#include <emscripten/eventloop.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/web/site_paths.h"
#include "core/lessons/lesson.h"
#include "ui/lessons/lesson_panel.h"

// ---- the browser's side ----------------------------------------------------------------------

// Fetches PATH (relative to the page, on its own origin and under its folder) within MAX
// bytes, then calls gltutor_site_lesson(path, http status, text or 0, error).
EM_JS(void, js_site_fetch, (const char* path_c, int max), {
    const path = UTF8ToString(path_c);
    const call = (status, text, error) => {
        const s = (v) => {
            if (v === null) return 0;
            const n = lengthBytesUTF8(v) + 1;
            const p = _malloc(n);
            stringToUTF8(v, p, n);
            return p;
        };
        const a = s(path), t = s(text), e = s(error);
        _gltutor_site_lesson(a, status, t, e);
        _free(a);
        if (t) _free(t);
        _free(e);
    };
    (async () => {
        await null;  // the answer always comes after the caller has returned
        let status = 0;
        try {
            const url = new URL(path, location.href);
            const folder = new URL('.', location.href);
            if (url.origin !== location.origin || !url.pathname.startsWith(folder.pathname))
                throw new Error("not a file under the page's folder");
            // same-origin: a redirect to another site fails too.
            const r = await fetch(url, {mode: 'same-origin', credentials: 'same-origin', cache: 'no-cache'});
            status = r.status;
            if (!r.ok) throw new Error('HTTP ' + r.status + (r.status === 404 ? ' (not on this site)' : ""));
            const too_big = () => new Error('larger than ' + max + ' bytes; legal: at most ' + max);
            if (Number(r.headers.get('Content-Length') || 0) > max) throw too_big();
            const reader = r.body.getReader();
            const parts = [];
            let total = 0;
            for (;;) {
                const {done, value} = await reader.read();
                if (done) break;
                total += value.length;
                if (total > max) {
                    reader.cancel();
                    throw too_big();
                }
                parts.push(value);
            }
            const bytes = new Uint8Array(total);
            let at = 0;
            for (const p of parts) {
                bytes.set(p, at);
                at += p.length;
            }
            let text;
            try {
                text = new TextDecoder('utf-8', {fatal: true}).decode(bytes);
            } catch (e) {
                throw new Error('not UTF-8 text');
            }
            call(status, text, "");
        } catch (e) {
            call(status, null, String(e && e.message || e));
        }
    })();
});

// Reads the address's link (#s=STATE&step=N), if it has one: returns whether it does, and calls
// gltutor_site_link(the state's JSON or 0, error, step) when it is read.
EM_JS(bool, js_site_read_link, (int max), {
    const q = new URLSearchParams(location.hash.slice(1));
    if (!q.has('s')) return false;
    const s = q.get('s');
    const step = q.get('step') || "";
    const call = (text, error) => {
        const str = (v) => {
            if (v === null) return 0;
            const n = lengthBytesUTF8(v) + 1;
            const p = _malloc(n);
            stringToUTF8(v, p, n);
            return p;
        };
        const t = str(text), e = str(error), st = str(step);
        _gltutor_site_link(t, e, st);
        if (t) _free(t);
        _free(e);
        _free(st);
    };
    (async () => {
        await null;  // the answer always comes after the caller has returned
        try {
            if (/[^A-Za-z0-9_-]/.test(s)) throw new Error('its state is not base64url; legal: A-Z, a-z, 0-9, - and _');
            if (s.length > max) throw new Error('its state is ' + s.length + ' characters; legal: at most ' + max);
            let b = s.replace(/-/g, '+').replace(/_/g, '/');
            while (b.length % 4) b += '=';
            let bin;
            try {
                bin = atob(b);
            } catch (e) {
                throw new Error('its state is not base64url (' + s.length + ' characters)');
            }
            const packed = Uint8Array.from(bin, (c) => c.charCodeAt(0));
            // Inflated in pieces and stopped at the state file's limit: a small link that
            // inflates to gigabytes (a zip bomb) costs no more than a state file.
            const reader = new Blob([packed]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
            const parts = [];
            let total = 0;
            try {
                for (;;) {
                    const {done, value} = await reader.read();
                    if (done) break;
                    total += value.length;
                    if (total > max) {
                        reader.cancel().catch(() => {});
                        throw new RangeError('its state inflates to more than ' + max + ' bytes; legal: a state file, at most ' + max);
                    }
                    parts.push(value);
                }
            } catch (e) {
                if (e instanceof RangeError) throw e;
                throw new Error('its state is not deflate-raw data (' + (e && e.message || e) + ')');
            }
            const bytes = new Uint8Array(total);
            let at = 0;
            for (const p of parts) {
                bytes.set(p, at);
                at += p.length;
            }
            let text;
            try {
                text = new TextDecoder('utf-8', {fatal: true}).decode(bytes);
            } catch (e) {
                throw new Error('its state is not UTF-8 text');
            }
            call(text, "");
        } catch (e) {
            call(null, String(e && e.message || e));
        }
    })();
    return true;
});

// The address without its link: a reload opens the lesson's kept progress, not the link again.
EM_JS(void, js_site_drop_link, (), {
    if (location.hash) history.replaceState(history.state, "", location.pathname + location.search);
});

// An address of this page that opens STATE (JSON) on LESSON's STEP ("" for none), put on the
// clipboard, or shown to be copied by hand; then gltutor_site_link_copied(url, on the clipboard).
EM_JS(void, js_site_copy_link, (const char* lesson_c, const char* step_c, const char* state_c), {
    const lesson = UTF8ToString(lesson_c), step = UTF8ToString(step_c), state = UTF8ToString(state_c);
    const done = (url, ok) => {
        Module.lastLink = url;
        const n = lengthBytesUTF8(url) + 1;
        const p = _malloc(n);
        stringToUTF8(url, p, n);
        _gltutor_site_link_copied(p, ok ? 1 : 0);
        _free(p);
    };
    (async () => {
        const packed = new Uint8Array(await new Response(
            new Blob([state]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer());
        let bin = "";
        for (let i = 0; i < packed.length; i += 0x8000) bin += String.fromCharCode.apply(null, packed.subarray(i, i + 0x8000));
        // (No regular expression with a slash in it: the C preprocessor would see a comment.)
        const s = btoa(bin).split('+').join('-').split('/').join('_').split('=')[0];
        const query = lesson ? '?lesson=' + encodeURIComponent(lesson).replace(/%2F/g, '/') : "";
        const url = location.origin + location.pathname + query + '#s=' + s + (step ? '&step=' + step : "");
        try {
            if (!navigator.clipboard) throw new Error('no clipboard');
            await navigator.clipboard.writeText(url);
            done(url, true);
        } catch (e) {
            // No clipboard (an insecure origin, a refusal): the link, selected, to copy by hand.
            let box = document.getElementById('gltutor-link');
            if (!box) {
                box = document.createElement('div');
                box.id = 'gltutor-link';
                box.setAttribute('role', 'dialog');
                box.style.cssText = 'position:fixed;left:50%;top:3em;transform:translateX(-50%);width:min(44em,90vw);' +
                    'background:#2a2a33;color:#eee;padding:0.8em;border:1px solid #888;font:14px sans-serif;z-index:10';
                const label = document.createElement('label');
                label.textContent = 'The link to this state (copy it with Ctrl+C): ';
                const input = document.createElement('input');
                input.readOnly = true;
                input.style.cssText = 'width:100%;box-sizing:border-box;margin:0.4em 0';
                label.appendChild(input);
                const close = document.createElement('button');
                close.textContent = 'Close';
                close.onclick = () => box.remove();
                box.append(label, close);
                document.body.appendChild(box);
            }
            const input = box.querySelector('input');
            input.value = url;
            input.focus();
            input.select();
            done(url, false);
        }
    })();
});

// The text kept under KEY in the browser's storage, or 0; the caller frees it.
EM_JS(char*, js_site_load, (const char* key), {
    let v = null;
    try {
        v = localStorage.getItem(UTF8ToString(key));
    } catch (e) {
    }
    if (v === null) return 0;
    const n = lengthBytesUTF8(v) + 1;
    const p = _malloc(n);
    stringToUTF8(v, p, n);
    return p;
});

// Keeps TEXT under KEY: 0, or why the browser would not (full, switched off); the caller frees it.
EM_JS(char*, js_site_store, (const char* key, const char* text), {
    try {
        localStorage.setItem(UTF8ToString(key), UTF8ToString(text));
        return 0;
    } catch (e) {
        const m = String(e && e.name || e) + (e && e.message ? ': ' + e.message : "");
        const n = lengthBytesUTF8(m) + 1;
        const p = _malloc(n);
        stringToUTF8(m, p, n);
        return p;
    }
});

namespace gt::web {

namespace {

LessonSite* the_site = nullptr;  // the page's one site, for the browser's callbacks

constexpr double kProgressDelayMs = 400;  // a change is written this long after the last one

// The browser-storage form of a lesson's progress: a session file holding only its "lesson"
// part, read back by the session's parser.
std::string progress_json(const LessonProgress& p) {
    Session s;
    s.lesson = p;
    nlohmann::json j = nlohmann::json::parse(session_to_json(s));
    for (const char* k : {"active", "lecture", "lecture_panel", "lightmaterial", "lightposition"}) j.erase(k);
    return j.dump();
}

std::string c_string(char* p) {
    if (!p) return "";
    std::string s = p;
    std::free(p);
    return s;
}

}  // namespace

void LessonSite::take_address(const std::string& lesson, const std::string& step, bool fresh) {
    asked_ = lesson;
    asked_step_ = step;
    fresh_ = fresh;
}

void LessonSite::take_session(std::optional<Session>& session) {
    if (!session || !session->lesson) return;
    const auto& names = builtin_lesson_names();
    if (std::find(names.begin(), names.end(), session->lesson->lesson) != names.end()) return;
    // A file opened from the student's own disk (Open lesson...) is no file of the site's.
    if (!site_lesson_path(session->lesson->lesson).refusal.empty()) return;
    session_lesson_ = session->lesson->lesson;
    session->lesson.reset();
}

void LessonSite::start(SiteHost host) {
    host_ = std::move(host);
    the_site = this;
    link_pending_ = js_site_read_link(static_cast<int>(kMaxStateFileBytes));
    const std::string asked = !asked_.empty() ? asked_ : session_lesson_;
    if (!asked.empty()) {
        const SiteLessonPath p = site_lesson_path(asked);
        if (!p.refusal.empty()) {
            errors_.push_back("Lesson not opened: " + p.refusal);
        } else {
            lesson_pending_ = true;
            fallback_builtin_ = p.builtin;
            host_.note("Opening " + p.path + "...");
            js_site_fetch(p.path.c_str(), static_cast<int>(kMaxStateFileBytes));
        }
    }
    if (!lesson_pending_ && !link_pending_ && !errors_.empty()) say();
    host_.redraw();
}

void LessonSite::lesson_fetched(const std::string& path, int http_status, const char* text, const std::string& error) {
    lesson_pending_ = false;
    if (text) {
        fetched_ = Fetched{path, text, false};
    } else if (!fallback_builtin_.empty() && (http_status == 404 || http_status == 0)) {
        fetched_ = Fetched{fallback_builtin_, "", true};  // not on the site: the built-in of that name
    } else {
        errors_.push_back("Lesson not opened: " + path + ": " + error);
    }
    finish();
}

void LessonSite::link_read(const char* text, const std::string& error, const std::string& step) {
    link_pending_ = false;
    if (text)
        link_ = Link{text, step};
    else {
        link_failed_ = true;
        errors_.push_back("Link not opened: the link: " + error);
    }
    finish();
}

std::optional<Scene> LessonSite::link_scene(Tutor fallback) {
    if (!link_) return std::nullopt;
    try {
        Scene s = scene_from_json(link_->text, "the link", fallback);
        host_.check_model(s);
        return s;
    } catch (const std::exception& e) {
        errors_.push_back(std::string("Link not opened: ") + e.what());
        return std::nullopt;
    }
}

bool LessonSite::link_step(int steps, int& step) {
    const std::string& s = link_ && !link_->step.empty() ? link_->step : asked_step_;
    if (s.empty()) return false;
    const std::string legal = "legal: 1.." + std::to_string(steps);
    char* end = nullptr;
    const long n = std::strtol(s.c_str(), &end, 10);
    if (!end || *end || n < 1 || n > steps) {
 errors_.push_back("Step not opened: step=" + s.substr(0, 20) + " is not a step of the lesson; " + legal);
        return false;
    }
    step = static_cast<int>(n);
    return true;
}

void LessonSite::finish() {
    if (lesson_pending_ || link_pending_) return;
    if (!(fetched_ && open_lesson(*fetched_)) && link_) {
        // A state alone: it opens into the tutor it names, as an opened state file does.
        Session ses = host_.session();
        if (std::optional<Scene> s = link_scene(ses.active)) {
            ses.lesson.reset();
            ses.scenes[static_cast<size_t>(s->tutor)] = *s;
            ses.active = s->tutor;
            host_.apply_session(ses, "open a link");
            note_ = std::string("Opened the link's state into ") + tutor_name(s->tutor) + " (Ctrl+Z: undo)";
        }
    }
    if (link_ || link_failed_) js_site_drop_link();
    link_.reset();
    fetched_.reset();
    say();
}

void LessonSite::say() {
    if (!errors_.empty()) {
        std::string all;
        for (const std::string& e : errors_) all += (all.empty() ? "" : "; ") + e;
        host_.status(all);
    } else if (!note_.empty()) {
        host_.note(note_);
    }
    errors_.clear();
    note_.clear();
    host_.redraw();
}

bool LessonSite::open_lesson(const Fetched& f) {
    const std::string& source = f.source;
    Lesson lesson;
    try {
        if (f.builtin) {
            lesson = load_lesson(source);
        } else {
            lesson = parse_lesson(f.text, source);
            // Where the panel reads it again (LessonPanel::restore): the page's memory.
            std::filesystem::create_directories(std::filesystem::path(source).parent_path());
            std::ofstream(source, std::ios::binary) << f.text;
        }
    } catch (const std::exception& e) {
        errors_.push_back(std::string("Lesson not opened: ") + e.what());
        return false;
    }
    const int n = static_cast<int>(lesson.steps.size());
    std::optional<LessonProgress> kept = fresh_ ? std::nullopt : stored_progress(source, lesson.title);
    LessonProgress p = kept.value_or(LessonProgress{});
    p.lesson = source;
    int step = 0;
    const bool step_asked = link_step(n, step);
    if (step_asked) p.step = step;
    p.step = std::clamp(p.step, 1, n);
    std::string how = kept ? "where you left off" : "from the start";
    if (link_) {
        const Scene& start = lesson.steps[static_cast<size_t>(p.step - 1)].state;
        if (std::optional<Scene> s = link_scene(start.tutor)) {
            p.states[p.step] = *s;  // the step's free parameters from the link
            how = "the link's state";
        }
    }
    ui::LessonPanel& panel = host_.lessons();
    if (!panel.restore(p)) return false;  // the panel said why
    panel.panel_open = true;
    note_ = "Opened " + source + ": " + lesson.title + ", step " + std::to_string(panel.step()) + " of " +
            std::to_string(n) + " (" + how + ")";
    return true;
}

std::optional<LessonProgress> LessonSite::stored_progress(const std::string& source, const std::string& title) {
    const std::string text = c_string(js_site_load(progress_key(source, title).c_str()));
    if (text.empty()) return std::nullopt;
    try {
        Session s = session_from_json(text, "the progress kept in this browser for " + source);
        return s.lesson;
    } catch (const std::exception& e) {
        errors_.push_back(std::string("The lesson's progress was not restored: ") + e.what());
        return std::nullopt;
    }
}

void LessonSite::after_frame() {
    if (!host_.lessons || lesson_pending_ || link_pending_) return;
    const ui::LessonPanel& panel = host_.lessons();
    if (!panel.is_open()) return;
    std::optional<LessonProgress> p = panel.progress();
    const std::string key = progress_key(panel.lesson()->source, panel.lesson()->title);
    if (p == seen_ && key == seen_key_) return;
    if (timer_ && key != seen_key_) write_progress();  // the last lesson's change first
    seen_ = std::move(p);
    seen_key_ = key;
    if (seen_ == written_) return;
    if (timer_) emscripten_clear_timeout(timer_);
    timer_ = emscripten_set_timeout([](void*) { if (the_site) the_site->write_progress(); }, kProgressDelayMs, nullptr);
}

void LessonSite::flush() {
    after_frame();
    if (timer_) write_progress();
}

void LessonSite::write_progress() {
    if (timer_) emscripten_clear_timeout(timer_);
    timer_ = 0;
    if (!seen_ || seen_ == written_) return;
    const std::string error = c_string(js_site_store(seen_key_.c_str(), progress_json(*seen_).c_str()));
    if (error.empty()) {
        written_ = seen_;
        storage_failed_ = false;
        return;
    }
    if (!storage_failed_)
        host_.status("This browser did not keep the lesson's progress (" + error +
                     "): it stays while the page is open; Save answers keeps it in a file");
    storage_failed_ = true;
    host_.redraw();
}

void LessonSite::copy_link() {
    const ui::LessonPanel& panel = host_.lessons();
    std::string lesson, step;
    if (panel.is_open()) {
        const std::string& src = panel.lesson()->source;
        const auto& names = builtin_lesson_names();
        const bool builtin = std::find(names.begin(), names.end(), src) != names.end();
        if (builtin || site_lesson_path(src).refusal.empty()) {
            lesson = src;
            step = std::to_string(panel.step());
        }
    }
    const Session ses = host_.session();
    js_site_copy_link(lesson.c_str(), step.c_str(), scene_to_json(ses.scenes[static_cast<size_t>(ses.active)]).c_str());
}

void LessonSite::link_copied(const std::string& url, bool to_clipboard) {
    const std::string size = " (" + std::to_string(url.size()) + " characters)";
    if (to_clipboard)
        host_.note("Copied a link to this state" + size + ": opening it shows this state on this step");
    else
        host_.note("The browser keeps the clipboard closed: the link" + size + " is shown above, selected, to copy");
    host_.redraw();
}

}  // namespace gt::web

// ---- what the browser calls back -----------------------------------------------------------

extern "C" {

EMSCRIPTEN_KEEPALIVE void gltutor_site_lesson(const char* path, int http_status, const char* text, const char* error) {
    if (gt::web::the_site) gt::web::the_site->lesson_fetched(path, http_status, text, error);
}

EMSCRIPTEN_KEEPALIVE void gltutor_site_link(const char* text, const char* error, const char* step) {
    if (gt::web::the_site) gt::web::the_site->link_read(text, error, step);
}

EMSCRIPTEN_KEEPALIVE void gltutor_site_link_copied(const char* url, int to_clipboard) {
    if (gt::web::the_site) gt::web::the_site->link_copied(url, to_clipboard != 0);
}

// Export > Copy link, for the page's tests (the menu item runs the same).
EMSCRIPTEN_KEEPALIVE void gltutor_copy_link() {
    if (gt::web::the_site) gt::web::the_site->copy_link();
}

}  // extern "C"
