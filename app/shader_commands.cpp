// shader_commands.cpp: `gltutor shader check` and the shader files of the scene options
// (shader_commands.h). Bad input throws (app/cli.cpp prints it, exit status 2).
#include "app/shader_commands.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "app/cli.h"
#include "app/lesson_commands.h"
#include "core/shader/glsl_source.h"
#include "core/shader/shader_starts.h"
#include "core/state/state_json.h"
#ifdef GLTUTOR_HEADLESS
#include "core/render/offscreen.h"
#include "core/shader/student_program.h"
#endif

namespace gt {

void add_shader_commands(CLI::App& app, ShaderCommands& sc) {
    sc.shader = app.add_subcommand("shader", "Student shaders: `shader check FILE...`");
    sc.shader->require_subcommand(1, 1);
    sc.check = sc.shader->add_subcommand(
        "check", "Compile GLSL files headless: each error as FILE:LINE: message (exit 2), or that it compiled");
    sc.check->add_option("FILE", sc.check_files, "GLSL files: .vert is a vertex shader, .frag a fragment shader")
        ->required();
    sc.check->add_option("--stage", sc.check_stage, "vertex or fragment, for every FILE whatever its name")
        ->type_name("STAGE");
}

namespace {

// What a file holds, checked as the state's shader is: "FILE:LINE: what; legal: ...".
std::string read_shader_file(const std::string& path, ShaderStage stage) {
    // Twice the limit is read, so that a file just over it says its size, not "too large".
    std::string text = read_text_file(path, 2 * kMaxGlslBytes);
    if (auto d = check_glsl(text, stage))
        throw std::runtime_error(path + ":" + std::to_string(std::max(d->line, 1)) + ": " + d->message);
    return text;
}

[[maybe_unused]] ShaderStage stage_of(const std::string& path, const std::string& named) {
    const std::string s = named.empty() ? std::filesystem::path(path).extension().string() : named;
    if (s == "vertex" || s == ".vert" || s == ".vs" || s == ".glslv") return ShaderStage::Vertex;
    if (s == "fragment" || s == ".frag" || s == ".fs" || s == ".glslf") return ShaderStage::Fragment;
    if (!named.empty()) throw std::runtime_error("--stage " + named + ": legal: vertex, fragment");
    throw std::runtime_error(path + ": which stage is it? legal: a name ending in .vert or .frag, or --stage vertex|fragment");
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitized = true;
#else
constexpr bool kAddressSanitized = false;
#endif
#else
constexpr bool kAddressSanitized = false;
#endif

[[maybe_unused]] const char* timeout_what = "";
[[maybe_unused]] void on_alarm(int) {
    // Only async-signal-safe calls here.
    const char head[] = "gltutor: error: ";
    const char tail[] = ": timeout: the student's shader ran past the time limit\n";
    (void)!::write(STDERR_FILENO, head, sizeof head - 1);
    (void)!::write(STDERR_FILENO, timeout_what, std::strlen(timeout_what));
    (void)!::write(STDERR_FILENO, tail, sizeof tail - 1);
    ::_exit(kExitBadInput);
}

}  // namespace

StudentShader shader_from_files(const std::string& vertex_path, const std::string& fragment_path,
                                const StudentShader& base) {
    StudentShader s = base;
    const bool had = base.active();
    if (!vertex_path.empty()) s.vertex = read_shader_file(vertex_path, ShaderStage::Vertex);
    if (!fragment_path.empty()) s.fragment = read_shader_file(fragment_path, ShaderStage::Fragment);
    if (!had) {
        // The stage not given is the start the given one belongs with.
        if (vertex_path.empty()) s.vertex.clear();
        if (fragment_path.empty()) s.fragment.clear();
        complete_student_shader(s);
    }
    return s;
}

void limit_student_code(int seconds, const std::string& what) {
    static std::string held;
    held = what;
    timeout_what = held.c_str();
    struct sigaction sa {};
    sa.sa_handler = on_alarm;
    ::sigaction(SIGALRM, &sa, nullptr);
    ::alarm(static_cast<unsigned>(seconds));
    if (!kAddressSanitized) {
        // 8 GiB of address space: llvmpipe's threads and a large OBJ fit, a runaway does not take
    // the machine (AddressSanitizer reserves terabytes of address space, so not under it).
        struct rlimit rl {};
        rl.rlim_cur = rl.rlim_max = rlim_t{8} << 30;
        ::setrlimit(RLIMIT_AS, &rl);
    }
}

std::optional<int> run_shader_commands(const ShaderCommands& sc) {
    if (!sc.check || !*sc.check) return std::nullopt;
#ifndef GLTUTOR_HEADLESS
    return kRunInHeadless;
#else
    limit_student_code(10, "shader check");
    OffscreenContext ctx(16, 16);
    int status = 0;
    for (const std::string& path : sc.check_files) {
        try {
            const ShaderStage stage = stage_of(path, sc.check_stage);
            const std::string text = read_text_file(path, 2 * kMaxGlslBytes);
            const std::vector<GlslDiagnostic> found = check_stage(text, stage);
            bool failed = false;
            for (const GlslDiagnostic& d : found) {
                const bool warning = d.message.rfind("warning: ", 0) == 0;
                failed |= !warning;
                std::cerr << path << ":" << std::max(d.line, 1) << ": " << d.message << "\n";
            }
            if (failed) {
                status = kExitBadInput;
            } else {
                const char* dialect = glsl_dialect(text) == GlslDialect::Core330 ? "GLSL 3.30" : "GLSL 1.10/1.20";
                std::cout << path << ": compiled (" << stage_name(stage) << " shader, " << dialect << ")\n";
            }
        } catch (const std::exception& e) {
            std::cerr << "gltutor: error: " << e.what() << "\n";
            status = kExitBadInput;
        }
    }
    return status;
#endif
}

}  // namespace gt
