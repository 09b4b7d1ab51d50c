// window.cpp: the GLFW window and its event loop around gt::ui::TutorApp.
//
// Demonstrates the platform half of an ImGui program, kept apart from the UI as Dear ImGui's
// own examples keep their backends apart: GLFW opens an OpenGL compatibility window, the GLFW
// platform backend feeds ImGui the input, and TutorApp (ui/) draws everything. The loop sleeps
// in glfwWaitEvents, so an idle tutor costs no CPU; it draws a couple of extra frames after
// each event so ImGui's hover and popups settle.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "app/cli.h"
#include "core/image.h"
#include "core/state_json.h"
#include "ui/tutor_app.h"

namespace gt {

namespace {

// What the GLFW callbacks reach through the window's user pointer.
struct WindowState {
    ui::TutorApp* app = nullptr;
    int windowed_x = 0, windowed_y = 0, windowed_w = 1280, windowed_h = 800;
};

WindowState& state_of(GLFWwindow* w) { return *static_cast<WindowState*>(glfwGetWindowUserPointer(w)); }

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
    WindowState& ws = state_of(w);
    if (!ws.app || (action != GLFW_PRESS && action != GLFW_REPEAT)) return;
    if (mods & GLFW_MOD_CONTROL) {
        if (key == GLFW_KEY_Z) ws.app->key((mods & GLFW_MOD_SHIFT) ? ui::Key::Redo : ui::Key::Undo);
        if (key == GLFW_KEY_Y) ws.app->key(ui::Key::Redo);
        return;
    }
    if (action == GLFW_REPEAT || (mods & (GLFW_MOD_ALT | GLFW_MOD_SUPER))) return;
    switch (key) {
    case GLFW_KEY_M: ws.app->key(ui::Key::M); break;
    case GLFW_KEY_L: ws.app->key(ui::Key::L); break;
    case GLFW_KEY_S: ws.app->key(ui::Key::S); break;
    case GLFW_KEY_R: ws.app->key(ui::Key::R); break;
    case GLFW_KEY_T: ws.app->key(ui::Key::T); break;
    case GLFW_KEY_ESCAPE: ws.app->key(ui::Key::Escape); break;
    case GLFW_KEY_F5: ws.app->key(ui::Key::Lecture); break;
    case GLFW_KEY_F11: ws.app->key(ui::Key::Fullscreen); break;
    default: break;
    }
}

void on_drop(GLFWwindow* w, int count, const char** paths) {
    WindowState& ws = state_of(w);
    if (ws.app && count > 0) ws.app->drop_file(paths[0]);
}

void on_content_scale(GLFWwindow* w, float xscale, float) {
    WindowState& ws = state_of(w);
    if (ws.app) ws.app->set_content_scale(xscale);
}

void toggle_fullscreen(GLFWwindow* w, WindowState& ws) {
    if (glfwGetWindowMonitor(w)) {
        glfwSetWindowMonitor(w, nullptr, ws.windowed_x, ws.windowed_y, ws.windowed_w, ws.windowed_h, 0);
        return;
    }
    glfwGetWindowPos(w, &ws.windowed_x, &ws.windowed_y);
    glfwGetWindowSize(w, &ws.windowed_w, &ws.windowed_h);
    GLFWmonitor* mon = glfwGetPrimaryMonitor();
    if (!mon) return;
    const GLFWvidmode* mode = glfwGetVideoMode(mon);
    glfwSetWindowMonitor(w, mon, 0, 0, mode->width, mode->height, mode->refreshRate);
}

}  // namespace

int run_window(const WindowOptions& opt) {
    glfwSetErrorCallback([](int, const char*) {});
    if (!glfwInit()) {
        std::cerr << "gltutor: error: no display (is DISPLAY set?); use `gltutor render --out FILE.png` "
                     "to render without one\n";
        return kExitBadInput;
    }
    ui::AppOptions ao;
    ao.tutor = opt.tutor;
    if (opt.state_path) ao.state = load_scene_file(*opt.state_path, opt.tutor);
    ao.model = opt.model;
    ao.lecture = opt.lecture;

    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the initial size in points
    // No stencil: nothing uses it, and software GL clears depth faster without it.
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    GLFWwindow* win = glfwCreateWindow(opt.width, opt.height, "gltutor", nullptr, nullptr);
    if (!win) {
        std::cerr << "gltutor: error: cannot open an OpenGL 2.1 window\n";
        glfwTerminate();
        return kExitBadInput;
    }
    glfwSetWindowSizeLimits(win, ui::kMinWindowWidth, ui::kMinWindowHeight, GLFW_DONT_CARE, GLFW_DONT_CARE);
    glfwMakeContextCurrent(win);
    glfwSwapInterval(1);
    WindowState ws;
    glfwSetWindowUserPointer(win, &ws);
    float xscale = 1, yscale = 1;
    glfwGetWindowContentScale(win, &xscale, &yscale);
    ao.content_scale = xscale;

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    // Ours first: the ImGui backend chains to callbacks installed before it.
    glfwSetKeyCallback(win, on_key);
    ImGui_ImplGlfw_InitForOpenGL(win, true);
    glfwSetDropCallback(win, on_drop);
    glfwSetWindowContentScaleCallback(win, on_content_scale);

    int status = 0;
    {
        ui::TutorApp app(ao);
        ws.app = &app;
        // Tests drive the window with xdotool and need to know where things are.
        const char* layout_file = std::getenv("GLTUTOR_LAYOUT_FILE");
        std::string last_layout;
        int frames = 0, settle = 2;
        try {
            while (!glfwWindowShouldClose(win)) {
                if (opt.screenshot || settle > 0 || app.wants_more_frames()) {
                    glfwPollEvents();
                } else {
                    glfwWaitEvents();
                    settle = 2;
                }
                if (glfwWindowShouldClose(win)) break;
                ImGui_ImplGlfw_NewFrame();
                int fb_w = 1, fb_h = 1;
                glfwGetFramebufferSize(win, &fb_w, &fb_h);
                if (fb_w <= 0 || fb_h <= 0) {  // minimised
                    settle = 0;
                    continue;
                }
                app.frame(fb_w, fb_h);
                ++frames;
                if (settle > 0) --settle;
                if (layout_file) {
                    std::string j = app.layout_json();
                    if (j != last_layout) {
                        write_file_atomic(layout_file, j);
                        last_layout = std::move(j);
                    }
                }
                if (opt.screenshot && frames >= opt.frames) {
                    glFinish();
                    write_png(*opt.screenshot, read_gl_pixels(fb_w, fb_h));
                    break;
                }
                const ui::Requests rq = app.take_requests();
                if (rq.quit) glfwSetWindowShouldClose(win, GLFW_TRUE);
                if (rq.toggle_fullscreen) toggle_fullscreen(win, ws);
                glfwSwapBuffers(win);
            }
            if (opt.save_state_on_exit)
                write_file_atomic(*opt.save_state_on_exit, scene_to_json(app.active().scene()));
        } catch (const std::exception& e) {
            std::cerr << "gltutor: error: " << e.what() << "\n";
            status = kExitBadInput;
        }
        ws.app = nullptr;
    }
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(win);
    glfwTerminate();
    return status;
}

}  // namespace gt
