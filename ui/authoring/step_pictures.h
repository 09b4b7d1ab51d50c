// step_pictures.h: each exercise's target as a small picture in the authoring panel's step list.
// Drawn by the view renderer (the one the screen view is drawn by) into a small texture of its
// own through a framebuffer object, kept while the target (and the renderer's meshes and
// programs) stay the same, and rendered again only when the target changes. Touches GL.
#pragma once

#include <memory>
#include <vector>

#include "core/state/scene.h"
#include "ui/lessons/compare_view.h"
#include "ui/view_renderer.h"

namespace gt::ui {

class StepPictures {
public:
    static constexpr int kSide = 64;  // pixels; the panel draws it at its size in logical pixels
    static constexpr size_t kKept = 64;

    // The picture of `target` (the GL context current; call outside ImGui's draw). Its texture's
    // rows are GL's, bottom first. Renders only when no picture of this target is kept.
    const PictureTexture& picture(ViewRenderer& r, const Scene& target);
    int renders() const { return renders_; }  // for tests: once per target
    // The frame that draws the pictures must draw them whole: a texture's pixels changed under
    // a name the compositor may know. Reset by the call.
    bool take_changed() { return std::exchange(changed_, false); }
    void release();

private:
    struct Kept {
        Scene target;
        unsigned generation = 0;
        std::unique_ptr<PictureTexture> texture;
        long last_used = 0;
    };
    std::vector<Kept> kept_;
    long clock_ = 0;
    int renders_ = 0;
    bool changed_ = false;
};

}  // namespace gt::ui
