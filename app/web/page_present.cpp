// page_present.cpp: see page_present.h.
//
// Measured with page_test.mjs --measure on headless Chromium and SwiftShader, 1280x800: a
// canvas that only presents a frame per pointer move costs about 8 ms more than a move that
// presents nothing; reading back and putting into a 2D canvas the rectangles a drag changes
// costs about 4. Reading them back through one pixel-pack buffer (one wait instead of one a
// rectangle) and drawImage from the WebGL canvas (a copy of all of it) both cost more. So does
// reading them into a pixel-pack buffer and fetching them an animation frame later, once a
// fence says they are there (no wait at all): about 4 ms more a drag move here, all of it in
// the GPU process, though a bare WebGL page drawing a torus gains 2 ms from it.
#include "app/web/page_present.h"

#include <GLES3/gl3.h>
#include <emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cstring>

#include "ui/frame/damage.h"

namespace gt::web {

namespace {

// The shown canvas's WebGL 2 context (Preserve, Blit, Whole), made before GLFW asks for one (a
// canvas has one context: GLFW's getContext then returns this one), for the one attribute GLFW
// cannot ask for: whether the canvas keeps its pixels after the browser shows them. Opaque, no
// stencil, no antialiasing, a depth buffer: what GLFW asks for.
EM_JS(bool, js_make_shown_context, (const char* shown, bool preserve_drawing_buffer), {
    const c = document.querySelector(UTF8ToString(shown));
    return !!(c && c.getContext('webgl2', {alpha : false, depth : true, stencil : false, antialias : false,
                                            preserveDrawingBuffer : preserve_drawing_buffer}));
});

// Copy's canvas: never shown (display: none), beside the shown one.
EM_JS(void, js_add_drawn_canvas, (const char* id), {
    const name = UTF8ToString(id);
    if (document.getElementById(name)) return;
    const c = document.createElement('canvas');
    c.id = name;
    c.hidden = true;
    document.body.appendChild(c);
});

EM_JS(void, js_remove_drawn_canvas, (const char* id), {
    const c = document.getElementById(UTF8ToString(id));
    if (c) c.remove();
});

// Whether the current context's WebGL is drawn by the CPU. Browsers that hide the renderer's
// name (no WEBGL_debug_renderer_info) are taken to have a GPU.
EM_JS(bool, js_software_webgl, (), {
    const gl = typeof GLctx != 'undefined' ? GLctx : null;
    const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
    if (!info) return false;
    const name = String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL));
    return /SwiftShader|llvmpipe|softpipe|Software|Basic Render/i.test(name);
});

EM_JS(bool, js_make_shown_2d, (const char* shown), {
    const c = document.querySelector(UTF8ToString(shown));
    const ctx = c && c.getContext('2d', {alpha : false});
    Module.gltutorShown2d = ctx;
    return !!ctx;
});

// w x h pixels, RGBA, top row first, into the shown 2D canvas at (x, y) from its top left.
EM_JS(void, js_put_pixels, (const unsigned char* rgba, int x, int y, int w, int h), {
    const ctx = Module.gltutorShown2d;
    if (!ctx) return;
    ctx.putImageData(new ImageData(new Uint8ClampedArray(HEAPU8.buffer, rgba, w * h * 4), w, h), x, y);
});

constexpr const char* kDrawnCanvas = "gltutor-gl";

// A rectangle read back costs about what this many more pixels do (a wait for the GPU process
// each): rectangles closer than that are read back as one (the number dragged and its colour
// swatch on one line of code, say).
constexpr long long kPixelsPerReadBack = 32768;

}  // namespace

std::optional<Present> present_named(std::string_view name) {
    if (name == "copy") return Present::Copy;
    if (name == "preserve") return Present::Preserve;
    if (name == "blit") return Present::Blit;
    if (name == "whole") return Present::Whole;
    return std::nullopt;
}

bool PagePresenter::make_context(std::optional<Present> asked, const char* shown) {
    if (!asked || *asked == Present::Copy) {
        js_add_drawn_canvas(kDrawnCanvas);
        EmscriptenWebGLContextAttributes a;
        emscripten_webgl_init_context_attributes(&a);
        a.majorVersion = 2;
        a.minorVersion = 0;
        a.alpha = false;
        a.depth = true;
        a.stencil = false;
        a.antialias = false;
        a.preserveDrawingBuffer = true;  // never shown, so never copied: kept at no cost
        const std::string selector = std::string("#") + kDrawnCanvas;
        const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx = emscripten_webgl_create_context(selector.c_str(), &a);
        if (ctx > 0 && emscripten_webgl_make_context_current(ctx) == EMSCRIPTEN_RESULT_SUCCESS &&
            (asked || js_software_webgl()) && js_make_shown_2d(shown)) {
            mode_ = Present::Copy;
            return true;
        }
        if (ctx > 0) emscripten_webgl_destroy_context(ctx);
        js_remove_drawn_canvas(kDrawnCanvas);
        asked = Present::Preserve;
    }
    mode_ = *asked;
    return js_make_shown_context(shown, mode_ == Present::Preserve);
}

bool PagePresenter::begin_frame(int fb_w, int fb_h) {
    const bool resized = fb_w != drawn_w_ || fb_h != drawn_h_;
    drawn_w_ = fb_w;
    drawn_h_ = fb_h;
    if (mode_ == Present::Copy) {
        if (resized) {
            const std::string selector = std::string("#") + kDrawnCanvas;
            emscripten_set_canvas_element_size(selector.c_str(), fb_w, fb_h);
        }
        return resized;
    }
    if (mode_ != Present::Blit) return resized;
    if (!framebuffer_) {
        glGenFramebuffers(1, &framebuffer_);
        glGenRenderbuffers(1, &colour_);
        glGenRenderbuffers(1, &depth_);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    if (!resized) return false;
    // RGB, as the canvas: the view cache copies from it and a PNG reads it back opaque.
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGB8, fb_w, fb_h);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, fb_w, fb_h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    return true;  // its pixels are new
}

void PagePresenter::present(const std::vector<Viewport>& changed, int fb_w, int fb_h) {
    if (mode_ == Present::Blit) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glDisable(GL_SCISSOR_TEST);
        glBlitFramebuffer(0, 0, fb_w, fb_h, 0, 0, fb_w, fb_h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        return;
    }
    if (mode_ != Present::Copy) return;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);  // RGBA rows: always a multiple of 4 bytes
    std::vector<ui::PixelRect> rects;
    for (const Viewport& v : changed) rects.push_back(ui::to_pixels(v, fb_h));
    ui::simplify_rects(rects, rects.size(), kPixelsPerReadBack);
    for (const ui::PixelRect& r : rects) {
        const Viewport v = ui::to_viewport(r, fb_h);
        const int x0 = std::clamp(v.x, 0, fb_w), y0 = std::clamp(v.y, 0, fb_h);
        const int x1 = std::clamp(v.x + v.width, 0, fb_w), y1 = std::clamp(v.y + v.height, 0, fb_h);
        const int w = x1 - x0, h = y1 - y0;
        if (w <= 0 || h <= 0) continue;
        const size_t row = static_cast<size_t>(w) * 4;
        rows_.resize(row * static_cast<size_t>(h));
        flipped_.resize(rows_.size());
        glReadPixels(x0, y0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows_.data());
        // GL's rows run bottom up, a canvas's top down.
        for (int y = 0; y < h; ++y)
            std::memcpy(flipped_.data() + row * static_cast<size_t>(y), rows_.data() + row * static_cast<size_t>(h - 1 - y), row);
        js_put_pixels(flipped_.data(), x0, fb_h - y1, w, h);
    }
}

}  // namespace gt::web
