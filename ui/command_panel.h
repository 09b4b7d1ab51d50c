// command_panel.h: the command window around the code: the page tabs (lightmaterial) or what
// the page teaches (lightposition), the code of the page with its draggable numbers
// (ui/command_window.h, which edits through the tutor's Editor), and the help and status line.
#pragma once

#include "ui/pages.h"

namespace gt::ui {

class TutorApp;

class CommandPanel {
  public:
    void draw(TutorApp& app);
    // The code the last frame showed (the layout JSON has it).
    const CodeText& shown() const { return shown_; }

  private:
    CodeText shown_;
};

}  // namespace gt::ui
