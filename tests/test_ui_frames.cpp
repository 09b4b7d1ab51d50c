// test_ui_frames.cpp: the window draws only what changed (ui/frame/compositor.h, ui/frame/view_cache.h, TutorApp::frame).
// A cached view is bit for bit what a fresh render gives, after many random edits; a frame
// that would draw what is already there draws nothing; a frame where only the UI changed does
// not re-render the views; a window that appears is waited for (settling); and a press never
// turns the model, the world view or a number by the pointer's jump to it.
#include <gtest/gtest.h>

#include "core/state/state_json.h"

#include <cstdio>
#include <cstring>
#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>

#include "core/state/params.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

// Pixels of a layout rectangle that differ in any channel, alpha included.
int differing(const Image& a, const Image& b, const ui::Rect& r) {
    int n = 0;
    for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h) && y < a.height; ++y)
        for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w) && x < a.width; ++x)
            n += std::memcmp(a.at(x, y), b.at(x, y), 4) != 0;
    return n;
}

// An edit a student could make: a number, a switch or a choice of the table, anywhere in range.
void random_edit(Editor& ed, std::mt19937& rng) {
    static const std::vector<const ParamDesc*> editable = [] {
        std::vector<const ParamDesc*> v;
        for (const ParamDesc& p : param_table()) {
            // Not the tutor (it swaps defaults) nor the model (a reload is not an edit of the view).
            if (p.kind == ParamKind::String || p.kind == ParamKind::Int || p.path == "tutor") continue;
            v.push_back(&p);
        }
        return v;
    }();
    const ParamDesc& p = *editable[std::uniform_int_distribution<size_t>(0, editable.size() - 1)(rng)];
    const int component = std::uniform_int_distribution<int>(0, std::max(p.count, 1) - 1)(rng);
    float value;
    if (p.kind == ParamKind::Bool) {
        value = static_cast<float>(rng() % 2);
    } else if (p.kind == ParamKind::Choice) {
        value = static_cast<float>(rng() % p.choices.size());
    } else {
        // Finite, within a sensible part of unbounded ranges (attenuation >= 0).
        const float hi = std::min(p.max, p.min + 8.0f);
        value = std::uniform_real_distribution<float>(p.min, hi)(rng);
    }
    ed.set(p, component, value);
}

}  // namespace

TEST(UiFrames, ACachedViewIsExactlyAFreshRenderAfterRandomEdits) {
    UiHarness ui(1024, 700);
    std::mt19937 rng(20261216);
    int compared = 0, reused_frames = 0;
    for (int edit = 0; edit < 50; ++edit) {
        random_edit(ui.app().active().editor, rng);
        if (edit % 10 == 9) ui.app().active().world_camera.yaw += 17;  // an orbit of the world view
        if (edit % 10 == 4) ui.app().set_tutor(edit % 20 == 4 ? Tutor::LightPosition : Tutor::LightMaterial);
        ui.frames(2);  // rendered, then rendered again and kept
        const ui::ViewCache& sc = ui.app().view_cache(false);
        const ui::ViewCache& wc = ui.app().view_cache(true);
        const int reuses0 = sc.reuses + wc.reuses, renders0 = sc.renders + wc.renders;
        ui.frames(1);
        const Image cached = ui.pixels();
        ASSERT_EQ(sc.reuses + wc.reuses, reuses0 + 2) << "edit " << edit << ": both views from the cache";
        ASSERT_EQ(sc.renders + wc.renders, renders0) << "edit " << edit << ": nothing re-rendered";
        ++reused_frames;
        ui.app().invalidate_view_cache();
        ui.frames(1);
        ASSERT_EQ(sc.reuses + wc.reuses, reuses0 + 2) << "edit " << edit << ": a fresh render";
        const Image fresh = ui.pixels();
        for (const ui::Rect& r : {ui.app().layout().screen, ui.app().layout().world}) {
            EXPECT_EQ(differing(cached, fresh, r), 0)
                << "edit " << edit << ": the cached view differs from a fresh render in " << r.w << "x" << r.h;
            ++compared;
        }
    }
    EXPECT_EQ(compared, 100);
    EXPECT_EQ(reused_frames, 50);
}

TEST(UiFrames, AFrameThatChangesNothingDrawsNothing) {
    ui::AppOptions opt;
    opt.skip_unchanged_frames = true;
    UiHarness ui(1280, 800, opt);
    ui.frames(70);  // settled: the start-up frames and any highlight are over
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60;
    EXPECT_FALSE(ui.app().settling());
    EXPECT_FALSE(ui.app().animating());
    EXPECT_FALSE(ui.app().frame(1280, 800)) << "nothing changed: nothing drawn";
    const int drawn = ui.app().frames_drawn();

    // A hover over a number: only the UI changes (its help line, the hover box). The views
    // are on screen but not kept yet (the frame after the one that drew them drew nothing, so
    // they were rendered once): the first frame that must draw renders them again and keeps
    // them; from then on a hover composites them.
    const ui::SpanHit& kd = ui.span("material.front.diffuse", 0);
    const ui::SpanHit& ks = ui.span("material.front.specular", 0);
    io.MousePos = UiHarness::centre(kd.rect);
    const ui::ViewCache& sc = ui.app().view_cache(false);
    const ui::ViewCache& wc = ui.app().view_cache(true);
    const int stored = sc.renders + wc.renders;
    EXPECT_TRUE(ui.app().frame(1280, 800)) << "the hover is drawn";
    EXPECT_EQ(ui.app().frames_drawn(), drawn + 1);
    EXPECT_NE(ui.app().command_window().help().find("diffuse"), std::string::npos);
    EXPECT_EQ(sc.renders + wc.renders, stored + 2) << "the views are rendered again and kept";
    EXPECT_FALSE(ui.app().frame(1280, 800)) << "and then nothing more";
    const int renders = sc.renders + wc.renders;
    const int reuses = sc.reuses + wc.reuses;
    io.MousePos = UiHarness::centre(ks.rect);
    EXPECT_TRUE(ui.app().frame(1280, 800)) << "another hover is drawn";
    EXPECT_NE(ui.app().command_window().help().find("specular"), std::string::npos);
    EXPECT_EQ(sc.renders + wc.renders, renders) << "a hover does not re-render the views";
    EXPECT_EQ(sc.reuses + wc.reuses, reuses + 2) << "it composites them";
    EXPECT_FALSE(ui.app().frame(1280, 800)) << "and then nothing more";

    // A window that appears takes frames ImGui measures unseen: settling asks for them.
    ui.app().key(ui::Key::Help);
    int builds = 0;
    while (ui.app().settling() && builds < 20) {
        ui.app().frame(1280, 800);
        ++builds;
    }
    EXPECT_LT(builds, 20);
    const Image with_help = ui.pixels();
    ui.app().key(ui::Key::Help);
    for (int i = 0; i < 5; ++i) ui.app().frame(1280, 800);
    const Image without = ui.pixels();
    const ui::Rect middle{440, 300, 400, 200};
    EXPECT_GT(pixels_changed(with_help, without, middle), 1000) << "the shortcuts window was on screen";

    // An edit re-renders the views and lights its line; the fade then needs frames.
    ui.app().active().editor.set(*find_param("material.front.shininess"), 0, 90);
    EXPECT_TRUE(ui.app().frame(1280, 800));
    EXPECT_TRUE(ui.app().animating()) << "the changed line fades";
}

// The framebuffer keeps the last frame (a window on software GL presenting with
// glXCopySubBufferMESA; OSMesa here): each frame draws only what changed. Through a random
// session (edits, hovers, drags, pages, popups over the views, the other tutor, an orbit,
// lecture mode, a resize) the window stays bit for bit what drawing the same frame whole
// gives, and most frames draw a small part of it.
TEST(UiFrames, DrawingOnlyWhatChangedIsExactlyTheWholeFrame) {
    ui::AppOptions opt;
    opt.preserved_framebuffer = true;
    int w = 1024, h = 700;
    UiHarness ui(w, h, opt);
    ImGuiIO& io = ImGui::GetIO();
    std::mt19937 rng(20261216);
    const std::vector<ui::Key> pages = {ui::Key::M, ui::Key::L, ui::Key::S, ui::Key::C, ui::Key::V};
    auto any_span = [&]() -> const ui::SpanHit& {
        const auto& hits = ui.app().command_window().hits();
        return hits[std::uniform_int_distribution<size_t>(0, hits.size() - 1)(rng)];
    };
    int compared = 0, partial = 0;
    long long drawn = 0, total = 0;
    for (int step = 0; step < 160; ++step) {
        const int what = static_cast<int>(rng() % 100);
        std::string did;
        if (what < 30) {
            random_edit(ui.app().active().editor, rng);
            did = "an edit";
        } else if (what < 55) {
            io.MousePos = UiHarness::centre(any_span().rect);
            did = "a hover";
        } else if (what < 65) {
            const ui::SpanHit& sp = any_span();
            if (!sp.is_bool) ui.drag(UiHarness::centre(sp.rect), static_cast<float>(rng() % 30) - 15, 0, 3);
            did = "a drag of " + sp.param_path;
        } else if (what < 72) {
            ui.app().key(pages[rng() % pages.size()]);
            did = "a page";
        } else if (what < 78) {
            ui.app().key(ui::Key::Help);  // the shortcuts window over the views, or gone again
            did = "F1";
        } else if (what < 83) {
            did = "no colour on this page";
            for (const ui::SpanHit& sp : ui.app().command_window().hits())
                if (sp.param_path.find("diffuse") != std::string::npos) {
                    ui.click(UiHarness::centre(sp.rect), 1);  // a right-click: the colour picker
                    did = "a colour picker";
                    break;
                }
        } else if (what < 86) {
            ui.app().key(ui::Key::Escape);
            did = "Esc";
        } else if (what < 90) {
            ui.app().set_tutor(ui.app().tutor() == Tutor::LightMaterial ? Tutor::LightPosition : Tutor::LightMaterial);
            did = "the other tutor";
        } else if (what < 95) {
            ui.app().active().world_camera.yaw += 23;
            did = "an orbit";
        } else if (what < 98) {
            ui.app().set_lecture(!ui.app().lecture());
            did = "lecture mode";
        } else {
            w = w == 1024 ? 900 : 1024;
            ui.resize(w, h);
            did = "a resize";
        }
        ui.frames(1 + static_cast<int>(rng() % 3));
        for (const Viewport& r : ui.app().damage()) drawn += static_cast<long long>(r.width) * r.height;
        total += static_cast<long long>(w) * h;
        if (ui.app().damage().size() != 1 || ui.app().damage()[0].width != w || ui.app().damage()[0].height != h)
            ++partial;
        if (step % 3 != 2) continue;  // between comparisons, pictures are kept and composited
        const Image part = ui.pixels();
        ui.app().redraw_whole();
        const Image whole = ui.pixels();
        ASSERT_EQ(differing(part, whole, ui::Rect{0, 0, static_cast<float>(w), static_cast<float>(h)}), 0)
            << "step " << step << ", after " << did;
        ++compared;
    }
    const int parts = nlohmann::json::parse(ui.app().layout_json())["view_parts"];
    std::printf("partial frames: %d of 160 steps; pixels drawn: %.1f%% of the frames' pixels; views drawn in "
                "part: %d\n",
                partial, 100.0 * static_cast<double>(drawn) / static_cast<double>(total), parts);
    EXPECT_EQ(compared, 53);
    EXPECT_GT(parts, 10) << "edits of the lighting drew only the changed part of a view";
    EXPECT_GT(partial, 100) << "most frames drew a part of the window";
    EXPECT_LT(drawn, total / 3) << "and all of them together less than a third of its pixels";
}

// Dragging a light changes only the lighting of the model and the light's marker: each frame
// of the drag draws the parts of the two views around them, not all of them, and what is then
// on screen is what a whole frame draws.
TEST(UiFrames, ALightDragDrawsOnlyTheChangedPartsOfTheViews) {
    ui::AppOptions opt;
    opt.preserved_framebuffer = true;
    const int w = 1280, h = 800;
    UiHarness ui(w, h, opt);
    ui.frames(3);
    auto parts = [&] { return nlohmann::json::parse(ui.app().layout_json())["view_parts"].get<int>(); };
    // The pixels of a view (a top-left rectangle) in this frame's damage (GL rectangles).
    auto drawn_in = [&](const ui::Rect& view) {
        const int vx0 = static_cast<int>(view.x), vx1 = static_cast<int>(view.x + view.w);
        const int vy0 = h - static_cast<int>(view.y + view.h), vy1 = h - static_cast<int>(view.y);
        long long n = 0;
        for (const Viewport& r : ui.app().damage()) {
            const int ix = std::min(r.x + r.width, vx1) - std::max(r.x, vx0);
            const int iy = std::min(r.y + r.height, vy1) - std::max(r.y, vy0);
            if (ix > 0 && iy > 0) n += static_cast<long long>(ix) * iy;
        }
        return n;
    };
    const ui::Layout lay = ui.app().layout();
    const ImVec2 at = UiHarness::centre(ui.span("lights[0].position", 0).rect);
    const float x0 = ui.scene().lights[0].position[0];
    ui.frames(20);
    ui.move(at);
    ui.button(true);
    int in_parts = 0;
    for (int i = 1; i <= 8; ++i) {
        const int before = parts();
        ui.move(ImVec2(at.x + 5.0f * static_cast<float>(i), at.y));
        if (parts() != before + 2) continue;
        ++in_parts;
        for (const ui::Rect& view : {lay.screen, lay.world}) {
            EXPECT_GT(drawn_in(view), 0) << "move " << i;
            EXPECT_LT(drawn_in(view), static_cast<long long>(view.w * view.h) / 2) << "move " << i;
        }
    }
    ui.button(false);
    EXPECT_NE(ui.scene().lights[0].position[0], x0) << "the drag moved the light";
    EXPECT_GE(in_parts, 6) << "frames of the drag drew only the changed parts of both views";
    const Image part = ui.pixels();
    ui.app().redraw_whole();
    EXPECT_EQ(differing(part, ui.pixels(), ui::Rect{0, 0, static_cast<float>(w), static_cast<float>(h)}), 0);
}

// The pointer jumps to the screen view and presses at once (a tap, a pen, a presenter's
// remote): the model does not turn. A real drag still turns it.
TEST(UiPointer, ATapNeverTurnsTheModelOrbitsOrDragsANumber) {
    UiHarness ui(1280, 800);
    ImGuiIO& io = ImGui::GetIO();
    const ui::Layout lay = ui.app().layout();
    auto tap = [&](ImVec2 from, ImVec2 at) {
        ui.move(from);
        ui.frames(20);  // not a double-click
        io.MousePos = at;
        io.MouseDown[0] = true;  // the jump and the press in one frame
        ui.frames();
        ui.button(false);
        ui.frames(2);
    };
    const ImVec2 screen = UiHarness::centre(lay.screen), world = UiHarness::centre(lay.world);
    tap(world, screen);
    EXPECT_EQ(ui.scene().rotation[0], 0);
    EXPECT_EQ(ui.scene().rotation[1], 0);
    const WorldCamera cam = ui.app().active().world_camera;
    tap(screen, world);
    EXPECT_TRUE(ui.app().active().world_camera == cam) << "the world view did not orbit";
    const float kd = ui.scene().front.diffuse[0];
    tap(world, UiHarness::centre(ui.span("material.front.diffuse", 0).rect));
    EXPECT_EQ(ui.scene().front.diffuse[0], kd) << "the number did not move";

    ui.drag(UiHarness::centre(lay.screen), 40, 0);
    EXPECT_NE(ui.scene().rotation[1], 0) << "a drag turns the model";
    ui.drag(UiHarness::centre(lay.world), 40, 0);
    EXPECT_FALSE(ui.app().active().world_camera == cam) << "a drag orbits";
}

// Every menu stays reachable however small the window: what does not fit folds into "More".
TEST(UiMenus, EveryMenuIsReachableInASmallWindow) {
    const std::vector<std::string> all = {"File", "Edit",   "Export", "Page", "Material",
                                          "Model", "Lights", "Lecture", "View", "Help"};
    struct Case {
        int w, h;
        bool lecture;
    };
    for (const Case c : {Case{587, 587, false}, Case{880, 587, false}, Case{587, 587, true}, Case{1280, 800, true}}) {
        ui::AppOptions opt;
        opt.lecture = c.lecture;
        UiHarness ui(c.w, c.h, opt);
        ui.frames(2);
        auto menus = [&] { return nlohmann::json::parse(ui.app().layout_json())["menus"]; };
        auto find = [&](const nlohmann::json& ms, const std::string& label) {
            for (const auto& m : ms)
                if (m["label"] == label) return m;
            return nlohmann::json();
        };
        const std::string where = std::to_string(c.w) + "x" + std::to_string(c.h) + (c.lecture ? " lecture" : "");
        nlohmann::json ms = menus();
        bool folded_any = false;
        for (const std::string& label : all) {
            const nlohmann::json m = find(ms, label);
            ASSERT_FALSE(m.is_null()) << where << ": " << label << " missing";
            if (m["folded"]) {
                folded_any = true;
                continue;
            }
            const auto r = m["rect"];
            EXPECT_GE(r[0].get<float>(), 0) << where << " " << label;
            EXPECT_LE(r[0].get<float>() + r[2].get<float>(), static_cast<float>(c.w)) << where << " " << label;
        }
        const nlohmann::json more = find(ms, "More");
        EXPECT_EQ(folded_any, !more.is_null()) << where;
        if (!folded_any) continue;
        EXPECT_LE(more["rect"][0].get<float>() + more["rect"][2].get<float>(), static_cast<float>(c.w)) << where;
        // Open "More", then each folded menu opens from it.
        ui.click(ImVec2(more["rect"][0].get<float>() + 5, more["rect"][1].get<float>() + 5));
        ui.frames(2);
        ms = menus();
        ASSERT_TRUE(find(ms, "More")["open"].get<bool>()) << where << ms.dump();
        for (const std::string& label : all) {
            nlohmann::json m = find(ms, label);
            if (!m["folded"]) continue;
            const auto r = m["rect"];
            ASSERT_GT(r[2].get<float>(), 0) << where << " " << label << " listed in More";
            EXPECT_LE(r[0].get<float>() + r[2].get<float>(), static_cast<float>(c.w)) << where << " " << label;
            EXPECT_LE(r[1].get<float>() + r[3].get<float>(), static_cast<float>(c.h)) << where << " " << label;
            ui.move(ImVec2(r[0].get<float>() + 8, r[1].get<float>() + r[3].get<float>() / 2));
            ui.frames(3);
            EXPECT_TRUE(find(menus(), label)["open"].get<bool>()) << where << ": hovering " << label << " opens it";
        }
    }
}

// A frame leaves nothing of the frame before it: after a page change moves the command
// window, the window's pixels are those of a tutor that opened on that page. (The world view
// once left the scissor test on, and the next frame's full clear then cleared only its box:
// the old views and text showed through the new command window.)
TEST(UiFrames, APageChangeLeavesNoTraceOfTheLayoutBefore) {
    Image switched, direct;
    ui::AppOptions opt;
    opt.skip_unchanged_frames = true;  // as the window: the last frame drawn stays on screen
    {
        UiHarness ui(1280, 800, opt);
        ui.frames(4);
        ui.app().key(ui::Key::C);
        ui.frames(6);
        switched = ui.pixels();
    }
    {
        ui::AppOptions on_all_code = opt;
        on_all_code.session = Session{};
        on_all_code.session->pages[0] = "all_code";
        UiHarness ui(1280, 800, on_all_code);
        ASSERT_EQ(ui.app().active().page, ui::Page::AllCode);
        ui.frames(6);
        direct = ui.pixels();
    }
    ASSERT_EQ(switched.rgba.size(), direct.rgba.size());
    long differ = 0;
    for (size_t i = 0; i < switched.rgba.size(); ++i) differ += switched.rgba[i] != direct.rgba[i];
    EXPECT_EQ(differ, 0) << "bytes that differ between switching to All code and opening on it";
}
