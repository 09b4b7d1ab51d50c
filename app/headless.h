// headless.h: rendering without a display, through OSMesa (gltutor-headless only).
#pragma once

#include <string>

#include "core/state/scene.h"

namespace gt {

struct RenderRequest {
    Scene scene;
    bool world = false;  // the world-space view instead of the screen-space view
    // The screen view drawn by the GLSL 3.30 emulator of fixed function (core/render/gl33.h) in an
    // OpenGL 3.3 core context, instead of by fixed function.
    bool gl33 = false;
    int width = 512, height = 512;
    std::string out;
    // What a student shader's messages name: its file, or the state's field.
    std::string vertex_name = "shader.vertex", fragment_name = "shader.fragment";
};

// Renders and writes the PNG atomically; returns the exit status (2 on bad input).
int headless_render(const RenderRequest& rq);

// The headless OSMesa context's GL vendor, renderer and version, one line each.
std::string headless_gl_report();

// Renders the screen view, inspects pixel (x, y) and prints the terms as JSON on stdout.
int headless_inspect(const Scene& s, int width, int height, int x, int y);

}  // namespace gt
