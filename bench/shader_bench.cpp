// shader_bench.cpp: what a student's shader costs in the window, drawn offscreen (OSMesa):
//   1. a recompile of the lecture's Phong to its first frame at 1280x800: check, bound, compile,
//      link, then the screen view drawn (each round's source differs by one literal, so that
//      nothing is cached): median and 95th percentile (goal: <= 100 ms on llvmpipe);
//   2. a drag of a GLSL literal on the Shader page against a drag of a C number (the light's x)
//      in the same scene, the whole UI each frame at 1280x800: medians and their ratio
//      (goal: <= 1.5); rounds alternate, so a busy machine slows both alike;
//      (a drag goes back and forth over the same values, as a student's does: the last eight
//      programs are kept, so a value met again is not compiled again);
//   3. typing in the Shader page's editor at 1920x1080, one character a frame, with the
//      recompile after each pause: the full UI's median and p95 of the frames that take a key
//      (goal: p95 < 8 ms), and the frame after a pause that builds the program, apart.
//
//   build/bench/gltutor_shader_bench [--frames N]
#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/shader/shader_starts.h"
#include "ui/tutor_app.h"

using namespace gt;

namespace {

struct Stats {
    double median = 0, p95 = 0;
};

Stats stats(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms[std::min(ms.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(ms.size())))]};
}

double now_ms() {
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

Scene lit_teapot() {
    Scene s = default_scene(Tutor::LightMaterial);
    s.model = ModelChoice{"teapot", 10};
    s.lights[0].position = {1, 1.5f, 3, 1};
    s.front.specular = {1, 1, 1, 1};
    s.front.shininess = 20;
    return s;
}

// 1. Recompile to first frame.
Stats recompile_ms(int rounds) {
    OffscreenContext ctx(1280, 800);
    Renderer r;
    Scene s = lit_teapot();
    const StudentShader start = shader_start(ShaderStart::LecturePhong);
    r.draw_screen_view(s, Viewport{0, 0, 1280, 800});  // the mesh, once
    glFinish();
    std::vector<double> ms;
    for (int i = 0; i < rounds; ++i) {
        s.shader = start;
        // A literal a student dragged: a new source each round.
        s.shader.fragment += "// round " + std::to_string(i) + "\n";
        const double t0 = now_ms();
        if (!r.student_program(s.shader).current) std::fprintf(stderr, "shader-bench: the start did not build\n");
        r.draw_screen_view(s, Viewport{0, 0, 1280, 800});
        glFinish();
        ms.push_back(now_ms() - t0);
    }
    r.clear_cache();
    return stats(ms);
}

// A fragment shader with a literal to drag (the ambient's share).
std::string fragment_with_literal() {
    return "varying vec3 eye_point;\nvarying vec3 eye_normal;\nvoid main()\n{\n"
           "    vec3 n = normalize(eye_normal);\n"
           "    vec3 l = normalize(gl_LightSource[0].position.xyz - eye_point);\n"
           "    float share = 0.50;\n"
           "    gl_FragColor = gl_FrontLightProduct[0].diffuse * max(dot(n, l), 0.0) + share * gl_FrontMaterial.ambient;\n"
           "}\n";
}

struct App {
    OffscreenContext ctx;
    int w, h;
    explicit App(int width, int height) : ctx(width, height), w(width), h(height) {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
        io.DeltaTime = 1.0f / 60;
    }
    ~App() { ImGui::DestroyContext(); }
};

ui::AppOptions shader_options() {
    ui::AppOptions ao;
    ao.preserved_framebuffer = true;
    Scene s = lit_teapot();
    s.shader = {shader_start(ShaderStart::LecturePhong).vertex, fragment_with_literal()};
    ao.state = s;
    ao.shader = s.shader;  // opens the Shader page
    return ao;
}

// Presses at `at` and moves back and forth 20 px; each frame's milliseconds.
std::vector<double> drag(ui::TutorApp& app, ImVec2 at, int w, int h, int frames) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = at;
    io.MouseDown[0] = true;
    app.frame(w, h);
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
        io.MousePos.x = at.x + static_cast<float>((i / 20) % 2 ? 20 - i % 20 : i % 20);
        const double t0 = now_ms();
        app.frame(w, h);
        glFinish();
        ms.push_back(now_ms() - t0);
    }
    io.MouseDown[0] = false;
    app.frame(w, h);
    return ms;
}

// 2. The median frame of a drag of the GLSL literal (glsl) or of the light's x (C).
double drag_ms(bool glsl, int frames) {
    App a(1280, 800);
    double median = 0;
    {
        ui::TutorApp app(shader_options());
        if (glsl) app.active().shader_page.set_numbers_mode(true);
        for (int i = 0; i < 5; ++i) app.frame(a.w, a.h);
        ImVec2 at(0, 0);
        if (glsl) {
            for (const auto& hit : app.active().shader_page.literal_hits())
                if (hit.text == "0.50") at = ImVec2(hit.rect.x + hit.rect.w / 2, hit.rect.y + hit.rect.h / 2);
        } else {
            app.set_page(ui::Page::Material);
            for (int i = 0; i < 3; ++i) app.frame(a.w, a.h);
            for (const auto& hit : app.command_window().hits())
                if (hit.param_path == "lights[0].position" && hit.component == 0)
                    at = ImVec2(hit.rect.x + hit.rect.w / 2, hit.rect.y + hit.rect.h / 2);
        }
        if (at.x == 0) std::fprintf(stderr, "shader-bench: warning: nothing to drag found\n");
        const std::string before = app.active().scene().shader.fragment;
        median = stats(drag(app, at, a.w, a.h, frames)).median;
        if (glsl && app.active().editor.undo_depth() == 0)
            std::fprintf(stderr, "shader-bench: warning: the drag changed nothing\n");
        (void)before;
    }
    return median;
}

// 3. Typing into the editor, one character a frame, with pauses that recompile: the frames
// that took a key, and apart from them the frames after a pause, which build the program.
std::pair<Stats, Stats> typing_ms(int frames) {
    App a(1920, 1080);
    std::vector<double> ms, pauses;
    {
        ui::TutorApp app(shader_options());
        for (int i = 0; i < 5; ++i) app.frame(a.w, a.h);
        ImGuiIO& io = ImGui::GetIO();
        const ui::Rect ed = app.active().shader_page.editor_rect();
        io.MousePos = ImVec2(ed.x + ed.w - 10, ed.y + 10);  // the end of the first line: a comment
        io.MouseDown[0] = true;
        app.frame(a.w, a.h);
        io.MouseDown[0] = false;
        app.frame(a.w, a.h);
        io.AddInputCharacter('/');
        io.AddInputCharacter('/');
        app.frame(a.w, a.h);
        const char* words = "a comment the student types ";
        for (int i = 0; i < frames; ++i) {
            io.AddInputCharacter(static_cast<unsigned>(words[i % 28]));
            // Every 20 characters a pause long enough for the recompile (ImGui's clock).
            io.DeltaTime = i % 20 == 19 ? 0.4f : 1.0f / 60;
            const double t0 = now_ms();
            app.frame(a.w, a.h);
            glFinish();
            (i % 20 == 19 ? pauses : ms).push_back(now_ms() - t0);
        }
    }
    return {stats(ms), stats(pauses)};
}

}  // namespace

int main(int argc, char** argv) {
    // Mesa keeps compiled shaders on disk by their source: a second run would time the cache.
    ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    int frames = 200;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) {
            frames = std::max(20, std::atoi(argv[++i]));
        } else {
            std::fprintf(stderr, "usage: gltutor_shader_bench [--frames N]\n");
            return 2;
        }
    }
    const Stats rc = recompile_ms(std::max(20, frames / 5));
    std::printf("shader-bench 1280x800: recompile of the lecture's Phong to its first frame: median %.1f ms, p95 %.1f ms\n",
                rc.median, rc.p95);
    constexpr int kRounds = 3;
    std::vector<double> glsl, c, ratio;
    for (int round = 0; round < kRounds; ++round) {
        c.push_back(drag_ms(false, frames));
        glsl.push_back(drag_ms(true, frames));
        ratio.push_back(glsl.back() / c.back());
    }
    std::printf("shader-bench 1280x800: drag of a GLSL literal median %.2f ms, of a C number %.2f ms; ratio %.2f "
                "(rounds: %.2f %.2f %.2f)\n",
                stats(glsl).median, stats(c).median, stats(ratio).median, ratio[0], ratio[1], ratio[2]);
    const auto [keys, pauses] = typing_ms(frames);
    std::printf("shader-bench 1920x1080: typing in the editor, the full UI's frames that take a key: median %.2f ms, "
                "p95 %.2f ms; the frame after a pause, which builds the program: median %.1f ms (%d frames)\n",
                keys.median, keys.p95, pauses.median, frames);
    return 0;
}
