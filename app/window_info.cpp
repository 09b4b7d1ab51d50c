// window_info.cpp: the window's GL context for `gltutor --version --verbose`. An invisible
// GLFW window asks for what run_window asks for (OpenGL 2.1, compatibility), so the report
// names the context the tutor really draws with.
#include <GLFW/glfw3.h>

#include <string>

#include "app/cli.h"

namespace gt {

std::string window_gl_report() {
    glfwSetErrorCallback([](int, const char*) {});
    if (!glfwInit())
        return "window GL: no display (is DISPLAY set?)\n";
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    GLFWwindow* win = glfwCreateWindow(64, 64, "gltutor", nullptr, nullptr);
    if (!win) {
        glfwTerminate();
        return "window GL: no OpenGL 2.1 context on this display\n";
    }
    glfwMakeContextCurrent(win);
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "(none)");
    };
    const std::string report = "window GL vendor: " + text(GL_VENDOR) +
                               "\nwindow GL renderer: " + text(GL_RENDERER) +
                               "\nwindow GL version: " + text(GL_VERSION) + "\n";
    glfwDestroyWindow(win);
    glfwTerminate();
    return report;
}

} // namespace gt
