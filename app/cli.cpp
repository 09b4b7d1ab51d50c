// cli.cpp: subcommands (CLI11). Errors are one line, "gltutor: error: ...", exit status 2.
#include "cli.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "core/export.h"
#include "core/mesh.h"
#include "core/params.h"
#include "core/state_json.h"

#ifdef GLTUTOR_HEADLESS
#include <thread>

#include "app/headless.h"
#include "core/image.h"
#include "core/sweep.h"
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
        const std::string saved = s.model.name;
        s.model.name = model;
        // Fail now, with the file's own message, rather than half-way through a render.
        if (!is_builtin_model(model) && !is_classic_model(model) && !std::filesystem::exists(model))
            throw BadInput("--model " + model + ": not a model's name (see gltutor models) "
                           "and no such file");
    }
    return s;
}

#ifndef GLTUTOR_HEADLESS
#ifndef GLTUTOR_HELPER_FROM_BINDIR
#define GLTUTOR_HELPER_FROM_BINDIR "../libexec/gltutor"
#endif
// `render` and `sweep` need OSMesa; run the headless twin. It is built beside this executable
// and installed in PREFIX/libexec/gltutor (the relative path from the bin directory, which
// CMake computes): both are found from where this executable is, nothing absolute is baked in.
[[noreturn]] void exec_headless(int argc, char** argv) {
    std::error_code ec;
    auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    const auto dir = (ec ? std::filesystem::path(argv[0]) : self).parent_path();
    const std::filesystem::path candidates[] = {dir / "gltutor-headless",
                                                dir / GLTUTOR_HELPER_FROM_BINDIR / "gltutor-headless"};
    std::vector<char*> args(argv, argv + argc);
    args[0] = const_cast<char*>("gltutor");
    args.push_back(nullptr);
    int err = ENOENT;
    for (const auto& twin : candidates) {
        ::execv(twin.c_str(), args.data());
        if (errno != ENOENT) err = errno;  // "permission denied" says more than "no such file"
    }
    std::cerr << "gltutor: error: cannot run the headless renderer " << candidates[0].string() << " or "
              << candidates[1].lexically_normal().string() << ": " << std::strerror(err) << "\n";
    std::exit(kExitBadInput);
}
#endif

}  // namespace

int run_cli(int argc, char** argv) {
    CLI::App app{"gltutor: an interactive tutor for the OpenGL lighting model"};
    app.name("gltutor");
    app.require_subcommand(0, 1);

    WindowOptions wo;
    std::string tutor = "lightmaterial", state_path, model;
    app.add_option("--tutor", tutor, "lightmaterial or lightposition")->capture_default_str();
    app.add_option("--state", state_path, "Start from a state file (JSON)");
    app.add_option("--model", model, "A built-in model name or an OBJ file");
    app.add_flag("--lecture", wo.lecture, "Projector mode: large text, high contrast");
    std::string screenshot, save_state;
    app.add_option("--screenshot", screenshot, "Render, write the window's pixels to a PNG, exit");
    app.add_option("--frames", wo.frames, "Frames to render before --screenshot")->check(CLI::Range(1, 10000));
    app.add_option("--save-state-on-exit", save_state, "Write the state as JSON when the window closes");
    std::string window_size;
    app.add_option("--window-size", window_size, "Initial window size WIDTHxHEIGHT (default 1280x800)");
    app.add_flag("--fresh", wo.fresh, "Do not restore the last session");

    // render
    auto* render = app.add_subcommand("render", "Render a view headless (OSMesa) to a PNG file");
    std::string r_tutor = "lightmaterial", r_state, r_view = "screen", r_size = "512x512", r_out, r_model;
    render->add_option("--tutor", r_tutor, "lightmaterial or lightposition")->capture_default_str();
    render->add_option("--state", r_state, "State file (JSON), as `gltutor state` prints");
    render->add_option("--view", r_view, "screen or world")->capture_default_str();
    render->add_option("--size", r_size, "WIDTHxHEIGHT")->capture_default_str();
    render->add_option("--model", r_model, "A built-in model name or an OBJ file");
    render->add_option("--out", r_out, "The PNG file to write")->required();

    // state
    auto* state = app.add_subcommand("state", "Print the default state (or --state FILE, checked) as JSON");
    std::string s_tutor = "lightmaterial", s_state;
    state->add_option("--tutor", s_tutor, "lightmaterial or lightposition")->capture_default_str();
    state->add_option("--state", s_state, "Read, check and print this state file");

    // models
    auto* models = app.add_subcommand(
        "models", "List the models known by name (built-ins, then the classic OBJ models), one per line");

    // export: the code that makes the picture, as a snippet or a complete GLUT program (no GL)
    auto* exp = app.add_subcommand("export", "Write the C code that draws the screen view (no display needed)");
    std::string e_tutor = "lightmaterial", e_state, e_model, e_format = "snippet", e_size = "512x512", e_out;
    exp->add_option("--tutor", e_tutor, "lightmaterial or lightposition")->capture_default_str();
    exp->add_option("--state", e_state, "State file (JSON), as `gltutor state` prints");
    exp->add_option("--model", e_model, "A built-in model name or an OBJ file");
    exp->add_option("--format", e_format, "snippet (code for a function body) or glut (a whole program)")
        ->capture_default_str();
    exp->add_option("--size", e_size, "The view's WIDTHxHEIGHT (aspect ratio; the glut window)")
        ->capture_default_str();
    exp->add_option("--out", e_out, "The .c file to write (- for standard output)")->required();

    // sweep: a labelled contact sheet for slides (OSMesa, one context per core)
    auto* sweep = app.add_subcommand("sweep", "Render a labelled contact sheet of one parameter's values");
    std::string w_tutor = "lightmaterial", w_state, w_param, w_size = "256x256", w_out;
    float w_from = 0, w_to = 1;
    int w_steps = 8, w_cols = 4;
    sweep->add_option("--param", w_param, "A parameter path, e.g. material.front.shininess or lights[0].position[0]")->required();
    sweep->add_option("--from", w_from, "First value")->required();
    sweep->add_option("--to", w_to, "Last value")->required();
    sweep->add_option("--steps", w_steps, "Number of images (1..256)")->capture_default_str();
    sweep->add_option("--cols", w_cols, "Images per row")->capture_default_str();
    sweep->add_option("--tutor", w_tutor, "lightmaterial or lightposition")->capture_default_str();
    sweep->add_option("--state", w_state, "State file (JSON) to start from");
    sweep->add_option("--size", w_size, "Each image's WIDTHxHEIGHT")->capture_default_str();
    sweep->add_option("--out", w_out, "The PNG file to write")->required();

    // inspect: every term of the lighting equation at one pixel of the screen view
    auto* inspect = app.add_subcommand("inspect", "Explain one pixel: every term of the lighting equation, as JSON");
    std::string i_tutor = "lightmaterial", i_state, i_size = "512x512", i_at;
    inspect->add_option("--tutor", i_tutor, "lightmaterial or lightposition")->capture_default_str();
    inspect->add_option("--state", i_state, "State file (JSON)");
    inspect->add_option("--size", i_size, "The view's WIDTHxHEIGHT")->capture_default_str();
    inspect->add_option("--at", i_at, "The pixel X,Y (origin top left)")->required();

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
        if (*models) {
            for (const auto& n : model_names()) std::cout << n << "\n";
            return 0;
        }
        if (*state) {
            const Scene s = initial_scene(s_tutor, s_state, "");
            std::cout << scene_to_json(s);
            return 0;
        }
        if (*exp) {
            ExportOptions eo;
            if (!parse_export_format(e_format, eo.format))
                throw BadInput("--format " + e_format + ": legal: snippet, glut");
            parse_size(e_size, eo.width, eo.height);
            const Scene s = initial_scene(e_tutor, e_state, e_model);
            std::string code;
            if (eo.format == ExportFormat::Glut) {
                const Mesh mesh = load_model(s.model);  // CPU only; throws ModelError (one line)
                for (const auto& w : mesh.warnings) std::cerr << "gltutor: " << w << "\n";
                code = export_glut_program(s, mesh, eo);
            } else {
                code = export_snippet(s, eo);
            }
            if (e_out == "-")
                std::cout << code;
            else
                write_export_file(e_out, code);  // atomic: no partial file on failure
            return 0;
        }
        if (*sweep) {
#ifdef GLTUTOR_HEADLESS
            SweepRequest rq;
            rq.base = initial_scene(w_tutor, w_state, "");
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
            write_png(w_out, render_sweep(rq));
            return 0;
#else
            exec_headless(argc, argv);
#endif
        }
        if (*inspect) {
#ifdef GLTUTOR_HEADLESS
            const Scene s = initial_scene(i_tutor, i_state, "");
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
            rq.scene = initial_scene(r_tutor, r_state, r_model);
            if (r_view != "screen" && r_view != "world")
                throw BadInput("--view " + r_view + ": legal: screen, world");
            rq.world = r_view == "world";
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
        wo.tutor = tutor_from(tutor);
        if (!state_path.empty()) wo.state_path = state_path;
        if (!model.empty()) wo.model = model;
        if (!screenshot.empty()) wo.screenshot = screenshot;
        if (!save_state.empty()) wo.save_state_on_exit = save_state;
        if (!window_size.empty()) parse_size(window_size, wo.width, wo.height);
        if (wo.state_path) (void)initial_scene(tutor, *wo.state_path, "");  // fail before a window opens
        return run_window(wo);
#endif
    } catch (const std::exception& e) {
        std::cerr << "gltutor: error: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace gt
