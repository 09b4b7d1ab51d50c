// cli.cpp: subcommands (CLI11). Errors are one line, "gltutor: error: ...", exit status 2.
#include "cli.h"

#include "app/lesson_commands.h"
#include "app/shader_commands.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "core/code/export.h"
#include "core/image/image.h"
#include "core/models/mesh.h"
#include "core/state/params.h"
#include "core/state/state_json.h"

#ifdef GLTUTOR_HEADLESS
#include <thread>

#include "app/headless.h"
#include "core/image/sweep.h"
#endif

namespace gt {

namespace {

struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

Tutor tutor_from(const std::string& s) {
    Tutor t;
    if (!parse_tutor(s, t))
        throw BadInput("--tutor " + s + ": unknown tutor; legal: lightmaterial, lightposition");
    return t;
}

void parse_size(const std::string& s, int& w, int& h) {
    int a = 0, b = 0;
    char x = 0, extra = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X'))
        throw BadInput("--size " + s + ": expected WIDTHxHEIGHT, e.g. 512x512");
    if (a < 16 || b < 16 || a > 8192 || b > 8192)
        throw BadInput("--size " + s + ": each side must be 16..8192 pixels");
    w = a;
    h = b;
}

// The state a command starts from: the tutor's defaults, a state file over them, a model.
Scene initial_scene(const std::string& tutor, const std::string& state_path, const std::string& model) {
    Scene s = default_scene(tutor_from(tutor));
    if (!state_path.empty()) s = load_scene_file(state_path, s.tutor);
    if (!model.empty()) {
        s.model.name = model;
        // Fail now, with the file's own message, rather than half-way through a render.
        if (!is_builtin_model(model) && !is_classic_model(model) && !std::filesystem::exists(model))
            throw BadInput("--model " + model + ": not a model's name (see gltutor models) "
                           "and no such file");
    }
    return s;
}

// The scene options, the same on the window and on every subcommand that draws, so that what
// a student learned on one works on the others.
struct SceneOptions {
    std::string tutor = "lightmaterial", state_path, model, view = "screen";
    std::string vertex_shader, fragment_shader;  // files: the student's shader over the state's
    CLI::Option* tutor_option = nullptr;

    // Typed, not the default: the window then shows this tutor whatever the session says.
    bool tutor_named() const { return tutor_option && tutor_option->count() > 0; }
    Scene scene() const {
        Scene s = initial_scene(tutor, state_path, model);
        if (!vertex_shader.empty() || !fragment_shader.empty())
            s.shader = shader_from_files(vertex_shader, fragment_shader, s.shader);
        return s;
    }
    bool world_view() const {
        if (view != "screen" && view != "world")
            throw BadInput("--view " + view + ": legal: screen, world");
        return view == "world";
    }
};

void add_scene_options(CLI::App& cmd, SceneOptions& so, bool with_view) {
    so.tutor_option = cmd.add_option("--tutor", so.tutor, "lightmaterial or lightposition")
                          ->type_name("TUTOR")
                          ->capture_default_str();
    cmd.add_option("--state", so.state_path,
                   "Start from a state file (JSON), as `gltutor state` prints")
        ->type_name("FILE");
    cmd.add_option("--model", so.model, "A built-in model (see gltutor models) or an OBJ file")
        ->type_name("NAME|FILE.obj");
    cmd.add_option("--vertex-shader", so.vertex_shader,
                   "Draw with this GLSL vertex shader (the other stage: the state's, or the start it belongs with)")
        ->type_name("FILE");
    cmd.add_option("--fragment-shader", so.fragment_shader, "Draw with this GLSL fragment shader")
        ->type_name("FILE");
    if (with_view)
        cmd.add_option("--view", so.view, "screen or world")
            ->type_name("VIEW")
            ->capture_default_str();
}

#ifndef GLTUTOR_HEADLESS
// Software GL renders into freshly allocated framebuffers (colour, depth, the readback, the
// PNG): at 1920x1080 that is tens of MB touched once, and the 4 KiB page faults cost more than
// the rendering. glibc's tunable asks for transparent huge pages on those allocations
// (madvise), which halves a one-shot render's run time. Kept if the user already set it.
void prefer_huge_pages() {
    const char* old = std::getenv("GLIBC_TUNABLES");
    std::string t = old ? old : "";
    if (t.find("glibc.malloc.hugetlb") != std::string::npos) return;
    t += (t.empty() ? "" : ":") + std::string("glibc.malloc.hugetlb=1");
    ::setenv("GLIBC_TUNABLES", t.c_str(), 1);
}

#ifndef GLTUTOR_HELPER_FROM_BINDIR
#define GLTUTOR_HELPER_FROM_BINDIR "../libexec/gltutor"
#endif
// What needs OSMesa (render, sweep, inspect, the headless GL report) runs in the headless twin,
// with the same arguments. It is built beside this executable and installed in
// PREFIX/libexec/gltutor (the relative path from the bin directory, which CMake computes): both
// are found from where this executable is, nothing absolute is baked in.
[[noreturn]] void exec_headless(const char* argv0, std::vector<std::string> args) {
    std::error_code ec;
    auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    const auto dir = (ec ? std::filesystem::path(argv0) : self).parent_path();
    const std::filesystem::path candidates[] = {dir / "gltutor-headless",
                                                dir / GLTUTOR_HELPER_FROM_BINDIR / "gltutor-headless"};
    std::vector<char*> argp;
    argp.push_back(const_cast<char*>("gltutor"));
    for (auto& a : args) argp.push_back(a.data());
    argp.push_back(nullptr);
    // What this process printed comes first, and a failure to print it is this process's.
    if (std::string error; !finish_standard_output(error)) {
        std::cerr << "gltutor: error: " << error << "\n";
        std::exit(kExitBadInput);
    }
    prefer_huge_pages();
    int err = ENOENT;
    for (const auto& twin : candidates) {
        ::execv(twin.c_str(), argp.data());
        if (errno != ENOENT) err = errno;  // "permission denied" says more than "no such file"
    }
    std::cerr << "gltutor: error: cannot run the headless renderer " << candidates[0].string() << " or "
              << candidates[1].lexically_normal().string() << ": " << std::strerror(err) << "\n";
    std::exit(kExitBadInput);
}

[[noreturn]] void exec_headless(int argc, char** argv) {
    exec_headless(argv[0], std::vector<std::string>(argv + 1, argv + argc));
}
#endif

// `--version --verbose`: what a bug report needs.
void print_session_path() {
    const std::string path = default_session_path();
    if (path.empty())
        std::cout << "session file: none (neither XDG_CONFIG_HOME nor HOME is set)\n";
    else
        std::cout << "session file: " << path
                  << (std::filesystem::exists(path) ? "" : " (not written yet)") << "\n";
}

}  // namespace

namespace {
// Set once a failure to write standard output has been reported: one message, not two.
bool stdout_failure_reported = false;
}  // namespace

void write_output(const std::string& path, const std::string& bytes) {
    if (path != "-") {
        write_file_atomic(path, bytes);
        return;
    }
    std::cout.flush();
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0) {
        stdout_failure_reported = true;
        throw std::runtime_error(std::string("standard output: ") + std::strerror(errno));
    }
}

bool finish_standard_output(std::string& error) {
    if (stdout_failure_reported) {
        error = "standard output: write error (reported)";
        return false;
    }
    errno = 0;
    std::cout.flush();  // itself an fflush(stdout): errno then says why it failed
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
        // An earlier write failed and fflush had nothing left to write: errno may say nothing.
        error = std::string("standard output: ") + (errno ? std::strerror(errno) : "write error");
        return false;
    }
    // What some file systems (NFS) report only when a file is closed: close a duplicate, so
    // that fd 1 stays valid for the process's last moments. No stdout at all (>&-) is fine
    // when nothing was written to it.
    const int fd = ::dup(STDOUT_FILENO);
    if (fd >= 0 && ::close(fd) != 0 && errno != EINTR) {
        error = std::string("standard output: ") + std::strerror(errno);
        return false;
    }
    return true;
}

namespace {

int run_command(int argc, char** argv) {
    CLI::App app{"gltutor: an interactive tutor for the OpenGL lighting model"};
    app.name("gltutor");
    app.require_subcommand(0, 1);
    // Room for "--tutor TUTOR=lightmaterial" and two spaces: help2man needs them to tell an
    // option from its description. Subcommands made after this share the formatter.
    app.get_formatter()->column_width(32);

    WindowOptions wo;
    SceneOptions window_scene;
    add_scene_options(app, window_scene, false);
    app.add_flag("--lecture", wo.lecture, "Projector mode: large text, high contrast");
    std::string screenshot, save_state;
    app.add_option("--screenshot", screenshot, "Render, write the window's pixels to a PNG, exit");
    app.add_option("--frames", wo.frames, "Frames to render before --screenshot")->check(CLI::Range(1, 10000));
    app.add_option("--save-state-on-exit", save_state, "Write the state as JSON when the window closes");
    std::string window_size;
    app.add_option("--window-size", window_size, "Initial window size WIDTHxHEIGHT (default 1280x800)");
    app.add_flag("--fresh", wo.fresh, "Do not restore the last session");
    LessonCommands lessons;
    add_window_lesson_options(app, lessons);
    bool version = false, verbose = false, headless_gl_info = false;
    app.add_flag("--version", version, "Print the version and exit");
    app.add_flag("--verbose", verbose,
                 "With --version: also the GL vendor, renderer and version of the window's and of "
                 "the headless context, and where the session file is");
    // The headless half of --version --verbose, which gltutor asks of gltutor-headless.
    app.add_flag("--headless-gl-info", headless_gl_info)->group("");
    app.footer("`gltutor SUBCOMMAND --help` lists a subcommand's options. "
               "An OUT of - is standard output.");

    // render
    auto* render = app.add_subcommand("render", "Render a view headless (OSMesa) to a PNG file");
    SceneOptions r_scene;
    std::string r_size = "512x512", r_out;
    add_scene_options(*render, r_scene, true);
    render->add_option("--size", r_size, "WIDTHxHEIGHT")->capture_default_str();
    render->add_option("--out", r_out, "The PNG file to write (- for standard output)")->required();
    std::string r_pipeline = "fixed";
    render->add_option("--pipeline", r_pipeline,
                       "fixed: fixed-function OpenGL; gl33: the same picture from the GLSL 3.30 shaders "
                       "of the Shader version page (an OpenGL 3.3 core context; screen view only)")
        ->capture_default_str();
    add_render_lesson_options(*render, lessons);

    // state
    auto* state = app.add_subcommand("state", "Print the default state (or --state FILE, checked) as JSON");
    SceneOptions s_scene;
    add_scene_options(*state, s_scene, false);

    // models
    auto* models = app.add_subcommand(
        "models", "List the models known by name (built-ins, then the classic OBJ models), one per line");

    // export: the code that makes the picture, as a snippet or a complete GLUT program (no GL)
    auto* exp = app.add_subcommand("export", "Write the C code that draws the screen view (no display needed)");
    SceneOptions e_scene;
    std::string e_format = "snippet", e_size = "512x512", e_out = "-";
    add_scene_options(*exp, e_scene, false);
    exp->add_option("--format", e_format, "snippet (code for a function body), glut (a whole GLUT program) or gl33 (a whole OpenGL 3.3 core program: the same picture from shaders)")
        ->capture_default_str();
    exp->add_option("--size", e_size, "The view's WIDTHxHEIGHT (aspect ratio; the glut window)")
        ->capture_default_str();
    exp->add_option("--out", e_out, "The .c file to write (default -: standard output)");

    // sweep: a labelled contact sheet for slides (OSMesa, one context per core)
    auto* sweep = app.add_subcommand("sweep", "Render a labelled contact sheet of one parameter's values");
    SceneOptions w_scene;
    std::string w_param, w_size = "256x256", w_out;
    float w_from = 0, w_to = 1;
    int w_steps = 8, w_cols = 4;
    sweep->add_option("--param", w_param, "A parameter path, e.g. material.front.shininess or lights[0].position[0]")->required();
    sweep->add_option("--from", w_from, "First value")->required();
    sweep->add_option("--to", w_to, "Last value")->required();
    sweep->add_option("--steps", w_steps, "Number of images (1..256)")->capture_default_str();
    sweep->add_option("--cols", w_cols, "Images per row")->capture_default_str();
    add_scene_options(*sweep, w_scene, true);
    sweep->add_option("--size", w_size, "Each image's WIDTHxHEIGHT")->capture_default_str();
    sweep->add_option("--out", w_out, "The PNG file to write (- for standard output)")->required();

    // inspect: every term of the lighting equation at one pixel of the screen view
    auto* inspect = app.add_subcommand("inspect", "Explain one pixel: every term of the lighting equation, as JSON");
    SceneOptions i_scene;
    std::string i_size = "512x512", i_at;
    add_scene_options(*inspect, i_scene, false);
    inspect->add_option("--size", i_size, "The view's WIDTHxHEIGHT")->capture_default_str();
    inspect->add_option("--at", i_at, "The pixel X,Y (origin top left)")->required();

    add_lesson_commands(app, lessons);  // lesson list|show, grade
    ShaderCommands shaders;
    add_shader_commands(app, shaders);  // shader check

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "gltutor: error: " << e.what() << " (see gltutor --help)\n";
        return kExitBadInput;
    }

    try {
        if (headless_gl_info) {
#ifdef GLTUTOR_HEADLESS
            std::cout << headless_gl_report();
            return 0;
#else
            exec_headless(argc, argv);
#endif
        }
        if (version) {
            std::cout << "gltutor " << GLTUTOR_VERSION << "\n";
            if (!verbose) return 0;
            print_session_path();
#ifdef GLTUTOR_HEADLESS
            std::cout << headless_gl_report();
            return 0;
#else
            std::cout << window_gl_report();
            exec_headless(argv[0], {"--headless-gl-info"});
#endif
        }
        if (const auto status = run_shader_commands(shaders)) {
#ifndef GLTUTOR_HEADLESS
            if (*status == kRunInHeadless) exec_headless(argc, argv);
#endif
            return *status;
        }
        if (const auto status = run_lesson_commands(lessons)) {
#ifndef GLTUTOR_HEADLESS
            if (*status == kRunInHeadless) exec_headless(argc, argv);
#endif
            return *status;
        }
        if (*models) {
            for (const auto& n : model_names()) std::cout << n << "\n";
            return 0;
        }
        if (*state) {
            std::cout << scene_to_json(s_scene.scene());
            return 0;
        }
        if (*exp) {
            ExportOptions eo;
            if (!parse_export_format(e_format, eo.format))
                throw BadInput("--format " + e_format + ": legal: snippet, glut, gl33");
            parse_size(e_size, eo.width, eo.height);
            const Scene s = e_scene.scene();
            std::string code;
            if (eo.format != ExportFormat::Snippet) {
                const Mesh mesh = load_model(s.model);  // CPU only; throws ModelError (one line)
                for (const auto& w : mesh.warnings) std::cerr << "gltutor: " << w << "\n";
                code = eo.format == ExportFormat::Glut ? export_glut_program(s, mesh, eo)
                                                       : export_gl33_program(s, mesh, eo);
            } else {
                code = export_snippet(s, eo);
            }
            if (e_out == "-")
                write_output(e_out, code);
            else
                write_export_file(e_out, code);  // atomic: no partial file on failure
            return 0;
        }
        if (*sweep) {
#ifdef GLTUTOR_HEADLESS
            SweepRequest rq;
            rq.base = w_scene.scene();
            rq.world = w_scene.world_view();
            rq.param = w_param;
            rq.from = w_from;
            rq.to = w_to;
            rq.steps = w_steps;
            rq.columns = std::min(w_cols, std::max(w_steps, 1));
            parse_size(w_size, rq.cell_width, rq.cell_height);
            rq.threads = static_cast<int>(std::max(1u, std::min(std::thread::hardware_concurrency(), 8u)));
            try {
                validate_sweep(rq);
            } catch (const std::invalid_argument& e) {
                throw BadInput(e.what());
            }
            write_output(w_out, encode_png(render_sweep(rq)));  // a file is written atomically
            return 0;
#else
            exec_headless(argc, argv);
#endif
        }
        if (*inspect) {
#ifdef GLTUTOR_HEADLESS
            const Scene s = i_scene.scene();
            int w = 0, h = 0;
            parse_size(i_size, w, h);
            int x = -1, y = -1;
            char extra = 0;
            if (std::sscanf(i_at.c_str(), "%d,%d%c", &x, &y, &extra) != 2 || x < 0 || y < 0 || x >= w || y >= h)
                throw BadInput("--at " + i_at + ": expected X,Y inside the " + i_size + " view");
            return headless_inspect(s, w, h, x, y);
#else
            exec_headless(argc, argv);
#endif
        }
        if (*render) {
#ifdef GLTUTOR_HEADLESS
            RenderRequest rq;
            if (auto step = lesson_render_scene(lessons)) {
                if (r_scene.tutor_named() || !r_scene.state_path.empty() || !r_scene.model.empty())
                    throw BadInput("--lesson draws the step's own state; legal: no --tutor, --state or --model with it");
                rq.scene = *step;
            } else {
                rq.scene = r_scene.scene();
            }
            rq.world = r_scene.world_view();
            if (!r_scene.vertex_shader.empty()) rq.vertex_name = r_scene.vertex_shader;
            if (!r_scene.fragment_shader.empty()) rq.fragment_name = r_scene.fragment_shader;
            if (r_pipeline != "fixed" && r_pipeline != "gl33")
                throw BadInput("--pipeline " + r_pipeline + ": legal: fixed, gl33");
            rq.gl33 = r_pipeline == "gl33";
            if (rq.gl33 && rq.world)
                throw BadInput("--pipeline gl33 draws the screen view only (not --view world)");
            parse_size(r_size, rq.width, rq.height);
            rq.out = r_out;
            return headless_render(rq);
#else
            exec_headless(argc, argv);
#endif
        }
#ifdef GLTUTOR_HEADLESS
        std::cerr << "gltutor-headless: error: the window is in gltutor; this executable only "
                     "renders (gltutor render ...)\n";
        return kExitBadInput;
#else
        // What the command line names wins over the last session (app/window.cpp).
        if (window_scene.tutor_named()) wo.tutor = tutor_from(window_scene.tutor);
        if (!window_scene.state_path.empty()) wo.state_path = window_scene.state_path;
        if (!window_scene.model.empty()) wo.model = window_scene.model;
        if (!window_scene.vertex_shader.empty() || !window_scene.fragment_shader.empty())
            wo.shader = window_scene.scene().shader;
        if (!screenshot.empty()) wo.screenshot = screenshot;
        if (!save_state.empty()) wo.save_state_on_exit = save_state;
        if (!window_size.empty()) parse_size(window_size, wo.width, wo.height);
        (void)window_scene.scene();  // a bad --state or --model fails before a window opens
        check_window_lesson(lessons);  // and a bad --lesson or --step
        if (!lessons.window_lesson.empty()) {
            wo.lesson = lessons.window_lesson;
            wo.lesson_step = lessons.window_step;
        }
        return run_window(wo);
#endif
    } catch (const std::exception& e) {
        std::cerr << "gltutor: error: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace

int run_cli(int argc, char** argv) {
    // Into a file or a pipe, what the commands print goes out at the end in one write (they
    // print at most a few KB through std::cout; PNGs and code go through write_output), so a
    // failure is seen where errno still says why.
    static char stdout_buffer[1 << 16];
    if (!::isatty(STDOUT_FILENO)) std::setvbuf(stdout, stdout_buffer, _IOFBF, sizeof stdout_buffer);
    const int status = run_command(argc, argv);
    // Every command's output checked to its last byte: `gltutor state > /dev/full` must not
    // end as if the state had been written.
    if (std::string error; !finish_standard_output(error)) {
        if (!stdout_failure_reported) std::cerr << "gltutor: error: " << error << "\n";
        return kExitBadInput;
    }
    return status;
}

}  // namespace gt
