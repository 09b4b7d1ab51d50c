// progress_overlay.h: the progress bar with Cancel drawn over the screen view while a model or
// a lesson file loads (ui/shell/background_loads.h).
//
// Touches only ImGui: a small window of its own, on top, that takes no focus, so the rest of
// the window keeps answering (orbit the world view, drag numbers) while it shows. It is drawn
// from the frame that asked for the load on, at its final size (no unseen first frame), and
// says what is read, how far it has come and since when. Cancel is its button and Esc (the
// table of actions, ui/shell/actions.h).
#pragma once

#include <string>

#include "ui/layout.h"

namespace gt::ui {

struct LoadShown {
    std::string what;      // the file's name
    double fraction = 0;   // 0..1
    double seconds = 0;    // since it was asked for
};

class ProgressOverlay {
  public:
    // Draws it centred in `over` (the screen view). Returns true when Cancel was clicked.
    bool draw(const LoadShown& load, const Rect& over, bool lecture);
    // Where it was drawn last, and its Cancel button (for tests that click it; empty when not shown).
    const Rect& rect() const { return rect_; }
    const Rect& cancel_rect() const { return cancel_; }
    void hide() { rect_ = cancel_ = Rect{}; }

  private:
    Rect rect_, cancel_;
};

}  // namespace gt::ui
