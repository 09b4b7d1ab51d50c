// lecture11.cpp: the built-in lesson "lecture11", the seed lecture on OpenGL lighting, as JSON
// in the lesson format (core/lessons/lesson.h), read by the same code as a lecturer's file.
// `gltutor lesson show lecture11 --format source` prints it, a template for new lessons.
//
// The outline: flat and smooth, colour, emission, ambient (global and per light), diffuse
// (N.L), specular (half-angle, shininess), the two-light demo and its jerky blue highlight
// (tessellation, per-pixel Phong), point versus directional (w = 0), attenuation,
// spotlights, the three kinds of light motion, shaders. Each exercise's target differs from its
// start only in its free parameters (the reader checks that), and the tests prove each passes
// with the target's values and fails at its start.
#include "core/lessons/builtin_lessons.h"

#include <string>

namespace gt {

namespace {

const char* lecture11_base_json() {
    return R"json({
  "gltutor_lesson": 1,
  "title": "Lecture 11: OpenGL lighting",
  "steps": [
    {
      "title": "Lighting is an equation",
      "text": "With GL_LIGHTING on, OpenGL computes the colour of every vertex from one equation: the material's emission, plus the global ambient light times the material's ambient, plus for each light its ambient, diffuse and specular terms. This lesson takes the equation apart, one term at a time.\n\nEvery number in the code is live: drag it and watch the teapot. In an exercise you see a target picture; change the free numbers (the others are locked) until your teapot matches it, then press Check.",
      "state": { "model": { "name": "teapot", "tessellation": 10 }, "rotation": [15, -25, 0] }
    },
    {
      "title": "Flat and smooth",
      "text": "glShadeModel(GL_FLAT) gives each triangle a single colour, the one computed at one of its vertices: you see every facet. glShadeModel(GL_SMOOTH), Gouraud shading, computes the colour at each vertex and blends it across the triangle.\n\nThe teapot here is coarse (6 steps per patch side) so that the facets show. Press f to switch between the two.",
      "state": { "model": { "name": "teapot", "tessellation": 6 }, "rotation": [15, -25, 0], "shade_model": "flat" }
    },
    {
      "title": "Exercise: smooth the teapot",
      "text": "Make this faceted teapot look like the target: the same triangles, but without visible facets.",
      "state": { "model": { "name": "teapot", "tessellation": 6 }, "rotation": [15, -25, 0], "shade_model": "flat" },
      "target": { "shade_model": "smooth" },
      "free": ["shade_model"],
      "hints": ["Only one call is free: glShadeModel.", "GL_SMOOTH blends the vertex colours across each triangle."]
    },
    {
      "title": "Exercise: colour comes from the material",
      "text": "With lighting on, glColor does nothing: the colour you see is the light's colour times the material's reflectance. The light is white, so the teapot has the colour of its material. Make it the target's red.",
      "state": {
        "model": { "name": "teapot", "tessellation": 10 }, "rotation": [15, -25, 0],
        "material": { "front": { "ambient": [0.2, 0.2, 0.2, 1], "diffuse": [0.8, 0.8, 0.8, 1], "specular": [0, 0, 0, 1], "shininess": 0 } }
      },
      "target": { "material": { "front": { "diffuse": [0.8, 0.15, 0.1, 1] } } },
      "free": ["material.front.diffuse"],
      "hints": ["The lit side of the target is red: keep red high.", "Lower green and blue of GL_DIFFUSE; alpha does not matter here."]
    },
    {
      "title": "Exercise: emission, a glow of its own",
      "text": "GL_EMISSION is light the surface gives off itself: it is added whatever the lights do. Here every light is off and there is no ambient light, so the teapot is black. Make it glow like the target.\n\nThe gotcha: emission lights nothing else, and a light source has no shape. You never see a light itself: to show a lamp, create geometry (a small sphere) with emission where the light is.",
      "state": {
        "model": { "name": "teapot", "tessellation": 10 }, "rotation": [15, -25, 0],
        "lights": [ { "enabled": false } ],
        "light_model": { "ambient": [0, 0, 0, 1] }
      },
      "target": { "material": { "front": { "emission": [0.5, 0.3, 0.05, 1] } } },
      "free": ["material.front.emission"],
      "hints": ["Only GL_EMISSION is free: the lights stay off.", "The glow is orange: much red, some green, hardly any blue.",
                "Emission is flat: one colour over the whole teapot, no shading at all."]
    },
    {
      "title": "Exercise: ambient light everywhere",
      "text": "GL_LIGHT_MODEL_AMBIENT is light from nowhere in particular, bounced around the room: it reaches every side equally and is multiplied by the material's GL_AMBIENT. Without it, the side turned away from the light is black. Lift the dark side to the target's brightness.",
      "state": {
        "model": { "name": "teapot", "tessellation": 10 }, "rotation": [15, -25, 0],
        "light_model": { "ambient": [0, 0, 0, 1] },
        "material": { "front": { "ambient": [0.8, 0.6, 0.4, 1], "diffuse": [0.8, 0.6, 0.4, 1], "specular": [0, 0, 0, 1], "shininess": 0 } }
      },
      "target": { "light_model": { "ambient": [0.35, 0.35, 0.35, 1] } },
      "free": ["light_model.ambient"],
      "hints": ["Look at the side of the teapot away from the light.", "The target's ambient light is grey: red, green and blue equal."]
    },
    {
      "title": "Exercise: the ambient of a light",
      "text": "Each light has its own GL_AMBIENT as well. It adds to the global ambient, but only while that light is on, which makes it the right tool for the bounce light of one lamp: a warm lamp gives a warm bounce.\n\nWhy does a light have three colours, ambient, diffuse and specular? They stand for three paths the light takes: bounced around the room, scattered by the surface, mirrored toward the eye. Real light has one colour; three give the artist control. Give light 0 the target's warm ambient.",
      "state": {
        "model": { "name": "teapot", "tessellation": 10 }, "rotation": [15, -25, 0],
        "light_model": { "ambient": [0, 0, 0, 1] },
        "material": { "front": { "ambient": [0.7, 0.7, 0.7, 1], "diffuse": [0.6, 0.6, 0.6, 1], "specular": [0, 0, 0, 1], "shininess": 0 } }
      },
      "target": { "lights": [ { "ambient": [0.4, 0.25, 0.1, 1] } ] },
      "free": ["lights[0].ambient"],
      "hints": ["The dark side of the target is brown, not black.", "Warm means more red than green, more green than blue."]
    },
    {
      "title": "Exercise: diffuse, N dot L",
      "text": "The diffuse term is max(N.L, 0) times the light's and the material's GL_DIFFUSE: N is the surface normal, L the direction to the light. It is brightest where the surface faces the light and zero from 90 degrees on, and it is the same from wherever you look. Move the light so that the lit side matches the target.",
      "state": {
        "model": { "name": "teapot", "tessellation": 10 }, "rotation": [15, -25, 0],
        "material": { "front": { "ambient": [0.2, 0.2, 0.2, 1], "diffuse": [0.8, 0.8, 0.8, 1], "specular": [0, 0, 0, 1], "shininess": 0 } }
      },
      "target": { "lights": [ { "position": [2, -1.5, 2, 1] } ] },
      "free": ["lights[0].position[0]", "lights[0].position[1]"],
      "hints": ["In the target the light comes from the lower right.", "The light is at (x, y, 2): drag x and y of GL_POSITION."]
    },
    {
      "title": "Specular: the half-angle",
      "text": "The specular term makes the highlight: max(N.H, 0) to the power GL_SHININESS, times the light's and the material's GL_SPECULAR. H, the half-angle vector, lies halfway between the direction to the light and the direction to the eye, so unlike diffuse the highlight moves when the eye moves. Where N points along H, the surface mirrors the light into the eye.\n\nDrag the light and watch the highlight follow.",
      "state": {
        "model": { "name": "teapot", "tessellation": 16 }, "rotation": [15, -25, 0],
        "material": { "front": { "ambient": [0.1, 0.1, 0.2, 1], "diffuse": [0.3, 0.3, 0.6, 1], "specular": [1, 1, 1, 1], "shininess": 20 } }
      }
    },
    {
      "title": "Exercise: shininess",
      "text": "What happens when we make the surface less shiny? GL_SHININESS is the exponent of N.H: the higher it is, the faster the highlight falls off, so the smaller and sharper it gets. This teapot is dull. Make its highlight match the target's.",
      "state": {
        "model": { "name": "teapot", "tessellation": 16 }, "rotation": [15, -25, 0],
        "material": { "front": { "ambient": [0.1, 0.1, 0.2, 1], "diffuse": [0.3, 0.3, 0.6, 1], "specular": [1, 1, 1, 1], "shininess": 4 } }
      },
      "target": { "material": { "front": { "shininess": 60 } } },
      "free": ["material.front.shininess"],
      "hints": ["The target's highlight is small and sharp.", "Shininess goes from 0 to 128; the target's is nearer the top than the bottom."]
    },
    {
      "title": "Exercise: make it gold",
      "text": "Now the whole material. Drag the material's numbers until your teapot looks like the target's gold: its ambient, diffuse and specular reflectances and its shininess.",
      "state": { "model": { "name": "teapot", "tessellation": 16 }, "rotation": [15, -25, 0] },
      "target": {
        "material": { "front": { "ambient": [0.24725, 0.1995, 0.0745, 1], "diffuse": [0.75164, 0.60648, 0.22648, 1],
                                  "specular": [0.628281, 0.555802, 0.366065, 1], "shininess": 51.2 } }
      },
      "free": ["material.front.ambient", "material.front.diffuse", "material.front.specular", "material.front.shininess"],
      "hints": ["Gold reflects red and green, hardly any blue.", "Its highlight is golden too: the specular is not white, and it is small.",
                "The classic materials are in the Material menu: one of them is the answer."]
    },
    {
      "title": "Two lights, one jerky highlight",
      "text": "Two lights on a teapot: light 0 has an orange highlight, light 1 a blue one; both are lamps just beside the eye. Turn the teapot or move a light and watch.\n\nThe question: why is the blue highlight jerky, even with smooth shading, while the orange one is smooth? (Look at where each one falls, and at the triangles under it: press w for the wireframe.)",
      "state": {
        "model": { "name": "teapot", "tessellation": 10 }, "light_space": "eye", "clear_color": [0, 0, 0, 1], "camera": { "eye": [0, 0, 2] },
        "lights": [
          { "position": [0.5, 0, 0, 1], "ambient": [0, 0, 0, 1], "diffuse": [0.2, 0.2, 0.2, 1], "specular": [1, 0.5, 0, 1] },
          { "enabled": true, "position": [0, -0.5, 0, 1], "diffuse": [0.5, 0.5, 0.5, 1], "specular": [0, 0.5, 1, 1] }
        ],
        "material": { "front": { "ambient": [1, 1, 1, 1], "diffuse": [0.5, 0.5, 0.5, 1], "specular": [1, 1, 1, 1], "emission": [0, 0, 0, 1], "shininess": 100 } }
      }
    },
    {
      "title": "Exercise: more triangles",
      "text": "Gouraud shading evaluates the equation only at the vertices and blends between them. With shininess 100 the blue highlight is smaller than a triangle: it appears where it happens to hit a vertex and vanishes in between. More vertices sample it more finely. Raise the tessellation until both highlights match the target.",
      "state": {
        "model": { "name": "teapot", "tessellation": 4 }, "light_space": "eye", "clear_color": [0, 0, 0, 1], "camera": { "eye": [0, 0, 2] },
        "lights": [
          { "position": [0.5, 0, 0, 1], "ambient": [0, 0, 0, 1], "diffuse": [0.2, 0.2, 0.2, 1], "specular": [1, 0.5, 0, 1] },
          { "enabled": true, "position": [0, -0.5, 0, 1], "diffuse": [0.5, 0.5, 0.5, 1], "specular": [0, 0.5, 1, 1] }
        ],
        "material": { "front": { "ambient": [1, 1, 1, 1], "diffuse": [0.5, 0.5, 0.5, 1], "specular": [1, 1, 1, 1], "emission": [0, 0, 0, 1], "shininess": 100 } }
      },
      "target": { "model": { "tessellation": 40 } },
      "free": ["model.tessellation"],
      "pass": 1.0,
      "hints": ["Only model.tessellation is free.", "The target is finely tessellated: far more than 10 steps per patch side."]
    },
    {
      "title": "Exercise: per-pixel Phong",
      "text": "The other answer: evaluate the equation at every pixel instead of every vertex. A GLSL program interpolates the normal across each triangle and computes the light per fragment (Phong shading), with the very same gl_LightSource[] values. Keep the coarse teapot, change who evaluates the lighting, and match the target.",
      "state": {
        "model": { "name": "teapot", "tessellation": 4 }, "light_space": "eye", "clear_color": [0, 0, 0, 1], "camera": { "eye": [0, 0, 2] },
        "lights": [
          { "position": [0.5, 0, 0, 1], "ambient": [0, 0, 0, 1], "diffuse": [0.2, 0.2, 0.2, 1], "specular": [1, 0.5, 0, 1] },
          { "enabled": true, "position": [0, -0.5, 0, 1], "diffuse": [0.5, 0.5, 0.5, 1], "specular": [0, 0.5, 1, 1] }
        ],
        "material": { "front": { "ambient": [1, 1, 1, 1], "diffuse": [0.5, 0.5, 0.5, 1], "specular": [1, 1, 1, 1], "emission": [0, 0, 0, 1], "shininess": 100 } }
      },
      "target": { "shading": "phong" },
      "free": ["shading"],
      "pass": 1.0,
      "hints": ["The tessellation is locked this time.", "shading is fixed (per vertex), phong (per pixel) or split (both, side by side)."]
    },
    {
      "title": "Exercise: point or directional",
      "text": "GL_POSITION has four numbers, x y z w. With w = 1 the light is a point at (x, y, z): every point of the surface sees it from a different direction, and it can be near. With w = 0 it is a direction: parallel rays from infinitely far away, like the sun, arriving from (x, y, z). Here a lamp hangs close to the teapot. Make it the sun.",
      "state": {
        "model": { "name": "teapot", "tessellation": 16 }, "rotation": [15, -25, 0],
        "lights": [ { "position": [0.4, 1.2, 1, 1] } ],
        "material": { "front": { "ambient": [0.2, 0.2, 0.2, 1], "diffuse": [0.8, 0.7, 0.5, 1], "specular": [0.5, 0.5, 0.5, 1], "shininess": 30 } }
      },
      "target": { "lights": [ { "position": [0.4, 1.2, 1, 0] } ] },
      "free": ["lights[0].position[3]"],
      "hints": ["Only the fourth number, w, is free.", "Sunlight: the rays are parallel, the light is at infinity."]
    },
    {
      "title": "Exercise: attenuation",
      "text": "A point light can fade with the distance d to it: its contribution is divided by constant + linear d + quadratic d squared (GL_CONSTANT_ATTENUATION and the others). A directional light never fades: there is no distance to it. The lamp in the target fades; dim yours the same way.",
      "state": {
        "model": { "name": "teapot", "tessellation": 16 }, "rotation": [15, -25, 0],
        "lights": [ { "position": [0.4, 1.2, 1, 1] } ],
        "material": { "front": { "ambient": [0.2, 0.2, 0.2, 1], "diffuse": [0.8, 0.7, 0.5, 1], "specular": [0.5, 0.5, 0.5, 1], "shininess": 30 } }
      },
      "target": { "lights": [ { "quadratic_attenuation": 0.8 } ] },
      "free": ["lights[0].constant_attenuation", "lights[0].linear_attenuation", "lights[0].quadratic_attenuation"],
      "hints": ["The target is darker, most of all where the teapot is far from the lamp.",
                "Keep the constant at 1 and try the quadratic term: light spreads over a sphere, so it fades with d squared."]
    },
    {
      "title": "Exercise: a spotlight",
      "text": "GL_SPOT_CUTOFF turns a point light into a spotlight: it lights only a cone around GL_SPOT_DIRECTION, the cutoff being the cone's half-angle in degrees (0 to 90; 180 means no spotlight). GL_SPOT_EXPONENT makes it fade from the axis to the edge. The spotlight here shines down on a plane; make its pool of light the target's.\n\nTessellation matters again: the cone is evaluated per vertex, and a plane of two triangles would get no pool at all.",
      "state": {
        "model": { "name": "plane", "tessellation": 32 }, "rotation": [-60, 0, 0],
        "lights": [ { "position": [0, 0, 1.5, 1], "spot_direction": [0, 0, -1], "spot_cutoff": 60, "spot_exponent": 0 } ],
        "light_model": { "ambient": [0.1, 0.1, 0.1, 1] },
        "light_space": "object",
        "material": { "front": { "ambient": [0.2, 0.2, 0.2, 1], "diffuse": [0.8, 0.8, 0.8, 1], "specular": [0, 0, 0, 1], "shininess": 0 } }
      },
      "target": { "lights": [ { "spot_cutoff": 25, "spot_exponent": 8 } ] },
      "free": ["lights[0].spot_cutoff", "lights[0].spot_exponent"],
      "pass": 5.0,
      "hints": ["The target's pool of light is smaller, and softer at its edge.", "A smaller cutoff narrows the cone; the exponent softens its edge."]
    },
    {
      "title": "Three kinds of light motion",
      "text": "Where glLightfv(GL_LIGHT0, GL_POSITION, ...) runs decides how the light moves, because the position is multiplied by the modelview matrix in effect at that moment:\n- after gluLookAt, the light stays put in the world (a lamp on the ceiling);\n- before gluLookAt, it moves with the eye (a miner's lamp, at (0, 0, 0, 1));\n- with the model's rotation, between glPushMatrix and glPopMatrix, it moves with the model.\nThe lightposition tutor shows each from outside; s swaps the order there.",
      "state": { "model": { "name": "teapot", "tessellation": 10 }, "rotation": [15, -25, 0] }
    },
    {
      "title": "Exercise: the light turns with the model",
      "text": "The teapot has been turned by 80 degrees about y. In the target the light turned with it, as if it were fixed to the teapot. Choose where GL_POSITION is given.",
      "state": {
        "model": { "name": "teapot", "tessellation": 10 }, "rotation": [0, 80, 0],
        "material": { "front": { "ambient": [0.2, 0.2, 0.2, 1], "diffuse": [0.8, 0.8, 0.8, 1], "specular": [0.6, 0.6, 0.6, 1], "shininess": 30 } }
      },
      "target": { "light_space": "object" },
      "free": ["light_space"],
      "hints": ["light_space is world, eye or object.", "Moving with the model means being multiplied by the model's rotation."]
    },
    {
      "title": "Shaders",
      "text": "Everything so far, fixed function did for you. Since OpenGL 3.1 core there is no fixed function: you write the equation yourself, in GLSL. Press v for the Shader version: the same program as OpenGL 3.3 core code, every fixed-function call shown above the code that replaces it, the numbers still draggable, and below it the GLSL that evaluates emission, ambient, diffuse and specular from uniforms named after the arrays you dragged.\n\nHere the left half is Gouraud (per vertex) and the right half per-pixel Phong, on the same coarse teapot. The next steps hand you the shader itself, on the Shader page (h): you write the equation, and gltutor compares your picture with GL's.",
      "state": {
        "model": { "name": "teapot", "tessellation": 6 }, "rotation": [15, -25, 0], "shading": "split",
        "lights": [ { "position": [0, 1, 3, 1] } ],
        "material": { "front": { "ambient": [0.1, 0.1, 0.2, 1], "diffuse": [0.3, 0.3, 0.6, 1], "specular": [1, 1, 1, 1], "shininess": 60 } }
      }
    }
  ]
})json";
}

}  // namespace

const char* lecture11_json() {
    // The shader exercises (lecture11_shaders.cpp) follow "Shaders", the last step above.
    static const std::string text = [] {
        std::string base = lecture11_base_json();
        const size_t end = base.rfind("\n  ]\n}");
        return base.substr(0, end) + lecture11_shader_steps() + base.substr(end);
    }();
    return text.c_str();
}

}  // namespace gt
