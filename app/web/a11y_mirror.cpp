// a11y_mirror.cpp: the page's accessible mirror (see a11y_mirror.h): the mirror built after
// each frame from the app (ui/a11y/mirror_model.h), the changes put into the DOM by the script
// below, and the functions the mirror's elements call back.
#include "app/web/a11y_mirror.h"

#include <emscripten.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ui/a11y/mirror_model.h"
#include "ui/pages.h"
#include "ui/tutor_app.h"

// ---- the browser's side ----------------------------------------------------------------------

// Puts a patch into #gltutor-mirror: {"items": [...]} (the whole list, when its order changed:
// elements are kept by key and reused), {"changed": [...]} (only those), "status", "score",
// "verdict" (the live region) and "canvas" (its text alternative) when they changed.
EM_JS(void, js_mirror_apply, (const char* json), {
    const root = document.getElementById('gltutor-mirror');
    if (!root) return;
    const patch = JSON.parse(UTF8ToString(json));
    let m = Module.mirror;
    if (!m) {
        m = Module.mirror = {rows : new Map(), groups : new Map(), patches : 0, touched : 0, next : 0};
        const h = document.createElement('h2');
        h.textContent = 'gltutor: the code and the actions';
        const live = document.createElement('div');
        live.id = 'gltutor-live';
        live.setAttribute('role', 'status');
        live.setAttribute('aria-live', 'polite');
        m.live = {};
        for (const k of ['status', 'score', 'verdict']) {
            const p = document.createElement('p');
            p.className = 'gltutor-' + k;
            live.appendChild(p);
            m.live[k] = p;
        }
        const section = (title) => {
            const s = document.createElement('section');
            const t = document.createElement('h3');
            t.id = 'gltutor-m-' + title.toLowerCase();
            t.textContent = title;
            s.setAttribute('aria-labelledby', t.id);
            const body = document.createElement('div');
            s.append(t, body);
            root.appendChild(s);
            return body;
        };
        root.append(h, live);
        m.code = section('Code');
        m.actions = section('Actions');
        const call = (f, types, args) => {
            Module.ccall(f, null, types, args);
        };
        m.call = call;
        root.addEventListener('focusin', (e) => {
            const k = e.target.dataset && e.target.dataset.key;
            if (k && !k.startsWith('action:')) call('gltutor_a11y_focus', ['string'], [k]);
        });
        root.addEventListener('click', (e) => {
            const el = e.target.closest('[data-key]');
            if (!el || el.getAttribute('aria-disabled') === 'true') return;
            const k = el.dataset.key;
            if (el.dataset.role === 'switch') call('gltutor_a11y_step', ['string', 'number'], [k, 1]);
            if (el.dataset.role === 'button') call('gltutor_a11y_action', ['number'], [Number(k.slice(7))]);
        });
        root.addEventListener('change', (e) => {
            const el = e.target;
            if (el.dataset.role !== 'choice') return;
            if (el.getAttribute('aria-disabled') === 'true') {
                el.selectedIndex = Number(el.dataset.value);
                return;
            }
            call('gltutor_a11y_choose', ['string', 'number'], [el.dataset.key, el.selectedIndex]);
        });
        root.addEventListener('input', (e) => {
            if (e.target.dataset.role === 'number') e.target.dataset.dirty = '1';
        });
        // The keys of a number (the page sends every key pressed in the mirror here, and not
        // to the canvas): Up/Down a step (Shift: a tenth), PageUp/PageDown ten, Enter sets what
        // was typed, Esc takes it back.
        Module.mirrorKey = (e) => {
            const el = e.target;
            if (e.type !== 'keydown' || !el.dataset) return;
            if (e.key === 'Escape' && !(el.dataset.role === 'number' && el.dataset.dirty)) {
                document.getElementById('canvas').focus();  // back to the picture
                return;
            }
            if (el.dataset.role !== 'number') return;
            const steps = {ArrowUp : 1, ArrowDown : -1, PageUp : 10, PageDown : -10}[e.key];
            if (steps) {
                e.preventDefault();
                delete el.dataset.dirty;
                call('gltutor_a11y_step', ['string', 'number'], [el.dataset.key, e.shiftKey && Math.abs(steps) == 1 ? steps / 10 : steps]);
            } else if (e.key === 'Enter') {
                e.preventDefault();
                delete el.dataset.dirty;
                call('gltutor_a11y_type', ['string', 'string'], [el.dataset.key, el.value]);
                el.value = el.getAttribute('aria-valuetext');
            } else if (e.key === 'Escape') {
                delete el.dataset.dirty;
                el.value = el.getAttribute('aria-valuetext');
            }
        };
    }
    ++m.patches;
    const make = (it) => {
        const id = 'gltutor-m' + (m.next++);
        const row = document.createElement('div');
        row.className = 'gltutor-row';
        let ctl;
        if (it.r === 'number') {
            const label = document.createElement('label');
            label.htmlFor = id;
            ctl = document.createElement('input');
            ctl.type = 'text';
            ctl.setAttribute('role', 'spinbutton');
            ctl.setAttribute('inputmode', 'decimal');
            ctl.autocomplete = 'off';
            row.append(label, ctl);
        } else if (it.r === 'choice') {
            const label = document.createElement('label');
            label.htmlFor = id;
            ctl = document.createElement('select');
            row.append(label, ctl);
        } else {
            ctl = document.createElement('button');
            ctl.type = 'button';
            if (it.r === 'switch') ctl.setAttribute('role', 'switch');
            row.append(ctl);
        }
        ctl.id = id;
        ctl.dataset.key = it.k;
        ctl.dataset.role = it.r;
        const help = document.createElement('span');
        help.id = id + '-help';
        help.hidden = true;
        row.appendChild(help);
        ctl.setAttribute('aria-describedby', help.id);
        return {row, ctl, help, label : row.querySelector('label'), role : it.r};
    };
    const update = (e, it) => {
        ++m.touched;
        const c = e.ctl;
        if (e.help.textContent !== it.h) e.help.textContent = it.h;
        if (it.d)
            c.setAttribute('aria-disabled', 'true');
        else
            c.removeAttribute('aria-disabled');
        if (it.r === 'number') {
            e.label.textContent = it.n;
            c.setAttribute('aria-valuenow', String(it.v));
            c.setAttribute('aria-valuemin', String(it.min));
            if (it.max === null)
                c.removeAttribute('aria-valuemax');
            else
                c.setAttribute('aria-valuemax', String(it.max));
            c.setAttribute('aria-valuetext', it.t);
            c.dataset.step = String(it.s);
            c.readOnly = !!it.d;
            if (!(c.dataset.dirty && document.activeElement === c)) c.value = it.t;
        } else if (it.r === 'choice') {
            e.label.textContent = it.n;
            if (c.options.length !== it.c.length) {
                c.replaceChildren(...it.c.map((n) => {
                    const o = document.createElement('option');
                    o.textContent = n;
                    return o;
                }));
            }
            c.selectedIndex = it.v;
            c.dataset.value = String(it.v);
        } else if (it.r === 'switch') {
            c.textContent = it.n + ': ' + it.t;
            c.setAttribute('aria-checked', it.x ? 'true' : 'false');
        } else {
            c.textContent = it.n + (it.t ? " (" + it.t + ")" : "");
            if (it.p)
                c.setAttribute('aria-pressed', it.x ? 'true' : 'false');
            else
                c.removeAttribute('aria-pressed');
        }
    };
    if (patch.items) {
        const focused = document.activeElement && document.activeElement.dataset ? document.activeElement.dataset.key : null;
        const rows = new Map();
        const code = [];
        const groups = new Map();
        for (const it of patch.items) {
            let e = m.rows.get(it.k);
            if (!e || e.role !== it.r) e = make(it);
            rows.set(it.k, e);
            update(e, it);
            if (it.g === 'Code') {
                code.push(e.row);
            } else {
                if (!groups.has(it.g)) groups.set(it.g, []);
                groups.get(it.g).push(e.row);
            }
        }
        m.rows = rows;
        m.code.replaceChildren(...code);
        const blocks = [];
        for (const entry of groups) {  /* no destructuring: Debian's acorn optimiser mangles it */
            const g = entry[0], list = entry[1];
            let b = m.groups.get(g);
            if (!b) {
                b = document.createElement('div');
                b.setAttribute('role', 'group');
                const t = document.createElement('h4');
                t.id = 'gltutor-m-group-' + g.toLowerCase();
                t.textContent = g;
                b.setAttribute('aria-labelledby', t.id);
                b.title_ = t;
                m.groups.set(g, b);
            }
            b.replaceChildren(b.title_, ...list);
            blocks.push(b);
        }
        m.actions.replaceChildren(...blocks);
        const back = focused && m.rows.get(focused);
        if (back && document.activeElement !== back.ctl) back.ctl.focus();
    }
    for (const it of patch.changed || []) {
        const e = m.rows.get(it.k);
        if (e) update(e, it);
    }
    for (const k of ['status', 'score', 'verdict'])
        if (k in patch) m.live[k].textContent = patch[k];
    if ('canvas' in patch) {
        const canvas = document.getElementById('canvas');
        if (canvas) canvas.setAttribute('aria-label', patch.canvas);
    }
});

// ---- the mirror ------------------------------------------------------------------------------

namespace gt::web {
namespace {

struct PageMirror {
    ui::TutorApp* app = nullptr;
    void (*wake)() = nullptr;
    bool on = true;
    ui::Mirror last;
    bool first = true;
    std::string answer;          // a gltutor_a11y_* function's string
    std::vector<double> cost_ms;  // per update, the last few thousand
    int updates = 0, patches = 0;
};

PageMirror& mirror() {
    static PageMirror m;
    return m;
}

const char* role_name(ui::MirrorRole r) {
    switch (r) {
        case ui::MirrorRole::Number: return "number";
        case ui::MirrorRole::Switch: return "switch";
        case ui::MirrorRole::Choice: return "choice";
        case ui::MirrorRole::Button: return "button";
    }
    return "";
}

// A float in the seven digits it holds (0.8f is 0.8 on the page, not 0.800000011920929).
double decimal(float v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.7g", static_cast<double>(v));
    return std::strtod(b, nullptr);
}

nlohmann::json item_json(const ui::MirrorItem& it) {
    nlohmann::json j{{"k", it.key}, {"r", role_name(it.role)}, {"g", it.group}, {"n", it.name}, {"t", it.text},
                     {"h", it.help}, {"v", decimal(it.value)}, {"d", it.disabled}, {"x", it.checked}, {"p", it.checkable}};
    if (it.role == ui::MirrorRole::Number) {
        j["min"] = it.min;
        j["max"] = std::isfinite(it.max) ? nlohmann::json(it.max) : nlohmann::json();
        j["s"] = it.step;
    }
    if (it.role == ui::MirrorRole::Choice) j["c"] = it.choices;
    return j;
}

ui::Mirror build(ui::TutorApp& app) {
    ui::Mirror m;
    const ui::TutorState& ts = app.active();
    m.items = ui::code_items(app.command_window().hits(), ts.editor);
    {
        const ui::ActionContext c = app.action_context();
        std::vector<ui::MirrorItem> acts = ui::action_items(c);
        m.items.insert(m.items.end(), std::make_move_iterator(acts.begin()), std::make_move_iterator(acts.end()));
    }
    const ui::LessonPanel& lp = app.lesson_panel();
    m.text.status = !app.status().empty() ? app.status() : app.command_window().error();
    m.text.score = lp.in_exercise() ? lp.score_text() : "";
    m.text.verdict = lp.in_exercise() ? lp.verdict() : "";
    ui::Shown s;
    s.tutor = app.tutor();
    s.page = ui::page_title(ts.page);
    const std::string& model = ts.scene().model.name;
    s.model = model.substr(model.find_last_of('/') + 1);
    for (int i = 0; i < kMaxLights; ++i)
        if (ts.scene().lights[static_cast<size_t>(i)].enabled) s.lights_on.push_back(i);
    s.lecture = app.lecture();
    if (const Lesson* l = lp.lesson()) {
        s.lesson = l->title;
        s.step = lp.step();
        s.steps = lp.steps();
        s.step_title = lp.current() ? lp.current()->title : "";
        s.exercise = lp.in_exercise();
        s.score = m.text.score;
    }
    m.text.canvas = ui::describe_canvas(s);
    return m;
}

// The app's command window target that `key` names, or nullptr.
const ui::CommandWindow::FocusTarget* target(const std::string& key) {
    for (const ui::CommandWindow::FocusTarget& t : mirror().app->command_window().focus_targets())
        if (t.key == key) return &t;
    return nullptr;
}

void changed_scene() {
    PageMirror& m = mirror();
    m.app->more_frames();
    if (m.wake) m.wake();
}

}  // namespace

void attach_mirror(ui::TutorApp& app, void (*wake)()) {
    mirror().app = &app;
    mirror().wake = wake;
}

void update_mirror() {
    PageMirror& m = mirror();
    if (!m.app || !m.on) return;
    const double t0 = emscripten_get_now();
    ui::Mirror now = build(*m.app);
    const ui::MirrorDiff d = ui::diff(m.last, now);
    if (m.first || !d.empty()) {
        nlohmann::json patch = nlohmann::json::object();
        if (m.first || d.structure) {
            patch["items"] = nlohmann::json::array();
            for (const ui::MirrorItem& it : now.items) patch["items"].push_back(item_json(it));
        } else if (!d.changed.empty()) {
            patch["changed"] = nlohmann::json::array();
            for (size_t i : d.changed) patch["changed"].push_back(item_json(now.items[i]));
        }
        if (m.first || d.status) patch["status"] = now.text.status;
        if (m.first || d.live) {
            patch["score"] = now.text.score;
            patch["verdict"] = now.text.verdict;
        }
        if (m.first || d.canvas) patch["canvas"] = now.text.canvas;
        js_mirror_apply(patch.dump().c_str());
        ++m.patches;
        m.first = false;
    }
    m.last = std::move(now);
    ++m.updates;
    if (m.cost_ms.size() >= 4096) m.cost_ms.erase(m.cost_ms.begin(), m.cost_ms.begin() + 2048);
    m.cost_ms.push_back(emscripten_get_now() - t0);
}

}  // namespace gt::web

// ---- what the mirror's elements (and the tests) call ---------------------------------------

extern "C" {

// A number's element has the focus: so has the number in the code (its ring shows where).
EMSCRIPTEN_KEEPALIVE void gltutor_a11y_focus(const char* key) {
    if (gt::web::mirror().app->command_window().focus_key(key)) gt::web::changed_scene();
}

// Up/Down (steps +-1), Shift (+-0.1), PageUp/PageDown (+-10) on a number, or a switch's click
// (+1): the command window's keyboard step on it, one undo step.
EMSCRIPTEN_KEEPALIVE void gltutor_a11y_step(const char* key, float steps) {
    gt::ui::TutorApp& app = *gt::web::mirror().app;
    if (!app.command_window().focus_key(key)) return;
    app.command_window().step_focused(app.active().editor, steps);
    gt::web::changed_scene();
}

// A value typed into a number's element and Enter: as typed into the code.
EMSCRIPTEN_KEEPALIVE void gltutor_a11y_type(const char* key, const char* text) {
    gt::ui::TutorApp& app = *gt::web::mirror().app;
    const gt::ui::CommandWindow::FocusTarget* t = gt::web::target(key);
    const gt::ParamDesc* p = t ? gt::find_param(t->path) : nullptr;
    if (!p) return;
    app.command_window().focus_key(key);
    app.command_window().type_value(app.active().editor, *p, t->component, text);
    gt::web::changed_scene();
}

// A choice (GL_SMOOTH / GL_FLAT, ...) picked from its list: one undo step.
EMSCRIPTEN_KEEPALIVE void gltutor_a11y_choose(const char* key, int index) {
    gt::ui::TutorApp& app = *gt::web::mirror().app;
    const gt::ui::CommandWindow::FocusTarget* t = gt::web::target(key);
    const gt::ParamDesc* p = t ? gt::find_param(t->path) : nullptr;
    if (!p || p->kind != gt::ParamKind::Choice || index < 0 || index >= static_cast<int>(p->choices.size())) return;
    app.command_window().focus_key(key);
    gt::Editor& ed = app.active().editor;
    if (const auto why = ed.locked_reason(*p, t->component)) {
        app.set_status(*why);
    } else {
        ed.begin("choose " + t->path);
        ed.set(*p, t->component, static_cast<float>(index));
        ed.end();
    }
    gt::web::changed_scene();
}

// An action's button: the table's row runs, as its menu item or key runs it.
EMSCRIPTEN_KEEPALIVE void gltutor_a11y_action(int id) {
    gt::ui::TutorApp& app = *gt::web::mirror().app;
    const gt::ui::Action* a = gt::ui::find_action(static_cast<gt::ui::Key>(id));
    if (!a) return;
    gt::ui::ActionContext c = app.action_context();
    gt::ui::run(*a, c);
    gt::web::changed_scene();
}

// The mirror on (1) or off (0): the benchmark's two sides. Off, nothing is built or touched.
EMSCRIPTEN_KEEPALIVE void gltutor_a11y_enable(int on) {
    gt::web::mirror().on = on != 0;
    gt::web::mirror().first = true;
}

// The mirror's own cost: updates made, patches put into the page, and the median and 95th
// percentile of an update's time (build, compare, and the DOM's changes), in milliseconds.
EMSCRIPTEN_KEEPALIVE const char* gltutor_a11y_stats() {
    gt::web::PageMirror& m = gt::web::mirror();
    std::vector<double> c = m.cost_ms;
    std::sort(c.begin(), c.end());
    const auto at = [&](double q) { return c.empty() ? 0.0 : c[std::min(c.size() - 1, static_cast<size_t>(q * static_cast<double>(c.size())))]; };
    m.answer = nlohmann::json{{"updates", m.updates}, {"patches", m.patches}, {"p50_ms", at(0.5)}, {"p95_ms", at(0.95)}}.dump();
    m.cost_ms.clear();
    return m.answer.c_str();
}

}  // extern "C"
