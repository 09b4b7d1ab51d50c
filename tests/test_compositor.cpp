// test_compositor.cpp: the frame compositor driven directly (ui/frame/compositor.h), with no
// TutorApp, menus or panels: an OSMesa context, the real renderer for the two views and an
// ImGui frame of the test's own (one window with a line of text over the screen view). A frame
// that draws only what changed is bit for bit the same frame drawn whole; an unchanged frame
// draws nothing.
#include <gtest/gtest.h>

#include <GL/gl.h>
#include <imgui.h>

#include <optional>
#include <random>
#include <string>

#include "core/models/mesh.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "ui/frame/compositor.h"
#include "ui/frame/imgui_backend.h"

using namespace gt;
using namespace gt::ui;

namespace {

constexpr int kW = 640, kH = 400, kBar = 20;

// The render core behind the compositor's one interface, counting its renders.
class Painter : public ViewPainter {
  public:
    ViewKey render_view(const ViewKey& key, const std::optional<Viewport>& scissor) override {
        ++renders;
        glLineWidth(key.line_width);
        renderer.set_scissor(scissor);
        if (key.world)
            renderer.draw_world_view(key.scene, key.viewport, key.camera, key.screen_aspect, key.show_model);
        else
            renderer.draw_screen_view(key.scene, key.viewport);
        renderer.set_scissor(std::nullopt);
        ViewKey drawn = key;
        drawn.renderer_generation = renderer.generation();
        return drawn;
    }
    Box model_box(const ModelChoice& m) override { return mesh_box(renderer.mesh(m)); }

    Renderer renderer;
    int renders = 0;
};

// An OSMesa framebuffer (it keeps its pixels between frames), an ImGui context with the
// backend the window uses, and the views' painter. The compositor is the test's.
class Rig {
  public:
    Rig() : ctx_(kW, kH) {
        imgui_ = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(kW, kH);
        io.IniFilename = nullptr;
        io.ConfigInputTextCursorBlink = false;
        imgui_gl_init();
    }
    ~Rig() {
        imgui_gl_shutdown();
        ImGui::DestroyContext(imgui_);
    }
    Rig(const Rig&) = delete;
    Rig& operator=(const Rig&) = delete;

    // ImGui's frame: one window with a line of text at `at` (window coordinates).
    ImDrawData* ui(const std::string& text, ImVec2 at) {
        ImGui::GetIO().DeltaTime = 1.0f / 60;
        imgui_gl_new_frame();
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(at);
        ImGui::Begin("note", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
        ImGui::TextUnformatted(text.c_str());
        ImGui::End();
        ImGui::Render();
        return ImGui::GetDrawData();
    }
    // The screen view at the left, the world view at the right, a bar across the top.
    static FrameInput input(const Scene& s, const WorldCamera& cam, ImDrawData* dd) {
        FrameInput in;
        in.fb_width = kW;
        in.fb_height = kH;
        const Viewport screen{0, 0, kW / 2, kH - kBar}, world{kW / 2, 0, kW - kW / 2, kH - kBar};
        in.views[0].scene = in.views[1].scene = s;
        in.views[0].viewport = screen;
        in.views[1].world = true;
        in.views[1].viewport = world;
        in.views[1].camera = cam;
        in.views[1].screen_aspect = static_cast<float>(screen.width) / static_cast<float>(screen.height);
        in.backdrop = {{0.1f, 0.1f, 0.12f, 1}, {0.3f, 0.2f, 0.2f, 1}, {0, kH - kBar, kW, kBar}, {0, 0, 1, 1}};
        in.ui = dd;
        return in;
    }
    Image pixels() const { return ctx_.read_pixels(); }
    Painter painter;

  private:
    OffscreenContext ctx_;
    ImGuiContext* imgui_ = nullptr;
};

long long area(const std::vector<Viewport>& rects) {
    long long a = 0;
    for (const Viewport& r : rects) a += static_cast<long long>(r.width) * r.height;
    return a;
}

}  // namespace

TEST(Compositor, AnUnchangedFrameDrawsNothing) {
    Rig rig;
    Compositor comp(rig.painter, /*preserved_framebuffer=*/true, /*skip_unchanged=*/true);
    const Scene s = default_scene(Tutor::LightMaterial);
    const auto frame = [&] { return comp.draw(Rig::input(s, {}, rig.ui("GL_LIGHT0", ImVec2(40, 60)))); };
    ASSERT_TRUE(frame());
    EXPECT_EQ(rig.painter.renders, 2) << "both views rendered";
    // ImGui measures the new window unseen in its first frame: it appears in the next ones.
    int settle = 0;
    while (frame() && ++settle < 10) {
    }
    ASSERT_LT(settle, 10) << "the frames settle";
    const int drawn = comp.counters().frames_drawn, renders = rig.painter.renders;
    const Image first = rig.pixels();
    for (int i = 0; i < 3; ++i) {
        EXPECT_FALSE(frame()) << "the frame on screen";
        EXPECT_EQ(comp.counters().frames_drawn, drawn);
        EXPECT_EQ(rig.painter.renders, renders) << "no view rendered again";
    }
    EXPECT_EQ(rig.pixels().rgba, first.rgba);
    // Without skipping, the same frame still changes no pixel: no damage, nothing drawn.
    Compositor every(rig.painter, true, false);
    ASSERT_TRUE(every.draw(Rig::input(s, {}, rig.ui("GL_LIGHT0", ImVec2(40, 60)))));
    const int every_renders = rig.painter.renders;
    EXPECT_TRUE(every.draw(Rig::input(s, {}, rig.ui("GL_LIGHT0", ImVec2(40, 60)))));
    EXPECT_TRUE(every.damage().empty());
    EXPECT_EQ(every.counters().frames_drawn, 1);
    EXPECT_EQ(rig.painter.renders, every_renders);
    // Pixels to read back make a frame draw even when nothing changed.
    int after_views = 0, after_ui = 0;
    FrameInput in = Rig::input(s, {}, rig.ui("GL_LIGHT0", ImVec2(40, 60)));
    in.readback_due = true;
    in.after_views = [&] { ++after_views; };
    in.after_ui = [&] { ++after_ui; };
    EXPECT_TRUE(comp.draw(in));
    EXPECT_EQ(comp.counters().frames_drawn, drawn + 1);
    EXPECT_EQ(after_views, 1);
    EXPECT_EQ(after_ui, 1);
}

TEST(Compositor, APartialFrameIsTheWholeFrameBitForBit) {
    Rig rig;
    Compositor comp(rig.painter, /*preserved_framebuffer=*/true, /*skip_unchanged=*/false);
    Scene s = default_scene(Tutor::LightMaterial);
    WorldCamera cam;
    std::string text = "GL_LIGHT0";
    ImVec2 at(40, 60);
    std::mt19937 rng(20261219);
    std::uniform_real_distribution<float> unit(0, 1);
    ASSERT_TRUE(comp.draw(Rig::input(s, cam, rig.ui(text, at))));
    long long smallest = static_cast<long long>(kW) * kH;
    for (int step = 0; step < 40; ++step) {
        switch (step % 5) {
        case 0: s.lights[0].diffuse[static_cast<size_t>(rng() % 3)] = unit(rng); break;  // lighting only
        case 1: s.front.specular[1] = unit(rng); break;                               // lighting only
        case 2: text = "GL_LIGHT" + std::to_string(rng() % 8) + (step % 2 ? " on" : ""); break;  // the UI
        case 3: at = ImVec2(20 + static_cast<float>(rng() % 400), 30 + static_cast<float>(rng() % 300)); break;
        case 4:
            if (step % 10 == 4) cam.yaw += 11;  // a whole view
            else s.lights[0].position[0] = unit(rng) * 4 - 2;  // the light's marker moves
            break;
        }
        ImDrawData* dd = rig.ui(text, at);
        ASSERT_TRUE(comp.draw(Rig::input(s, cam, dd)));
        const Image part = rig.pixels();
        if (!comp.damage().empty()) smallest = std::min(smallest, area(comp.damage()));
        comp.redraw_whole(dd);
        const Image whole = rig.pixels();
        ASSERT_EQ(part.rgba, whole.rgba) << "step " << step << ": the partial frame is the whole frame";
    }
    EXPECT_GT(comp.counters().partial_frames, 30) << "frames drew only what changed";
    EXPECT_GT(comp.counters().view_parts, 0) << "a lighting change drew only part of a view";
    EXPECT_LT(smallest, static_cast<long long>(kW) * kH / 4) << "some frame drew a small part of the window";
}
