// imgui_backend.h: Dear ImGui's renderer backend, one name for both builds: OpenGL 2 on the
// desktop (fixed function draws the views there), OpenGL 3 in its WebGL 2 dialect in the web
// page. TutorApp starts it and rebuilds its fonts; the compositor draws with it.
#pragma once

struct ImDrawData;

namespace gt::ui {

void imgui_gl_init();
void imgui_gl_shutdown();
void imgui_gl_new_frame();
void imgui_gl_render(ImDrawData* draw_data);
void imgui_gl_destroy_fonts();  // the next imgui_gl_new_frame uploads the atlas again

}  // namespace gt::ui
