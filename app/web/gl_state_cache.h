// gl_state_cache.h: the page's answers to the GL state queries that ImGui's renderer backend
// makes, from the values last set, without asking the GPU process.
#pragma once

namespace gt {

// Call once, with the canvas's WebGL context current (after glfwMakeContextCurrent).
void cache_gl_state_queries();

}  // namespace gt
