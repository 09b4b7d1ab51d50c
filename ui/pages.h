// pages.h: which part of the command list each tutor page shows.
//
// Demonstrates choosing a view onto the one command list without writing code by hand: a page
// picks calls out of gt::lower(scene) and has gt::print_code print them, so every character
// in the command window is the printer's, and every number names its parameter.
#pragma once

#include <vector>

#include "core/gl_calls.h"
#include "core/printer.h"
#include "core/render.h"
#include "core/scene.h"

namespace gt::ui {

enum class Page {
    Material,    // lightmaterial: Ka, Kd, Ks, Ke, Se
    LightModel,  // lightmaterial: global ambient, local viewer, two side
    Spotlight,   // lightmaterial: spot direction, exponent, cutoff, attenuation
    Position,    // lightposition: light position and gluLookAt, in the order they run
};

const char* page_title(Page p);
// The pages of a tutor, in menu order.
std::vector<Page> tutor_pages(Tutor t);

// The page's code, printed by the printer from the calls the screen view executes for this
// viewport (gt::Renderer::screen_calls). Pages of lightmaterial are two printed blocks (the
// light's position and colours, then the page's own calls) joined by a blank line.
CodeText page_code(const Scene& s, Page page, const Viewport& screen_view);

// Joins printed blocks, moving the second block's spans to their place in the joined text.
void append_code(CodeText& dst, const CodeText& src, const char* separator = "\n");

}  // namespace gt::ui
