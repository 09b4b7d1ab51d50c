// gl_calls.cpp: lowering a Scene to the GL command list, in the order it executes.
#include "core/code/gl_calls.h"

#include <GL/gl.h>

namespace gt {

namespace {

struct Builder {
    std::vector<GlCall> calls;
    GlSection section = GlSection::Setup;

    GlCall& add(GlFn fn, uint32_t target = 0, uint32_t pname = 0) {
        GlCall c;
        c.fn = fn;
        c.section = section;
        c.target = target;
        c.pname = pname;
        calls.push_back(std::move(c));
        return calls.back();
    }
    template <size_t N>
    GlCall& vec(GlFn fn, uint32_t target, uint32_t pname, const std::array<float, N>& v,
                std::string array_name, std::string path) {
        GlCall& c = add(fn, target, pname);
        c.n = static_cast<int>(N);
        for (size_t i = 0; i < N; ++i) c.v[i] = v[i];
        c.array_name = std::move(array_name);
        c.param_path = std::move(path);
        return c;
    }
    GlCall& scalar(GlFn fn, uint32_t target, uint32_t pname, float v, std::string name,
                   std::string path) {
        GlCall& c = add(fn, target, pname);
        c.n = 1;
        c.v[0] = v;
        c.array_name = std::move(name);
        c.param_path = std::move(path);
        return c;
    }
};

// light_pos for light 0, as the classic tutors name it; light1_pos for the others.
std::string light_var(int i, const char* what) {
    return (i == 0 ? std::string("light_") : "light" + std::to_string(i) + "_") + what;
}
std::string light_path(int i, const char* field) {
    return "lights[" + std::to_string(i) + "]." + field;
}

void light_positions(Builder& b, const Scene& s) {
    for (int i = 0; i < kMaxLights; ++i) {
        const Light& l = s.lights[i];
        if (!l.enabled) continue;
        const uint32_t li = GL_LIGHT0 + i;
        b.vec(GlFn::Lightfv, li, GL_POSITION, l.position, light_var(i, "pos"),
              light_path(i, "position"));
        // The spot direction is transformed by the modelview too, so it goes with the position.
        if (l.is_spot())
            b.vec(GlFn::Lightfv, li, GL_SPOT_DIRECTION, l.spot_direction,
                  i == 0 ? "spot_direction" : light_var(i, "spot_direction"),
                  light_path(i, "spot_direction"));
    }
}

void material(Builder& b, uint32_t face, const Material& m, const char* prefix,
              const std::string& path) {
    const std::string p = prefix;
    b.vec(GlFn::Materialfv, face, GL_AMBIENT, m.ambient, p + "Ka", path + "ambient");
    b.vec(GlFn::Materialfv, face, GL_DIFFUSE, m.diffuse, p + "Kd", path + "diffuse");
    b.vec(GlFn::Materialfv, face, GL_SPECULAR, m.specular, p + "Ks", path + "specular");
    b.vec(GlFn::Materialfv, face, GL_EMISSION, m.emission, p + "Ke", path + "emission");
    b.scalar(GlFn::Materialf, face, GL_SHININESS, m.shininess, p + "Se", path + "shininess");
}

}  // namespace

namespace {

// Rotations of the model (and of a light that moves with it).
void model_rotation(Builder& b, const Scene& s) {
    static const std::array<std::array<float, 3>, 3> axes = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    for (int a = 0; a < 3; ++a) {
        if (s.rotation[a] == 0) continue;
        GlCall& c = b.add(GlFn::Rotatef);
        c.n = 4;
        c.v = {s.rotation[a], axes[a][0], axes[a][1], axes[a][2], 0, 0, 0, 0, 0};
        c.param_path = "rotation";
    }
}

// Who draws the model: fixed function, gltutor's per-pixel Phong program, or the student's own
// (GlCall::v[0] of UseProgram: 0, 1, 2).
enum class Program { Fixed = 0, Phong = 1, Student = 2 };

// The model drawn once, by fixed function or by a program.
void draw_with(Builder& b, const Scene& s, Program program) {
    if (program != Program::Fixed) {
        b.add(GlFn::UseProgram).v[0] = static_cast<float>(program);
        // GLSL 1.20 has no built-in for these three switches: the program takes them as uniforms
        // (a student's program that declares none of them ignores them).
        auto uni = [&](const char* name, float v, const char* path) {
            GlCall& c = b.add(GlFn::Uniform1i);
            c.n = 1;
            c.v[0] = v;
            c.v[1] = static_cast<float>(program);
            c.array_name = name;
            c.param_path = path;
        };
        uni("local_viewer", s.light_model.local_viewer, "light_model.local_viewer");
        uni("two_side", s.light_model.two_side, "light_model.two_side");
        int mask = 0;
        for (int i = 0; i < kMaxLights; ++i) mask |= s.lights[i].enabled ? 1 << i : 0;
        uni("lights_enabled", static_cast<float>(mask), "");
    }
    b.add(GlFn::DrawModel);
    if (program != Program::Fixed) b.add(GlFn::UseProgram).v[0] = 0;
}

void draw_shaded(Builder& b, const Scene& s, const LowerOptions& opt) {
    // A student's shader draws the model whatever `shading` says, but in the split view, whose
    // left half stays GL's own (Gouraud) beside it.
    const Program per_pixel = s.shader.active() ? Program::Student : Program::Phong;
    if (s.shading != Shading::Split) {
        draw_with(b, s, s.shader.active() || s.shading == Shading::Phong ? per_pixel : Program::Fixed);
        return;
    }
    // Left half fixed-function Gouraud, right half per-pixel Phong, on the same viewport.
    const int half = opt.viewport_width / 2;
    auto scissor = [&](int x, int w) {
        GlCall& c = b.add(GlFn::Scissor);
        c.n = 4;
        c.v = {static_cast<float>(x), static_cast<float>(opt.viewport_y), static_cast<float>(w),
               static_cast<float>(opt.viewport_height), 0, 0, 0, 0, 0};
    };
    b.add(GlFn::Enable, GL_SCISSOR_TEST);
    scissor(opt.viewport_x, half);
    draw_with(b, s, Program::Fixed);
    scissor(opt.viewport_x + half, opt.viewport_width - half);
    draw_with(b, s, per_pixel);
    scissor(opt.viewport_x, opt.viewport_width);
}

}  // namespace

std::vector<GlCall> lower(const Scene& scene, const LowerOptions& opt) {
    Builder b;
    // Terms switched off are zeroed here, so the code shown is the code that runs.
    const Scene s = isolate_terms(scene);

    b.section = GlSection::Setup;
    b.vec(GlFn::ClearColor, 0, 0, s.clear_color, "", "clear_color");
    b.add(GlFn::Clear);
    b.add(GlFn::Enable, GL_DEPTH_TEST);

    b.section = GlSection::Projection;
    b.add(GlFn::MatrixMode, GL_PROJECTION);
    b.add(GlFn::LoadIdentity);
    {
        GlCall& c = b.add(GlFn::Perspective);
        c.n = 4;
        c.v = {s.camera.fovy, opt.aspect, s.camera.znear, s.camera.zfar, 0, 0, 0, 0, 0};
        c.param_path = "camera";
    }

    b.section = GlSection::Lighting;
    for (int i = 0; i < kMaxLights; ++i) {
        const Light& l = s.lights[i];
        if (!l.enabled) continue;
        const uint32_t li = GL_LIGHT0 + i;
        b.vec(GlFn::Lightfv, li, GL_AMBIENT, l.ambient, light_var(i, "Ka"), light_path(i, "ambient"));
        b.vec(GlFn::Lightfv, li, GL_DIFFUSE, l.diffuse, light_var(i, "Kd"), light_path(i, "diffuse"));
        b.vec(GlFn::Lightfv, li, GL_SPECULAR, l.specular, light_var(i, "Ks"),
              light_path(i, "specular"));
        const std::string pre = i == 0 ? "" : "light" + std::to_string(i) + "_";
        b.scalar(GlFn::Lightf, li, GL_SPOT_EXPONENT, l.spot_exponent, pre + "spot_exponent",
                 light_path(i, "spot_exponent"));
        b.scalar(GlFn::Lightf, li, GL_SPOT_CUTOFF, l.spot_cutoff, pre + "spot_cutoff",
                 light_path(i, "spot_cutoff"));
        b.scalar(GlFn::Lightf, li, GL_CONSTANT_ATTENUATION, l.constant_attenuation, pre + "Kc",
                 light_path(i, "constant_attenuation"));
        b.scalar(GlFn::Lightf, li, GL_LINEAR_ATTENUATION, l.linear_attenuation, pre + "Kl",
                 light_path(i, "linear_attenuation"));
        b.scalar(GlFn::Lightf, li, GL_QUADRATIC_ATTENUATION, l.quadratic_attenuation, pre + "Kq",
                 light_path(i, "quadratic_attenuation"));
    }
    material(b, GL_FRONT, s.front, "material_", "material.front.");
    if (s.light_model.two_side) material(b, GL_BACK, s.back, "back_material_", "material.back.");
    b.vec(GlFn::LightModelfv, 0, GL_LIGHT_MODEL_AMBIENT, s.light_model.ambient, "lmodel_Ka",
          "light_model.ambient");
    b.scalar(GlFn::LightModeli, 0, GL_LIGHT_MODEL_LOCAL_VIEWER, s.light_model.local_viewer ? 1 : 0,
             "", "light_model.local_viewer");
    b.scalar(GlFn::LightModeli, 0, GL_LIGHT_MODEL_TWO_SIDE, s.light_model.two_side ? 1 : 0, "",
             "light_model.two_side");
    b.add(GlFn::Enable, GL_LIGHTING);
    for (int i = 0; i < kMaxLights; ++i) {
        GlCall& c = b.add(s.lights[i].enabled ? GlFn::Enable : GlFn::Disable, GL_LIGHT0 + i);
        c.param_path = light_path(i, "enabled");
    }
    b.add(GlFn::ShadeModel, s.shade_model == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH).param_path =
        "shade_model";
    if (s.normalize) b.add(GlFn::Enable, GL_NORMALIZE).param_path = "normalize";

    b.section = GlSection::View;
    b.add(GlFn::MatrixMode, GL_MODELVIEW);
    b.add(GlFn::LoadIdentity);
    if (s.light_space == LightSpace::Eye) light_positions(b, s);
    {
        GlCall& c = b.add(GlFn::LookAt);
        c.n = 9;
        const Camera& cam = s.camera;
        c.v = {cam.eye[0],    cam.eye[1],    cam.eye[2], cam.center[0], cam.center[1],
               cam.center[2], cam.up[0],     cam.up[1],  cam.up[2]};
        c.param_path = "camera";
    }
    if (s.light_space == LightSpace::World) light_positions(b, s);
    if (s.light_space == LightSpace::Object) {
        // The light moves with the model: position it under the model's own transformation.
        b.add(GlFn::PushMatrix);
        model_rotation(b, s);
        light_positions(b, s);
        b.add(GlFn::PopMatrix);
    }

    b.section = GlSection::Model;
    model_rotation(b, s);
    if (s.model_scale != Vec3{1, 1, 1}) {
        GlCall& c = b.add(GlFn::Scalef);
        c.n = 3;
        c.v = {s.model_scale[0], s.model_scale[1], s.model_scale[2], 0, 0, 0, 0, 0, 0};
        c.param_path = "model_scale";
    }
    switch (s.polygon_mode) {
    case PolygonMode::Fill: draw_shaded(b, s, opt); break;
    case PolygonMode::Line:
        b.add(GlFn::PolygonMode, GL_LINE).param_path = "polygon_mode";
        draw_shaded(b, s, opt);
        b.add(GlFn::PolygonMode, GL_FILL);
        break;
    case PolygonMode::FillAndLine: {
        // Push the filled surface back a little so the lines drawn on top win the depth test.
        b.add(GlFn::Enable, GL_POLYGON_OFFSET_FILL).param_path = "polygon_mode";
        GlCall& off = b.add(GlFn::PolygonOffset);
        off.n = 2;
        off.v[0] = 1;
        off.v[1] = 1;
        draw_shaded(b, s, opt);
        b.add(GlFn::Disable, GL_POLYGON_OFFSET_FILL);
        b.add(GlFn::Disable, GL_LIGHTING);
        GlCall& col = b.add(GlFn::Color3f);
        col.n = 3;
        col.v[0] = col.v[1] = col.v[2] = 0.9f;
        b.add(GlFn::PolygonMode, GL_LINE);
        b.add(GlFn::DrawModel);
        b.add(GlFn::PolygonMode, GL_FILL);
        b.add(GlFn::Enable, GL_LIGHTING);
        break;
    }
    }
    // Values the isolation zeroed are not the scene's: they cannot be dragged.
    for (GlCall& c : b.calls) {
        const std::string& p = c.param_path;
        const bool off = (!scene.terms.emission && p.ends_with(".emission")) ||
                         (!scene.terms.ambient && p.starts_with("material.") && p.ends_with(".ambient")) ||
                         (!scene.terms.diffuse && p.starts_with("material.") && p.ends_with(".diffuse")) ||
                         (!scene.terms.specular && p.starts_with("material.") && p.ends_with(".specular"));
        if (off) c.param_path.clear();
    }
    return b.calls;
}

const char* gl_enum_name(uint32_t e) {
    switch (e) {
    case GL_LIGHT0: return "GL_LIGHT0";
    case GL_LIGHT1: return "GL_LIGHT1";
    case GL_LIGHT2: return "GL_LIGHT2";
    case GL_LIGHT3: return "GL_LIGHT3";
    case GL_LIGHT4: return "GL_LIGHT4";
    case GL_LIGHT5: return "GL_LIGHT5";
    case GL_LIGHT6: return "GL_LIGHT6";
    case GL_LIGHT7: return "GL_LIGHT7";
    case GL_POSITION: return "GL_POSITION";
    case GL_AMBIENT: return "GL_AMBIENT";
    case GL_DIFFUSE: return "GL_DIFFUSE";
    case GL_SPECULAR: return "GL_SPECULAR";
    case GL_EMISSION: return "GL_EMISSION";
    case GL_SHININESS: return "GL_SHININESS";
    case GL_SPOT_DIRECTION: return "GL_SPOT_DIRECTION";
    case GL_SPOT_EXPONENT: return "GL_SPOT_EXPONENT";
    case GL_SPOT_CUTOFF: return "GL_SPOT_CUTOFF";
    case GL_CONSTANT_ATTENUATION: return "GL_CONSTANT_ATTENUATION";
    case GL_LINEAR_ATTENUATION: return "GL_LINEAR_ATTENUATION";
    case GL_QUADRATIC_ATTENUATION: return "GL_QUADRATIC_ATTENUATION";
    case GL_FRONT: return "GL_FRONT";
    case GL_BACK: return "GL_BACK";
    case GL_FRONT_AND_BACK: return "GL_FRONT_AND_BACK";
    case GL_LIGHT_MODEL_AMBIENT: return "GL_LIGHT_MODEL_AMBIENT";
    case GL_LIGHT_MODEL_LOCAL_VIEWER: return "GL_LIGHT_MODEL_LOCAL_VIEWER";
    case GL_LIGHT_MODEL_TWO_SIDE: return "GL_LIGHT_MODEL_TWO_SIDE";
    case GL_LIGHTING: return "GL_LIGHTING";
    case GL_DEPTH_TEST: return "GL_DEPTH_TEST";
    case GL_NORMALIZE: return "GL_NORMALIZE";
    case GL_SMOOTH: return "GL_SMOOTH";
    case GL_FLAT: return "GL_FLAT";
    case GL_PROJECTION: return "GL_PROJECTION";
    case GL_MODELVIEW: return "GL_MODELVIEW";
    case GL_LINE: return "GL_LINE";
    case GL_FILL: return "GL_FILL";
    case GL_POLYGON_OFFSET_FILL: return "GL_POLYGON_OFFSET_FILL";
    case GL_SCISSOR_TEST: return "GL_SCISSOR_TEST";
    default: return "GL_INVALID_ENUM";
    }
}

}  // namespace gt
