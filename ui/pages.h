// pages.h: which part of the command list each tutor page shows.
//
// Demonstrates choosing a view onto the one command list without writing code by hand: a page
// picks calls out of gt::lower(scene) and has gt::print_code print them, so every character
// in the command window is the printer's, and every number names its parameter.
#pragma once

#include <string>
#include <vector>

#include "core/code/gl_calls.h"
#include "core/code/printer.h"
#include "core/render/render.h"
#include "core/state/scene.h"

namespace gt::ui {

enum class Page {
    Material,    // lightmaterial: Ka, Kd, Ks, Ke, Se
    LightModel,  // lightmaterial: global ambient, local viewer, two side
    Spotlight,   // lightmaterial: spot direction, exponent, cutoff, attenuation
    Position,    // lightposition: light position and gluLookAt, in the order they run
    AllCode,     // both tutors: the whole program the screen view runs, as the snippet export
    ShaderVersion,  // both tutors: the same program in OpenGL 3.3 core and GLSL 3.30 (core/render/gl33.h)
    Shader,         // both tutors: the student's own GLSL (ui/shader/shader_page.h)
};
// The pages that show the whole program (scaled to fit rather than measured for the layout).
bool is_whole_program(Page p);

const char* page_title(Page p);
// The pages of a tutor, in menu order.
std::vector<Page> tutor_pages(Tutor t);
// The page's name in a session file ("material", "light_model", "spotlight", "position",
// "all_code"), and back; false for a name no page has.
const char* page_key(Page p);
bool parse_page_key(const std::string& key, Page& out);

// The page's code, printed by the printer from the calls the screen view executes for this
// viewport (gt::Renderer::screen_calls). Pages of lightmaterial are two printed blocks (the
// light's position and colours, then the page's own calls) joined by a blank line.
// With `opt`, the light pages show light `opt.light` (GL_LIGHT0 + light), and lecture_lines
// adds a block of the lecture's calls (the light's glEnable, glShadeModel, GL_NORMALIZE, the
// light's place in the viewing transform, and glScalef/glPolygonMode/glUseProgram when used).
struct PageOptions {
    int light = 0;
    bool lecture_lines = false;
};
CodeText page_code(const Scene& s, Page page, const Viewport& screen_view, const PageOptions& opt = {});
// True when the scene uses something beyond the classic tutor: then the pages print the
// lecture's lines (the tutor turns them on for good once they have been needed).
bool uses_lecture_features(const Scene& s);
// The scenes the command window is measured with, so that it keeps its size: `s`, `s` with the
// light given before or after gluLookAt (lightposition's s), and with the lecture's lines, `s`
// with every lecture feature at its longest (f w p and the rest then do not move the views).
std::vector<Scene> layout_variants(const Scene& s, bool lecture_lines);

// Joins printed blocks, moving the second block's spans to their place in the joined text.
void append_code(CodeText& dst, const CodeText& src, const char* separator = "\n");

}  // namespace gt::ui
