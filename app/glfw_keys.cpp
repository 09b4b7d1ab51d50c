// glfw_keys.cpp: see glfw_keys.h.
#include "app/glfw_keys.h"

#include <GLFW/glfw3.h>

namespace gt {

std::optional<ui::Chord> glfw_chord(int key, int mods) {
    if (mods & GLFW_MOD_SUPER) return std::nullopt;  // the desktop's, not ours
    ui::Chord c;
    c.mods = (mods & GLFW_MOD_SHIFT ? ui::kShift : 0) | (mods & GLFW_MOD_CONTROL ? ui::kCtrl : 0) |
             (mods & GLFW_MOD_ALT ? ui::kAlt : 0);
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z)
        c.key = 'a' + (key - GLFW_KEY_A);
    else if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9)
        c.key = '0' + (key - GLFW_KEY_0);
    else if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9)
        c.key = '0' + (key - GLFW_KEY_KP_0);
    else if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12)
        c.key = ui::kKeyF1 + (key - GLFW_KEY_F1);
    else
        switch (key) {
        case GLFW_KEY_ESCAPE: c.key = ui::kKeyEscape; break;
        case GLFW_KEY_ENTER:
        case GLFW_KEY_KP_ENTER: c.key = ui::kKeyEnter; break;
        case GLFW_KEY_SPACE: c.key = ui::kKeySpace; break;
        case GLFW_KEY_TAB: c.key = ui::kKeyTab; break;
        case GLFW_KEY_UP: c.key = ui::kKeyUp; break;
        case GLFW_KEY_DOWN: c.key = ui::kKeyDown; break;
        case GLFW_KEY_PAGE_UP: c.key = ui::kKeyPageUp; break;  // presenter remotes send these
        case GLFW_KEY_PAGE_DOWN: c.key = ui::kKeyPageDown; break;
        default: return std::nullopt;
        }
    return c;
}

std::optional<ui::Key> tutor_key(int key, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return std::nullopt;
    const std::optional<ui::Chord> c = glfw_chord(key, mods);
    if (!c) return std::nullopt;
    // TutorApp ignores these while ImGui has a text field (a path being typed): there Ctrl+C
    // copies the field's text, through ImGui, which also gets the key.
    const std::optional<ui::Key> k = ui::key_for_chord(*c);
    if (!k) return std::nullopt;
    if (action == GLFW_REPEAT) {
        const ui::Action* a = ui::find_action(*k);
        if (!a || !a->repeats) return std::nullopt;
    }
    return k;
}

bool AltTap::on_key(int key, int action) {
    const bool alt = key == GLFW_KEY_LEFT_ALT || key == GLFW_KEY_RIGHT_ALT;
    if (alt && action == GLFW_PRESS) {
        armed_ = true;
        return false;
    }
    if (alt && action == GLFW_RELEASE) {
        const bool tap = armed_;
        armed_ = false;
        return tap;
    }
    if (!alt && action != GLFW_RELEASE) armed_ = false;  // Alt+key: a chord, not a tap
    return false;
}

}  // namespace gt
