// pages.cpp: selecting each page's calls from the command list.
#include "pages.h"

#include <GL/gl.h>

#include <algorithm>

#include "core/render/gl33.h"
#include "core/shader/shader_starts.h"

namespace gt::ui {

const char* page_title(Page p) {
    switch (p) {
    case Page::Material: return "Material";
    case Page::LightModel: return "Light model";
    case Page::Spotlight: return "Spotlight and attenuation";
    case Page::Position: return "Light position";
    case Page::AllCode: return "All code";
    case Page::ShaderVersion: return "Shader version";
    case Page::Shader: return "Your shader";
    }
    return "";
}

bool is_whole_program(Page p) { return p == Page::AllCode || p == Page::ShaderVersion || p == Page::Shader; }

const char* page_key(Page p) {
    switch (p) {
    case Page::Material: return "material";
    case Page::LightModel: return "light_model";
    case Page::Spotlight: return "spotlight";
    case Page::Position: return "position";
    case Page::AllCode: return "all_code";
    case Page::ShaderVersion: return "shader_version";
    case Page::Shader: return "shader";
    }
    return "";
}

bool parse_page_key(const std::string& key, Page& out) {
    for (Page p : {Page::Material, Page::LightModel, Page::Spotlight, Page::Position, Page::AllCode,
                   Page::ShaderVersion, Page::Shader})
        if (key == page_key(p)) {
            out = p;
            return true;
        }
    return false;
}

std::vector<Page> tutor_pages(Tutor t) {
    if (t == Tutor::LightMaterial)
        return {Page::Material, Page::LightModel, Page::Spotlight, Page::AllCode, Page::ShaderVersion, Page::Shader};
    return {Page::Position, Page::AllCode, Page::ShaderVersion, Page::Shader};
}

void append_code(CodeText& dst, const CodeText& src, const char* separator) {
    if (!dst.text.empty() && !src.text.empty()) {
        for (const char* c = separator; *c; ++c)
            if (*c == '\n') dst.line_call.push_back(-1);
        dst.text += separator;
    }
    const size_t offset = dst.text.size();
    dst.text += src.text;
    for (NumberSpan sp : src.spans) {
        sp.begin += offset;
        sp.end += offset;
        dst.spans.push_back(std::move(sp));
    }
    dst.line_call.insert(dst.line_call.end(), src.line_call.begin(), src.line_call.end());
}

namespace {

bool is_light(const GlCall& c, int light, GLenum pname) {
    return (c.fn == GlFn::Lightfv || c.fn == GlFn::Lightf) &&
           c.target == static_cast<uint32_t>(GL_LIGHT0 + light) && c.pname == pname;
}

// The calls of `all` matching each pname in turn, in that order, all put in one section so that
// the printer declares them as one block (the position runs after gluLookAt, the colours before
// it; a lightmaterial page shows neither gluLookAt nor the order, only the values).
std::vector<GlCall> light_calls(const std::vector<GlCall>& all, int light,
                                std::initializer_list<GLenum> pnames) {
    std::vector<GlCall> out;
    for (GLenum pn : pnames)
        for (const GlCall& c : all)
            if (is_light(c, light, pn)) {
                out.push_back(c);
                out.back().section = GlSection::Lighting;
            }
    return out;
}

std::vector<GlCall> matching(const std::vector<GlCall>& all, bool (*pred)(const GlCall&)) {
    std::vector<GlCall> out;
    std::copy_if(all.begin(), all.end(), std::back_inserter(out), pred);
    return out;
}

PrintOptions page_print_options() {
    PrintOptions po;
    po.show_setup = false;
    po.show_projection = false;
    return po;
}

bool is_light_switch(const GlCall& c, int light) {
    return (c.fn == GlFn::Enable || c.fn == GlFn::Disable) &&
           c.target == static_cast<uint32_t>(GL_LIGHT0 + light);
}

// The lecture's lines, verbatim lines of the same list: the selected light's glEnable or
// glDisable, the shade model, GL_NORMALIZE, and the state the model is drawn with when the
// lecture changes it (glScalef, the polygon offset and glPolygonMode, glUseProgram). The whole
// program, scissors and overlay included, is the All code page; where the light's position is
// given is lightposition's lesson and page.
CodeText lecture_code(const std::vector<GlCall>& all, int light) {
    PrintOptions po = page_print_options();
    po.show_disabled_lights = true;  // only the selected light's switch is picked below
    std::vector<GlCall> state, model;
    bool mode_shown = false, program_shown = false;
    for (const GlCall& c : all) {
        if (is_light_switch(c, light) || c.fn == GlFn::ShadeModel || (c.fn == GlFn::Enable && c.target == GL_NORMALIZE))
            state.push_back(c);
        if (c.section != GlSection::Model) continue;
        const bool first_mode = c.fn == GlFn::PolygonMode && c.target == GL_LINE && !mode_shown;
        const bool first_program = c.fn == GlFn::UseProgram && c.v[0] != 0 && !program_shown;
        if (c.fn == GlFn::Scalef || c.fn == GlFn::PolygonOffset || first_mode || first_program ||
            (c.fn == GlFn::Enable && c.target == GL_POLYGON_OFFSET_FILL))
            model.push_back(c);
        mode_shown |= first_mode;
        program_shown |= first_program;
    }
    CodeText code = print_code(state, po);
    append_code(code, print_code(model, po), "");  // the same section: no blank line between
    return code;
}

// The Shader version: the program as OpenGL 3.3 core code (each fixed-function call in a
// comment above what replaces it, every number still editable), then the GLSL it feeds.
CodeText shader_version_code(const std::vector<GlCall>& all) {
    CodeText code;
    code.text = "/* The same picture from OpenGL 3.3 core and GLSL 3.30: each fixed-function\n"
                "   call, in a comment, above the code that replaces it. */\n";
    code.line_call.assign(2, -1);
    PrintOptions po;
    po.gl33 = true;
    append_code(code, print_code(all, po), "");
    CodeText glsl;
    glsl.text = std::string("\n/* ---- The shaders: both stages begin with this ---- */\n") + gl33_lighting_source() +
                "\n/* ---- vertex shader ---- */\n" + gl33_vertex_main() + "\n/* ---- fragment shader ---- */\n" +
                gl33_fragment_main();
    glsl.line_call.assign(static_cast<size_t>(std::count(glsl.text.begin(), glsl.text.end(), '\n')), -1);
    append_code(code, glsl, "");
    return code;
}

}  // namespace

bool uses_lecture_features(const Scene& s) {
    const Scene d = default_scene(s.tutor);
    for (int i = 0; i < kMaxLights; ++i)
        if (s.lights[i].enabled != d.lights[i].enabled) return true;
    return s.shade_model != d.shade_model || s.polygon_mode != d.polygon_mode ||
           s.shading != d.shading || s.terms != d.terms || s.normalize != d.normalize ||
           s.model_scale != d.model_scale;
}

std::vector<Scene> layout_variants(const Scene& s, bool lecture_lines) {
    std::vector<Scene> out{s, s};
    out[1].light_space = s.light_space == LightSpace::World ? LightSpace::Eye : LightSpace::World;
    if (!lecture_lines) return out;
    for (LightSpace sp : {LightSpace::World, LightSpace::Eye, LightSpace::Object}) {
        Scene v = s;
        v.light_space = sp;
        v.shade_model = ShadeModel::Flat;
        v.polygon_mode = PolygonMode::FillAndLine;
        v.shading = Shading::Split;
        v.normalize = true;
        v.model_scale = {0.55f, 0.55f, 0.55f};
        for (float& r : v.rotation)
            if (r == 0) r = -100.5f;  // a glRotatef line each, as wide as they come
        out.push_back(v);
    }
    return out;
}

CodeText page_code(const Scene& s, Page page, const Viewport& screen_view, const PageOptions& opt) {
    const std::vector<GlCall> all = screen_calls(s, screen_view);
    // Everything the screen view runs, in the order it runs, as export_snippet prints it but
    // with two decimals.
    if (page == Page::AllCode) return print_code(all);
    if (page == Page::ShaderVersion) return shader_version_code(all);
    if (page == Page::Shader) {
        // The page is an editor (ui/shader/shader_page.h), not printed code: its text is given
        // only so that the layout makes room for it as for the whole program.
        CodeText code;
        code.text = s.shader.active() ? s.shader.fragment : shader_start(ShaderStart::LecturePhong).fragment;
        code.line_call.assign(static_cast<size_t>(std::count(code.text.begin(), code.text.end(), '\n')) + 1, -1);
        return code;
    }
    const PrintOptions po = page_print_options();
    if (page == Page::Position) {
        // The viewing transform and the light position, in the order they execute: the lesson
        // of lightposition is that this order decides where the light is.
        CodeText code = print_code(matching(all, [](const GlCall& c) { return c.section == GlSection::View; }), po);
        if (opt.lecture_lines) append_code(code, lecture_code(all, opt.light));
        return code;
    }
    CodeText code = print_code(light_calls(all, opt.light, {GL_POSITION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR}), po);
    std::vector<GlCall> own;
    switch (page) {
    case Page::Material:
        own = matching(all, [](const GlCall& c) {
            return (c.fn == GlFn::Materialfv || c.fn == GlFn::Materialf) && c.target == GL_FRONT;
        });
        break;
    case Page::LightModel:
        own = matching(all, [](const GlCall& c) {
            return c.fn == GlFn::LightModelfv || c.fn == GlFn::LightModeli;
        });
        break;
    case Page::Spotlight:
        own = light_calls(all, opt.light,
                          {GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                           GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION});
        break;
    case Page::Position:
    case Page::AllCode:
    case Page::ShaderVersion:
    case Page::Shader: break;
    }
    append_code(code, print_code(own, po));
    if (opt.lecture_lines) append_code(code, lecture_code(all, opt.light));
    return code;
}

}  // namespace gt::ui
