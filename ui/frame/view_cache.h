// view_cache.h: each 3D view's last picture, kept in a texture.
//
// Demonstrates drawing only what changed: a frame in which only the UI changed (a hover, a
// menu, the fading highlight of a changed line) composites the views from their textures
// instead of re-rendering them. A view is re-rendered only when what it shows changed: the
// scene (and so the lowered command list), its camera, its viewport, the line width, the
// renderer's programs. The texture is a copy of the rendered pixels and is drawn back
// texel for pixel, so a cached view is exactly what a fresh render gives (tests compare them
// bit for bit).
#pragma once

#include <optional>

#include "core/render/render.h"
#include "core/state/scene.h"
#include "ui/lessons/compare_key.h"

namespace gt::ui {

#ifndef __EMSCRIPTEN__
// Fixed function: pushes all attributes and turns off what could stand between a texel and its
// pixel (lighting, depth, alpha test, fog, culling, stencil, logic op, dithering; polygons
// filled). Blending is the caller's; glPopAttrib() undoes it all.
void begin_texel_for_pixel();
// Fixed function: the bound 2D texture over the whole viewport (texture coordinates 0..1), all
// three matrices the identity meanwhile and restored after.
void draw_texture_quad();
#endif

// Everything a view's pixels depend on. Two equal keys render the same pixels.
struct ViewKey {
    bool world = false;
    Scene scene;
    Viewport viewport;
    float line_width = 1;
    unsigned renderer_generation = 0;  // Renderer::generation(): its programs and geometry
    bool gl33 = false;                 // the screen view drawn by the GLSL 3.30 emulator
    std::optional<CompareKey> compare; // the screen view of an exercise: the target beside it
    // The world view only.
    WorldCamera camera{};
    float screen_aspect = 1;
    bool show_model = true;
    bool operator==(const ViewKey&) const = default;
};

class ViewCache {
public:
    ViewCache() = default;
    ViewCache(const ViewCache&) = delete;
    ViewCache& operator=(const ViewCache&) = delete;

    // True when the texture holds the picture for `key`.
    bool holds(const ViewKey& key) const { return valid_ && key == key_; }
    // Copies key.viewport of the current read buffer (the view just rendered there).
    void store(const ViewKey& key);
    // Draws the held picture into its viewport, texel for pixel.
    void draw();
    void invalidate() { valid_ = false; }
    // Deletes the texture (call with the owning GL context current).
    void release();

    int renders = 0;  // times a view was rendered and stored
    int reuses = 0;   // times the held picture was drawn instead

private:
    unsigned texture_ = 0;
#ifdef __EMSCRIPTEN__
    unsigned framebuffer_ = 0;  // the web page's: the texture as a blit source
#endif
    int tex_width_ = 0, tex_height_ = 0;
    bool valid_ = false;
    ViewKey key_{};
};

}  // namespace gt::ui
