// imgui_backend.cpp: see imgui_backend.h.
#include "imgui_backend.h"

#include <imgui.h>
#ifdef __EMSCRIPTEN__
#include <backends/imgui_impl_opengl3.h>
#else
#include <backends/imgui_impl_opengl2.h>
#endif

namespace gt::ui {

#ifdef __EMSCRIPTEN__
void imgui_gl_init() { ImGui_ImplOpenGL3_Init("#version 300 es"); }
void imgui_gl_shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
void imgui_gl_new_frame() { ImGui_ImplOpenGL3_NewFrame(); }
void imgui_gl_render(ImDrawData* d) { ImGui_ImplOpenGL3_RenderDrawData(d); }
void imgui_gl_destroy_fonts() { ImGui_ImplOpenGL3_DestroyFontsTexture(); }
#else
void imgui_gl_init() { ImGui_ImplOpenGL2_Init(); }
void imgui_gl_shutdown() { ImGui_ImplOpenGL2_Shutdown(); }
void imgui_gl_new_frame() { ImGui_ImplOpenGL2_NewFrame(); }
void imgui_gl_render(ImDrawData* d) { ImGui_ImplOpenGL2_RenderDrawData(d); }
void imgui_gl_destroy_fonts() { ImGui_ImplOpenGL2_DestroyFontsTexture(); }
#endif

}  // namespace gt::ui
