// lecture_labels.cpp: see lecture_labels.h.
#include "ui/lecture_labels.h"

namespace gt::ui {

const char* polygon_label(PolygonMode m) {
    switch (m) {
    case PolygonMode::Fill: return "fill";
    case PolygonMode::Line: return "wireframe (GL_LINE)";
    case PolygonMode::FillAndLine: return "fill + wireframe (offset)";
    }
    return "";
}

const char* shading_label(Shading s) {
    switch (s) {
    case Shading::FixedFunction: return "Gouraud (fixed function)";
    case Shading::Phong: return "Phong (GLSL, per pixel)";
    case Shading::Split: return "split: Gouraud | Phong";
    }
    return "";
}

const char* space_label(LightSpace s) {
    switch (s) {
    case LightSpace::World: return "stationary";
    case LightSpace::Object: return "moves with the object";
    case LightSpace::Eye: return "attached to the camera";
    }
    return "";
}

const char* space_code(LightSpace s) {
    switch (s) {
    case LightSpace::World: return "glLightfv(GL_POSITION) after gluLookAt: the light stays put";
    case LightSpace::Object:
        return "glPushMatrix(); glRotatef(...); glLightfv(GL_POSITION); glPopMatrix(): it turns with the model";
    case LightSpace::Eye: return "glLightfv(GL_POSITION) before gluLookAt: it moves with the eye";
    }
    return "";
}

const char* tessellation_meaning(const std::string& model) {
    if (model == "teapot") return "subdivisions per Bezier patch side";
    if (model == "torus") return "sides and rings (glutSolidTorus)";
    if (model == "sphere") return "n stacks, 2n slices";
    if (model == "cube") return "an n x n grid on each face";
    if (model == "cone" || model == "cylinder") return "n slices, n stacks";
    if (model == "plane") return "a 4n x 4n grid";
    if (model == "icosahedron") return "subdivision level (n-1)/16, 0..3";
    return "";
}

}  // namespace gt::ui
