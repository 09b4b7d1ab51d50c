// step_pictures.cpp: see step_pictures.h.
#include "ui/authoring/step_pictures.h"

#include <algorithm>

namespace gt::ui {

const PictureTexture& StepPictures::picture(ViewRenderer& r, const Scene& target) {
    ++clock_;
    for (Kept& k : kept_)
        if (k.generation == r.generation() && k.target == target) {
            k.last_used = clock_;
            return *k.texture;
        }
    Kept* slot = nullptr;
    if (kept_.size() < kKept) {
        kept_.push_back({target, 0, std::make_unique<PictureTexture>(), 0});
        slot = &kept_.back();
    } else {
        slot = &*std::min_element(kept_.begin(), kept_.end(),
                                  [](const Kept& a, const Kept& b) { return a.last_used < b.last_used; });
        slot->target = target;
    }
    slot->texture->bind(kSide, kSide);
    r.set_scissor(std::nullopt);
    r.draw_screen_view(target, {0, 0, kSide, kSide});
    slot->texture->unbind();
    slot->generation = r.generation();
    slot->last_used = clock_;
    ++renders_;
    changed_ = true;
    return *slot->texture;
}

void StepPictures::release() {
    for (Kept& k : kept_) k.texture->release();
    kept_.clear();
}

}  // namespace gt::ui
