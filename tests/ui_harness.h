// ui_harness.h: the whole tutor window drawn offscreen (ImGui over OSMesa) with input set by
// hand, as a platform backend would set it. Tests press, drag, type and read pixels with it.
#pragma once

#include <imgui.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "core/image/image.h"
#include "core/render/offscreen.h"
#include "ui/tutor_app.h"

namespace gt::test {

constexpr int kEnterKey = 13;  // our own key index for ImGuiKey_Enter (io.KeyMap)
constexpr int kEscapeKey = 27;

class UiHarness {
public:
    UiHarness(int width, int height, ui::AppOptions opt = {}) : ctx_(width, height), w_(width), h_(height) {
        imgui_ = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
        io.KeyMap[ImGuiKey_Enter] = kEnterKey;
        io.KeyMap[ImGuiKey_Escape] = kEscapeKey;
        app_ = std::make_unique<ui::TutorApp>(opt);
        frames(3);
    }
    ~UiHarness() {
        app_.reset();
        ImGui::DestroyContext(imgui_);
    }
    UiHarness(const UiHarness&) = delete;
    UiHarness& operator=(const UiHarness&) = delete;

    ui::TutorApp& app() { return *app_; }
    const Scene& scene() { return app_->active().scene(); }

    void frames(int n = 1) {
        for (int i = 0; i < n; ++i) {
            ImGui::GetIO().DeltaTime = 1.0f / 60;
            app_->frame(w_, h_);
        }
    }
    // Frames until the tutor stops asking for more (as the window's loop draws them), at most n.
    void settle(int n = 30) {
        frames(1);
        for (int i = 1; i < n && app_->settling(); ++i) frames(1);
    }
    // Resizes the "window" (the offscreen buffer and ImGui's display).
    void resize(int width, int height) {
        w_ = width;
        h_ = height;
        ctx_.resize(width, height);
        ImGui::GetIO().DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
        frames(2);
    }

    const ui::SpanHit& span(const std::string& path, int component) {
        for (const ui::SpanHit& h : app_->command_window().hits())
            if (h.param_path == path && h.component == component) return h;
        throw std::runtime_error("no span for " + path + "[" + std::to_string(component) + "]");
    }
    static ImVec2 centre(const ui::Rect& r) { return ImVec2(r.x + r.w / 2, r.y + r.h / 2); }

    void move(ImVec2 p) {
        ImGui::GetIO().MousePos = p;
        frames();
    }
    void button(bool down, int b = 0) {
        ImGui::GetIO().MouseDown[b] = down;
        frames();
    }
    void click(ImVec2 p, int b = 0) {
        move(p);
        button(true, b);
        button(false, b);
    }
    // Press on p, move by (dx, dy) in `steps` steps, release.
    void drag(ImVec2 p, float dx, float dy, int steps = 10, bool shift = false) {
        frames(20);  // a third of a second: not the second click of a double-click
        move(p);
        ImGui::GetIO().KeyShift = shift;
        button(true);
        for (int i = 1; i <= steps; ++i)
            move(ImVec2(p.x + dx * static_cast<float>(i) / static_cast<float>(steps),
                        p.y + dy * static_cast<float>(i) / static_cast<float>(steps)));
        button(false);
        ImGui::GetIO().KeyShift = false;
    }
    void type(const std::string& text) {
        for (char c : text) ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
        frames();
    }
    void key(int index) {
        ImGui::GetIO().KeysDown[index] = true;
        frames();
        ImGui::GetIO().KeysDown[index] = false;
        frames();
    }

    // The last frame's pixels, top row first.
    Image pixels() { return ctx_.read_pixels(); }

private:
    OffscreenContext ctx_;
    int w_, h_;
    ImGuiContext* imgui_ = nullptr;
    std::unique_ptr<ui::TutorApp> app_;
};

// Pixels of `img` inside a layout rectangle that differ (any channel by more than 2).
inline int pixels_changed(const Image& a, const Image& b, const ui::Rect& r) {
    int n = 0;
    for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h) && y < a.height; ++y)
        for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w) && x < a.width; ++x) {
            const uint8_t *p = a.at(x, y), *q = b.at(x, y);
            for (int c = 0; c < 3; ++c)
                if (std::abs(p[c] - q[c]) > 2) {
                    ++n;
                    break;
                }
        }
    return n;
}

}  // namespace gt::test
