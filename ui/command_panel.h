// command_panel.h: the command window around the code: the page tabs (lightmaterial) or what
// the page teaches (lightposition), the code of the page with its draggable numbers
// (ui/command_window.h, which edits through the tutor's Editor), and the help and status line.
// Page tabs that do not fit on their line (a narrow window, lecture fonts) fold into a last tab
// "More...", as the menus fold into the bar's "More": every page stays one click away.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ui/layout.h"
#include "ui/pages.h"

namespace gt::ui {

class TutorApp;

class CommandPanel {
  public:
    void draw(TutorApp& app);
    // The code the last frame showed (the layout JSON has it).
    const CodeText& shown() const { return shown_; }

    struct PageTab {
        std::string label;  // "Material (m)", or "More..." for the folded ones
        Rect rect;          // where the last frame drew it (empty when folded and closed)
        bool folded = false;
    };
    // The page tabs as the last frame drew them (the layout JSON has them, tests click them).
    const std::vector<PageTab>& page_tabs() const { return page_tabs_; }
    static constexpr const char* kMoreTab = "More...";

  private:
    // The tabs from the cursor on, folding what does not fit before the line's end.
    void draw_page_tabs(TutorApp& app, const std::vector<std::pair<Page, std::string>>& tabs);
    CodeText shown_;
    std::vector<PageTab> page_tabs_;
};

}  // namespace gt::ui
