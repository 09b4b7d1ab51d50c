// layout_json.cpp: see layout_json.h.
#include "layout_json.h"

#include <imgui.h>

#include <nlohmann/json.hpp>

#include "ui/shell/keyboard_walk.h"
#include "ui/tutor_app.h"

namespace gt::ui {

namespace {

nlohmann::json rect_json(const Rect& r) { return {r.x, r.y, r.w, r.h}; }

}  // namespace

std::string layout_json(const TutorApp& app) {
    using nlohmann::json;
    const ImGuiIO& io = ImGui::GetIO();
    const Layout& layout = app.layout();
    json j;
    const FrameCounters& counters = app.compositor().counters();
    j["frame"] = counters.frames_drawn;
    j["view_renders"] = counters.view_renders;
    j["partial_frames"] = counters.partial_frames;
    j["view_parts"] = counters.view_parts;
    j["dragging"] = app.command_window().dragging();
    // The model or lesson file being read off the UI thread (ui/shell/background_loads.h):
    // null when none; else its name, its progress and the progress bar's Cancel button.
    if (const BackgroundLoads& loads = app.loads(); loads.busy())
        j["loading"] = {{"what", loads.what()},
                        {"fraction", loads.fraction()},
                        {"overlay", rect_json(app.progress_overlay().rect())},
                        {"cancel", rect_json(app.progress_overlay().cancel_rect())}};
    else
        j["loading"] = nullptr;
    j["model"] = app.active().scene().model.name;
    j["tutor"] = tutor_name(app.tutor());
    const TutorState& ts = app.active();
    j["page"] = page_title(ts.page);
    j["screen_pipeline"] = app.screen_by_gl33() ? "gl33" : "fixed";
    j["lecture"] = app.lecture();
    j["content_scale"] = app.content_scale();
    j["window"] = {io.DisplaySize.x, io.DisplaySize.y};
    j["menu"] = rect_json(layout.menu);
    j["screen"] = rect_json(layout.screen);
    j["world"] = rect_json(layout.world);
    j["command"] = rect_json(layout.command);
    j["command_below"] = layout.command_below;
    j["stacked"] = layout.stacked;
    const CodeStyle st = app.code_style(layout.code_scale);
    j["code_font_px"] = st.font_px;
    j["code_line_height"] = st.line_height;
    j["monospaced_ttf"] = app.fonts().monospaced_ttf;
    j["tabs"] = {{"lightmaterial", rect_json(app.menu_bar().tutor_tab(0))},
                 {"lightposition", rect_json(app.menu_bar().tutor_tab(1))}};
    json page_tabs = json::array();
    for (const CommandPanel::PageTab& t : app.command_panel().page_tabs())
        page_tabs.push_back({{"label", t.label}, {"rect", rect_json(t.rect)}, {"folded", t.folded}});
    j["page_tabs"] = page_tabs;
    json spans = json::array();
    for (const SpanHit& h : app.command_window().hits())
        spans.push_back({{"path", h.param_path}, {"component", h.component}, {"bool", h.is_bool},
                         {"text", h.text}, {"rect", rect_json(h.rect)}, {"locked", h.locked}, {"free", h.free_mark}});
    j["spans"] = spans;
    j["code"] = app.command_panel().shown().text;
    j["help"] = app.command_window().help();
    j["error"] = app.command_window().error();
    j["undo_depth"] = ts.editor.undo_depth();
    j["light"] = ts.light;
    j["world_camera"] = {{"yaw", ts.world_camera.yaw}, {"pitch", ts.world_camera.pitch}, {"distance", ts.world_camera.distance}};
    j["picking_colour"] = app.command_window().picking_colour();
    j["lecture_panel"] = rect_json(app.lecture_panel().panel_rect());
    j["shader_window"] = rect_json(app.lecture_panel().shader_rect());
    j["inspector"] = rect_json(app.inspector().panel_rect());
    j["dialog"] = app.dialog_name();
    j["status"] = app.status();
    j["status_is_error"] = app.status_is_error();
    j["session_path"] = app.session_path();
    j["line_highlights"] = app.command_window().line_highlights();
    json menus = json::array();
    for (const MenuBar::MenuRect& m : app.menu_bar().menus())
        menus.push_back({{"label", m.label}, {"rect", rect_json(m.rect)}, {"folded", m.folded}, {"open", m.open},
                         {"nav", m.nav}});
    j["menus"] = menus;
    // The items of the menus open, each a row of the table of actions (its name) or a list's.
    json menu_items = json::array();
    for (const MenuItemDrawn& it : app.menu_bar().items()) {
        const Action* row = it.action ? find_action(*it.action) : nullptr;
        menu_items.push_back({{"menu", it.menu}, {"label", it.label}, {"shortcut", it.shortcut},
                              {"action", row ? row->name : ""}, {"enabled", it.enabled}, {"checked", it.checked},
                              {"rect", rect_json(it.rect)}});
    }
    j["menu_items"] = menu_items;
    j["menu_keyboard"] = app.menu_bar().keyboard_nav();  // F10 or Alt: the keyboard walks the bar
    j["keyboard_panel"] = app.keyboard_walk().panel();  // Tab past the code: a panel's buttons
    // The number (switch, swatch) the keyboard has in the code, as its span names it.
    if (const CommandWindow::FocusTarget* f = app.command_window().focused()) {
        static const char* kinds[] = {"none", "number", "toggle", "swatch"};
        j["focus"] = {{"path", f->path}, {"component", f->component}, {"kind", kinds[static_cast<int>(f->kind)]},
                      {"rect", rect_json(f->rect)}};
    } else {
        j["focus"] = nullptr;
    }
    j["builds"] = app.frames_built();
    if (ts.page == Page::Shader) {
        // The Shader page: its controls, the GLSL literals and swatches it drew, its messages.
        const ShaderPage& sp = ts.shader_page;
        nlohmann::json sh;
        sh["numbers_mode"] = sp.numbers_mode();
        sh["tab"] = stage_name(sp.tab());
        sh["pending"] = sp.pending();
        sh["last_good"] = sp.drawing_last_good();
        sh["editor"] = rect_json(sp.editor_rect());
        for (const auto& [label, r] : sp.controls()) sh["controls"][label] = rect_json(r);
        auto hits = [](const std::vector<ShaderPage::LiteralHit>& v) {
            nlohmann::json a = nlohmann::json::array();
            for (const auto& h : v) a.push_back({{"rect", rect_json(h.rect)}, {"line", h.line}, {"text", h.text}});
            return a;
        };
        sh["literals"] = hits(sp.literal_hits());
        sh["swatches"] = hits(sp.swatch_hits());
        nlohmann::json d = nlohmann::json::array();
        for (const GlslDiagnostic& g : sp.diagnostics())
            d.push_back({{"stage", stage_name(g.stage)}, {"line", g.line}, {"message", g.message}});
        sh["diagnostics"] = d;
        j["shader_page"] = sh;
    }
    if (const LessonPanel& lp = app.lesson_panel(); lp.is_open()) {  // the lesson's step, score and widgets
        json items = json::object();
        for (const auto& [id, r] : lp.items()) items[id] = rect_json(r);
        j["lesson"] = {{"step", lp.step()}, {"steps", lp.steps()}, {"panel", rect_json(lp.panel_rect())},
                       {"items", items}, {"verdict", lp.verdict()}, {"live_scores", lp.live_scores()},
                       {"passed", lp.last_check() && lp.last_check()->passed},
                       {"lesson_title", lp.lesson()->title}, {"source", lp.lesson()->source},
                       {"steps_passed", lp.passed_steps()}};
        if (lp.live_mean()) j["lesson"]["live_mean"] = *lp.live_mean();
        if (const std::optional<StepScore>& c = lp.last_check()) {  // what Check said, as numbers
            j["lesson"]["check_mean"] = c->mean;
            j["lesson"]["check_term"] = c->diagnosis.term ? term_name(*c->diagnosis.term) : "";
        }
        if (const LessonStep* st = lp.current()) {
            j["lesson"]["title"] = st->title;
            j["lesson"]["pass"] = st->pass;
            json hints = json::array();  // the hints shown so far
            for (int h = 0; h < lp.hints_shown() && h < static_cast<int>(st->hints.size()); ++h)
                hints.push_back(st->hints[static_cast<size_t>(h)]);
            j["lesson"]["hints"] = hints;
        }
    }
    if (const AuthoringPanel& ap = app.authoring_panel(); ap.active()) {  // a lesson being written
        const LessonDraft& d = ap.authoring()->draft();
        json items = json::object();
        for (const auto& [id, r] : ap.items()) items[id] = rect_json(r);
        json steps = json::array();
        for (const DraftStep& st : d.steps)
            steps.push_back({{"title", st.title}, {"exercise", st.target.has_value()}, {"free", st.free}, {"pass", st.pass}});
        json problems = json::array();
        for (const AuthoringProblem& p : ap.problems())
            problems.push_back({{"step", p.step}, {"error", p.level == ProblemLevel::Error}, {"what", p.what}});
        j["authoring"] = {{"shown", ap.shown()}, {"trying", ap.trying()}, {"title", d.title}, {"path", d.path},
                          {"selected", d.selected}, {"steps", steps}, {"items", items}, {"problems", problems},
                          {"panel", rect_json(ap.panel_rect())}, {"picture_renders", ap.pictures().renders()},
                          {"measures", ap.measure_count()}};
        if (ap.advice()) j["authoring"]["suggested"] = ap.advice()->suggested;
    }
    j["text_input"] = io.WantTextInput;  // a text field has the keyboard
    return j.dump();
}

}  // namespace gt::ui
