// test_ui_escape_tabs.cpp: Esc closes the panel in front before it quits (inspector,
// shortcuts, lecture panel, shader window), and the page tabs of a narrow window fold into
// "More..." so that every page stays reachable. The whole window drawn offscreen (ui_harness.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "test_helpers.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

void open_inspector(UiHarness& ui) {
    ui::PanelContext pc = ui.app().panel_context();
    const ui::Rect r = ui.app().layout().screen;
    ui.app().inspector().inspect_at(pc, r.x + r.w / 2, r.y + r.h / 2);
    ui.frames(3);
}

int panels_open(ui::TutorApp& app) {
    return app.inspector().open() + app.shortcuts().open + app.lecture_panel().panel_open +
           app.lecture_panel().shader_open;
}

}  // namespace

TEST(UiEscape, WithTheInspectorOpenEscClosesItAndDoesNotQuit) {
    UiHarness ui(1280, 800);
    open_inspector(ui);
    ASSERT_TRUE(ui.app().inspector().open());
    ui.app().key(ui::Key::Escape);
    ui.frames(2);
    EXPECT_FALSE(ui.app().inspector().open());
    EXPECT_FALSE(ui.app().take_requests().quit);
    ui.app().key(ui::Key::Escape);  // nothing open: Esc quits
    EXPECT_TRUE(ui.app().take_requests().quit);
}

TEST(UiEscape, EachEscClosesThePanelInFrontThenQuits) {
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::LecturePanel);
    ui.frames(3);
    ui.app().key(ui::Key::Shader);
    ui.frames(3);
    open_inspector(ui);
    ui.app().key(ui::Key::Help);  // opened last: the shortcuts are in front
    ui.frames(3);
    ASSERT_EQ(panels_open(ui.app()), 4);
    ui.app().key(ui::Key::Escape);
    ui.frames(2);
    EXPECT_FALSE(ui.app().shortcuts().open) << "the window in front closes first";
    EXPECT_EQ(panels_open(ui.app()), 3);
    for (int left = 2; left >= 0; --left) {
        ui.app().key(ui::Key::Escape);
        ui.frames(2);
        EXPECT_EQ(panels_open(ui.app()), left) << "one panel per Esc";
        EXPECT_FALSE(ui.app().take_requests().quit);
    }
    ui.app().key(ui::Key::Escape);
    EXPECT_TRUE(ui.app().take_requests().quit);
}

TEST(UiEscape, AClickBringsAPanelToTheFrontAndEscClosesThatOne) {
    UiHarness ui(1280, 800);
    ui.app().key(ui::Key::LecturePanel);
    ui.frames(3);
    ui.app().key(ui::Key::Help);  // opened last: in front, until the click below
    ui.frames(3);
    ASSERT_TRUE(ui.app().shortcuts().open && ui.app().lecture_panel().panel_open);
    // A click on the lecture panel's title bar (not its close button).
    const ui::Rect lp = ui.app().lecture_panel().panel_rect();
    ASSERT_GT(lp.w, 0);
    ui.frames(20);
    ui.click(ImVec2(lp.x + lp.w / 2, lp.y + 6));
    ASSERT_TRUE(ui.app().shortcuts().open && ui.app().lecture_panel().panel_open) << "the click closed nothing";
    ui.frames(3);
    ui.app().key(ui::Key::Escape);
    ui.frames(2);
    EXPECT_FALSE(ui.app().lecture_panel().panel_open) << "the panel clicked last is in front";
    EXPECT_TRUE(ui.app().shortcuts().open);
}

// At 1000x700 and at 1280x800 every lightmaterial page tab is either wholly inside the command
// window or folded into "More...", whose menu reaches it.
TEST(UiPageTabs, TabsThatDoNotFitFoldAndEveryPageIsReachable) {
    for (const auto& [w, h] : {std::pair{1000, 700}, std::pair{1280, 800}, std::pair{640, 480}}) {
        UiHarness ui(w, h);
        ui.frames(2);
        const ui::Rect cmd = ui.app().layout().command;
        const auto& tabs = ui.app().command_panel().page_tabs();
        ASSERT_FALSE(tabs.empty());
        int folded = 0;
        for (const auto& t : tabs) {
            if (t.folded) {
                ++folded;
                continue;
            }
            EXPECT_LE(t.rect.x + t.rect.w, cmd.x + cmd.w + 0.5f) << w << "x" << h << ": " << t.label << " is cut";
            EXPECT_GE(t.rect.x, cmd.x) << t.label;
        }
        const bool has_more = std::any_of(tabs.begin(), tabs.end(), [](const auto& t) {
            return t.label == ui::CommandPanel::kMoreTab;
        });
        EXPECT_EQ(has_more, folded > 0) << w << "x" << h;
        // Each page, through its tab or through More...
        for (ui::Page p : ui::tutor_pages(Tutor::LightMaterial)) {
            const std::string title = ui::page_title(p);
            ui.frames(20);
            const auto find = [&](bool want_folded) -> const ui::CommandPanel::PageTab* {
                for (const auto& t : ui.app().command_panel().page_tabs())
                    if (t.label.rfind(title, 0) == 0 && t.folded == want_folded) return &t;
                return nullptr;
            };
            if (const auto* t = find(false)) {
                ui.click(UiHarness::centre(t->rect));
            } else {
                ASSERT_NE(find(true), nullptr) << title;
                for (const auto& m : ui.app().command_panel().page_tabs())
                    if (m.label == ui::CommandPanel::kMoreTab) ui.click(UiHarness::centre(m.rect));
                ui.frames(2);
                const auto* in_menu = find(true);
                ASSERT_TRUE(in_menu && in_menu->rect.w > 0) << title << " in the More... menu";
                ui.frames(20);
                ui.click(UiHarness::centre(in_menu->rect));
            }
            ui.frames(2);
            EXPECT_EQ(ui.app().active().page, p) << w << "x" << h << ": " << title;
        }
        if (w == 1000) {
            EXPECT_GT(folded, 0) << "at 1000 px the five tabs do not fit on one line";
        }
    }
}
