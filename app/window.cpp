// window.cpp: the GLFW window and its event loop.
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/cli.h"
#include "core/image.h"
#include "core/render.h"
#include "core/state_json.h"

namespace gt {

int run_window(const WindowOptions& opt) {
    glfwSetErrorCallback([](int, const char*) {});
    if (!glfwInit()) {
        std::cerr << "gltutor: error: no display (is DISPLAY set?); use `gltutor render --out FILE.png` "
                     "to render without one\n";
        return kExitBadInput;
    }
    Scene scene = default_scene(opt.tutor);
    if (opt.state_path) scene = load_scene_file(*opt.state_path, opt.tutor);
    if (opt.model) scene.model.name = *opt.model;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    GLFWwindow* win = glfwCreateWindow(opt.width, opt.height, "gltutor", nullptr, nullptr);
    if (!win) {
        std::cerr << "gltutor: error: cannot open an OpenGL 2.1 window\n";
        glfwTerminate();
        return kExitBadInput;
    }
    glfwMakeContextCurrent(win);
    Renderer renderer;
    int frame = 0;
    while (!glfwWindowShouldClose(win)) {
        int w, h;
        glfwGetFramebufferSize(win, &w, &h);
        renderer.draw_screen_view(scene, {0, 0, w / 2, h});
        renderer.draw_world_view(scene, {w / 2, 0, w - w / 2, h}, WorldCamera{});
        ++frame;
        if (opt.screenshot && frame >= opt.frames) {
            glFinish();
            write_png(*opt.screenshot, read_gl_pixels(w, h));
            break;
        }
        glfwSwapBuffers(win);
        glfwWaitEvents();
    }
    if (opt.save_state_on_exit) write_file_atomic(*opt.save_state_on_exit, scene_to_json(scene));
    renderer.clear_cache();
    glfwDestroyWindow(win);
    glfwTerminate();
    return 0;
}

}  // namespace gt
