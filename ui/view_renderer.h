// view_renderer.h: the renderer the window's views are drawn by. On the desktop it is the
// fixed-function Renderer (the tutor's subject itself); in the web page, where WebGL 2 has no
// fixed function, it is the GLSL ES port of the fixed-function emulator (core/render/gl33.h), which
// runs the same command list. Both have the same calls (mesh, draw_screen_view,
// draw_world_view, generation, clear_cache, the per-pixel program and its sources).
#pragma once

#include "core/render/gl33.h"
#include "core/render/render.h"

namespace gt::ui {

#ifdef __EMSCRIPTEN__
using ViewRenderer = Gl33Renderer;
#else
using ViewRenderer = Renderer;
#endif

}  // namespace gt::ui
