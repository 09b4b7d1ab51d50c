// shader_commands.h: the command line's student-shader parts: `gltutor shader check FILE...`,
// and the --vertex-shader / --fragment-shader files that the window, render, sweep, inspect,
// export and state take (app/cli.cpp declares them through SceneOptions).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/state/scene.h"

namespace gt {

struct ShaderCommands {
    CLI::App* shader = nullptr;  // `shader` with its subcommand `check`
    CLI::App* check = nullptr;
    std::vector<std::string> check_files;
    std::string check_stage;  // empty: from each file's extension
};

void add_shader_commands(CLI::App& app, ShaderCommands& sc);

// Runs `shader check` when it was given: the exit status (0: every file compiled; 2: not), or
// kRunInHeadless (app/lesson_commands.h) in the windowed executable; nullopt when not given.
std::optional<int> run_shader_commands(const ShaderCommands& sc);

// `base` with the stages read from these files (an empty path: that stage kept, or, when `base`
// has no shader, the start it belongs with: core/shader/shader_starts.h). Each file is checked
// as the state's shader is (core/shader/glsl_source.h); throws std::runtime_error with one line,
// "FILE:LINE: what; legal: ...".
StudentShader shader_from_files(const std::string& vertex_path, const std::string& fragment_path,
                                const StudentShader& base);

// A student's code runs in this process from now on (gltutor-headless: render, shader check,
// grade's child): a wall-clock limit of `seconds` after which the process says "timeout" for
// `what` and exits with status 2, and a limit on its memory. The loops are bounded already
// (core/shader/glsl_source.h); this bounds what no rewrite can (a driver that hangs or grows).
void limit_student_code(int seconds, const std::string& what);

}  // namespace gt
