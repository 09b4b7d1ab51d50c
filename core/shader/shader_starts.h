// shader_starts.h: the programs a student's shader starts from (the Shader page's "Start from"
// and what Reset returns to), and how a shader given one stage gets the other. Text only.
//   LecturePhong: per-pixel Phong with the lecture's structure: the vertex stage passes the
//                 eye-space position and normal on, the fragment stage lights one light with
//                 reflect() and gl_FrontLightProduct[0]; GLSL 1.10, no #version line.
//   GlEquation:   gltutor's own per-pixel Phong (core/render/phong.h): GL 2.1's whole equation,
//                 every light, the half vector; what `shading: phong` draws (GLSL 1.20).
//   ShaderVersion: the Shader version page's GLSL 3.30 program (core/render/gl33.h).
#pragma once

#include <string>
#include <vector>

#include "core/state/scene.h"

namespace gt {

enum class ShaderStart { LecturePhong, GlEquation, ShaderVersion };

struct ShaderStartInfo {
    ShaderStart start;
    const char* name;   // "lecture-phong": the command line's and the state's word
    const char* label;  // "The lecture's Phong": the Shader page's
};
const std::vector<ShaderStartInfo>& shader_starts();

// Both stages of a start.
StudentShader shader_start(ShaderStart start);

// A shader given only one stage takes the other from the start it belongs with: the lecture's
// vertex stage for a fragment stage of the lecture's dialect, the Shader version's for a 3.30
// one (and the same the other way round). Both empty or both set: unchanged.
void complete_student_shader(StudentShader& s);

}  // namespace gt
