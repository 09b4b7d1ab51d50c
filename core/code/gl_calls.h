// gl_calls.h: the one source of truth. A Scene is lowered to a list of GL calls; executing the
// list is the only way lighting state reaches GL, and printing it is the only way code is
// shown or exported. If the two ever diverged, the tutor would lie to students.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/state/scene.h"

namespace gt {

enum class GlFn : uint8_t {
    ClearColor,     // v[0..3]
    MatrixMode,     // target = GL_PROJECTION / GL_MODELVIEW
    LoadIdentity,
    Perspective,    // gluPerspective(v0 fovy, aspect (printed as a name), v2 near, v3 far)
    LookAt,         // gluLookAt: v = eye; v2 = center; v3 = up (see GlCall::v9)
    PushMatrix,
    PopMatrix,
    Rotatef,        // v0 angle, v1..3 axis
    Translatef,     // v0..2
    Scalef,         // v0..2
    Lightfv,        // target = GL_LIGHTi, pname, n values
    Lightf,         // target = GL_LIGHTi, pname, v0
    Materialfv,     // target = GL_FRONT / GL_BACK / GL_FRONT_AND_BACK
    Materialf,
    LightModelfv,   // pname, v[0..3]
    LightModeli,    // pname, v0 (GL_TRUE / GL_FALSE)
    Enable,         // target = capability
    Disable,
    ShadeModel,     // target = GL_SMOOTH / GL_FLAT
    Clear,          // glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    PolygonMode,    // glPolygonMode(GL_FRONT_AND_BACK, target = GL_FILL / GL_LINE)
    PolygonOffset,  // v0 factor, v1 units
    Color3f,        // v0..2 (unlit drawing: the wireframe overlay)
    DrawModel,      // draw_model(): the model's triangles (a display list of vertex arrays)
    UseProgram,     // v0: 0 fixed function, 1 the per-pixel Phong program, 2 the student's
    Uniform1i,      // array_name = uniform name, v0 = value, v1 = which program (as UseProgram)
    Scissor,        // v0..3 = x, y, width, height (the Gouraud | Phong split)
};

// Which part of the program a call belongs to. The world-space view runs the lighting part
// of the screen view's list under its own camera; the projection part is the screen view's.
enum class GlSection : uint8_t { Setup, Projection, Lighting, View, Model };

struct GlCall {
    GlFn fn{};
    GlSection section = GlSection::Lighting;
    uint32_t target = 0;       // GL_LIGHT0, GL_FRONT, GL_PROJECTION, capability, ...
    uint32_t pname = 0;        // GL_POSITION, GL_SHININESS, ...
    int n = 0;                 // number of values used
    std::array<float, 9> v{};  // values (gluLookAt uses all nine)
    std::string array_name;    // "light_pos": the C array the values are declared in
    std::string param_path;    // "lights[0].position": which parameter the values edit
};

struct LowerOptions {
    float aspect = 1.0f;  // viewport width / height, for gluPerspective
    // The viewport in window coordinates, for the scissor rectangles of the split view.
    int viewport_x = 0, viewport_y = 0, viewport_width = 512, viewport_height = 512;
};

// The complete list of GL calls that set up and light one screen-space frame of `scene`:
// clear colour, projection, lighting state, viewing transform with the light positions where
// the tutor puts them, and the model's rotation. Drawing the mesh follows it.
std::vector<GlCall> lower(const Scene& scene, const LowerOptions& opt = {});

// The GL enum's C name ("GL_SPOT_CUTOFF") for printing.
const char* gl_enum_name(uint32_t e);

}  // namespace gt
