// glfw_keys.cpp: see glfw_keys.h.
#include "app/glfw_keys.h"

#include <GLFW/glfw3.h>

namespace gt {

std::optional<ui::Key> tutor_key(int key, int action, int mods) {
    using ui::Key;
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return std::nullopt;
    if (mods & GLFW_MOD_CONTROL) {
        // TutorApp ignores these while ImGui has a text field (a path being typed): there
        // Ctrl+C copies the field's text, through ImGui, which also gets the key.
        if (key == GLFW_KEY_Z) return (mods & GLFW_MOD_SHIFT) ? Key::Redo : Key::Undo;
        if (key == GLFW_KEY_Y) return Key::Redo;
        if (action == GLFW_PRESS) {
            if (key == GLFW_KEY_S) return Key::SaveSession;
            if (key == GLFW_KEY_O) return Key::OpenFile;
            if (key == GLFW_KEY_C) return Key::CopyCode;
            if (key == GLFW_KEY_E) return Key::ExportCode;
        }
        return std::nullopt;
    }
    if (key == GLFW_KEY_F12 && action == GLFW_PRESS) {
        return (mods & GLFW_MOD_SHIFT) ? Key::SaveWindowPng : Key::SaveScreenPng;
    }
    if (key == GLFW_KEY_R && (mods & GLFW_MOD_SHIFT) && action == GLFW_PRESS) {
        return Key::ResetAll;
    }
    if (action == GLFW_REPEAT || (mods & (GLFW_MOD_ALT | GLFW_MOD_SUPER))) return std::nullopt;
    switch (key) {
    case GLFW_KEY_M: return Key::M;
    case GLFW_KEY_L: return Key::L;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_R: return Key::R;
    case GLFW_KEY_T: return Key::T;
    case GLFW_KEY_C: return Key::C;
    case GLFW_KEY_V: return Key::V;
    case GLFW_KEY_H: return Key::H;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_F5: return Key::Lecture;
    case GLFW_KEY_F11: return Key::Fullscreen;
    // The lecture's keys (ui/lecture_panel.h, ui/inspector_panel.h).
    case GLFW_KEY_F: return Key::Flat;
    case GLFW_KEY_W: return Key::Wireframe;
    case GLFW_KEY_P: return Key::Shading;
    case GLFW_KEY_A: return Key::Animate;
    case GLFW_KEY_I: return Key::Inspector;
    case GLFW_KEY_G: return Key::Shader;
    case GLFW_KEY_F6: return Key::LecturePanel;
    case GLFW_KEY_F1: return Key::Help;
    case GLFW_KEY_PAGE_UP: return Key::PageUp;  // presenter remotes send these
    case GLFW_KEY_PAGE_DOWN: return Key::PageDown;
    default:
        if (key >= GLFW_KEY_0 && key <= GLFW_KEY_7)
            return static_cast<Key>(static_cast<int>(Key::Light0) + key - GLFW_KEY_0);
        if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_7)
            return static_cast<Key>(static_cast<int>(Key::Light0) + key - GLFW_KEY_KP_0);
        return std::nullopt;
    }
}


}  // namespace gt
