// headless.cpp: `gltutor render` through an OSMesa context; no display needed.
#include "headless.h"

#include <algorithm>

#include <GL/gl.h>

#include <iostream>

#include "app/cli.h"
#include "app/shader_commands.h"
#include "core/render/gl33.h"
#include "core/image/image.h"
#include "core/models/mesh.h"
#include "core/render/offscreen.h"
#include "core/lighting/inspector.h"
#include "core/render/render.h"
#include "core/shader/glsl_source.h"

#include <nlohmann/json.hpp>

namespace gt {

namespace {

// For a state with a student's shader: from here on the student's code runs, bounded in time
// and memory; a shader that does not build is an error at its lines (FILE:LINE: message, the
// emulator's translated lines mapped back, so the same as the desktop's), not a picture drawn
// without it. Either renderer (Renderer, Gl33Renderer).
template <typename R>
bool student_shader_builds(R& renderer, const RenderRequest& rq) {
    if (!rq.scene.shader.active()) return true;
    limit_student_code(10, rq.fragment_name);
    const StudentPrograms::Drawn drawn = renderer.student_program(rq.scene.shader);
    if (drawn.current) return true;
    for (const GlslDiagnostic& d : drawn.build->diagnostics) {
        const std::string& name = d.stage == ShaderStage::Vertex ? rq.vertex_name : rq.fragment_name;
        std::cerr << "gltutor: error: " << name << ":" << std::max(d.line, 1) << ": " << d.message << "\n";
    }
    return false;
}

int render_gl33(const RenderRequest& rq) {
    OffscreenContext ctx(rq.width, rq.height, GlProfile::Core33);
    Gl33Renderer renderer;
    if (!renderer.ready()) {
        std::cerr << "gltutor: error: the GLSL 3.30 emulator does not build here:\n" << renderer.log();
        return 1;
    }
    if (!student_shader_builds(renderer, rq)) return kExitBadInput;
    try {
        renderer.draw_screen_view(rq.scene, {0, 0, rq.width, rq.height});
    } catch (const ModelError& e) {
        std::cerr << "gltutor: error: " << e.what() << "\n";
        return kExitBadInput;
    }
    const Image img = ctx.read_pixels();
    renderer.clear_cache();
    write_output(rq.out, encode_png(img));
    return 0;
}

}  // namespace

int headless_render(const RenderRequest& rq) {
    // A student's 3.30 program reads the Shader version's uniforms, which only the emulator sets.
    const bool core330 = rq.scene.shader.active() && glsl_dialect(rq.scene.shader.fragment) == GlslDialect::Core330;
    if (rq.gl33 || (core330 && !rq.world)) return render_gl33(rq);
    OffscreenContext ctx(rq.width, rq.height);
    Renderer renderer;
    try {
        const Mesh& m = renderer.mesh(rq.scene.model);
        for (const auto& w : m.warnings) std::cerr << "gltutor: " << w << "\n";
    } catch (const ModelError& e) {
        std::cerr << "gltutor: error: " << e.what() << "\n";
        return kExitBadInput;
    }
    if (!student_shader_builds(renderer, rq)) return kExitBadInput;
    const Viewport vp{0, 0, rq.width, rq.height};
    if (rq.world)
        renderer.draw_world_view(rq.scene, vp, WorldCamera{});
    else
        renderer.draw_screen_view(rq.scene, vp);
    const Image img = ctx.read_pixels();
    renderer.clear_cache();
    write_output(rq.out, encode_png(img));  // a file is written atomically: never partial
    return 0;
}

std::string headless_gl_report() {
    try {
        OffscreenContext ctx(16, 16);
        auto text = [](GLenum name) {
            const auto* s = reinterpret_cast<const char*>(glGetString(name));
            return std::string(s ? s : "(none)");
        };
        return "headless GL vendor: " + text(GL_VENDOR) + "\nheadless GL renderer: " + text(GL_RENDERER) +
               "\nheadless GL version: " + text(GL_VERSION) + "\n";
    } catch (const std::exception& e) {
        return std::string("headless GL: no OSMesa context: ") + e.what() + "\n";
    }
}

int headless_inspect(const Scene& s, int width, int height, int x, int y) {
    OffscreenContext ctx(width, height);
    Renderer renderer;
    const Mesh* mesh = nullptr;
    try {
        mesh = &renderer.mesh(s.model);
    } catch (const ModelError& e) {
        std::cerr << "gltutor: error: " << e.what() << "\n";
        return kExitBadInput;
    }
    renderer.draw_screen_view(s, {0, 0, width, height});
    const Image img = ctx.read_pixels();
    using nlohmann::json;
    auto v3 = [](const glm::vec3& v) { return json::array({v.x, v.y, v.z}); };
    json out;
    const uint8_t* px = img.at(x, y);
    out["pixel"] = {x, y};
    out["screen"] = json::array({px[0] / 255.0, px[1] / 255.0, px[2] / 255.0});
    const auto r = inspect_pixel(s, *mesh, x + 0.5f, y + 0.5f, width, height);
    out["hit"] = r.has_value();
    if (r) {
        out["eye_point"] = v3(r->eye_point);
        out["eye_normal"] = v3(r->eye_normal);
        out["front_facing"] = r->front_facing;
        out["emission"] = v3(r->at_point.emission);
        out["global_ambient"] = v3(r->at_point.global_ambient);
        json lights = json::array();
        for (int i = 0; i < kMaxLights; ++i) {
            if (!s.lights[i].enabled) continue;
            const LightTerms& t = r->at_point.lights[i];
            lights.push_back({{"light", i}, {"attenuation", t.attenuation}, {"spot", t.spot},
                              {"ambient", v3(t.ambient)}, {"diffuse", v3(t.diffuse)},
                              {"specular", v3(t.specular)}, {"sum", v3(t.sum)}});
        }
        out["lights"] = lights;
        out["equation"] = v3(glm::vec3(r->at_point.color));
        out["expected"] = v3(glm::vec3(r->expected));
        out["difference"] = v3(glm::vec3(px[0], px[1], px[2]) / 255.0f - glm::vec3(r->expected));
    }
    std::cout << out.dump(2) << "\n";
    renderer.clear_cache();
    return 0;
}

}  // namespace gt
