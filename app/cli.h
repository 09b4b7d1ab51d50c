// cli.h: the gltutor command line, shared by the windowed and the headless executables.
//
// `gltutor` (GLFW + libGL) runs the window and the subcommands that need no GL; for `render`
// and `sweep` it runs `gltutor-headless` (libOSMesa) from its own directory or, installed,
// from ../libexec/gltutor, so one process never links both GL libraries.
#pragma once

#include <optional>
#include <string>

#include "core/state/scene.h"

namespace gt {

struct WindowOptions {
    std::optional<Tutor> tutor;  // named on the command line: it wins over the last session
    std::optional<std::string> state_path;
    std::optional<std::string> model;
    std::optional<StudentShader> shader;  // --vertex-shader / --fragment-shader, read and checked
    bool lecture = false;
    std::optional<std::string> screenshot;
    int frames = 3;
    std::optional<std::string> save_state_on_exit;
    int width = 1280, height = 800;
    bool fresh = false;
    std::optional<std::string> lesson;  // --lesson: a built-in lesson's name or a lesson file
    int lesson_step = 1;                // --step, 1-based
};

// Implemented by app/window.cpp in the windowed build; returns the exit status.
int run_window(const WindowOptions& opt);

// The window's GL context, as `gltutor --version --verbose` reports it: vendor, renderer and
// version lines, or one line saying there is no display (app/window_info.cpp).
std::string window_gl_report();

// Writes a command's output: "-" is standard output (binary-safe), anything else a file,
// written atomically (a device or pipe in place), every byte checked. Throws
// std::runtime_error with one line ("standard output: No space left on device").
void write_output(const std::string& path, const std::string& bytes);

// Flushes standard output and checks that all of it was written (and closes a duplicate of
// it, for what a file system reports only at close). On failure sets `error` to one line,
// "standard output: No space left on device", and returns false.
bool finish_standard_output(std::string& error);

// Parses argv and runs the command; returns the process exit status.
int run_cli(int argc, char** argv);

// Exit status for bad input, as the command line promises.
constexpr int kExitBadInput = 2;

}  // namespace gt
