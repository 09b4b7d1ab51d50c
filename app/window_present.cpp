// window_present.cpp: see window_present.h. Apart from window.cpp: Xlib's macros (Bool,
// None, Status) are kept out of everything else.
#include "app/window_present.h"

#include <GL/glx.h>
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <cstring>

namespace gt {

void Presenter::init() {
    const char* want = std::getenv("GLTUTOR_PRESENT");
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const bool software = renderer && (std::strstr(renderer, "llvmpipe") || std::strstr(renderer, "softpipe") ||
                                       std::strstr(renderer, "Software Rasterizer"));
    const bool copy = want ? std::strcmp(want, "copy") == 0 : software;
    // An X11 window only: for it GLFW looks in GLX's extension string (never EGL's).
    if (!copy || !glfwExtensionSupported("GLX_MESA_copy_sub_buffer"))
        return;
    auto* fn = reinterpret_cast<void (*)(Display*, GLXDrawable, int, int, int, int)>(
        glfwGetProcAddress("glXCopySubBufferMESA"));
    Display* d = glXGetCurrentDisplay();
    const GLXDrawable drawable = glXGetCurrentDrawable();
    if (!fn || !d || !drawable)
        return;
    copy_ = reinterpret_cast<CopySubBuffer>(fn);
    display_ = d;
    drawable_ = drawable;
}

bool Presenter::present(GLFWwindow* w, const std::vector<Viewport>& changed, int fb_w, int fb_h) {
    if (!copy_) {
        glfwSwapBuffers(w);
        return false;
    }
    if (fb_w != width_ || fb_h != height_) {
        width_ = fb_w;
        height_ = fb_h;
        glfwSwapBuffers(w);
        return true;
    }
    auto* fn = reinterpret_cast<void (*)(Display*, GLXDrawable, int, int, int, int)>(copy_);
    for (const Viewport& r : changed)
        fn(static_cast<Display*>(display_), drawable_, r.x, r.y, r.width, r.height);
    return false;
}

} // namespace gt
