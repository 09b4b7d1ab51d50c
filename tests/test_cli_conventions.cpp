// test_cli_conventions.cpp: the command line keeps the conventions people already have. What
// the command line names wins over the last session (in a real window under Xvfb); `--out -`
// is standard output; `export` prints to standard output without --out (test_export.cpp);
// --version and --version --verbose; the manual page lists what --help lists; and every
// subcommand that draws takes the same scene options (--tutor, --state, --model, --view).
#include <gtest/gtest.h>


#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "core/image/image.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;
using nlohmann::json;

namespace {

bool on_path(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

std::string headless() {
    return std::string(GLTUTOR_BINARY_DIR) + "/gltutor-headless";
}

// Runs a command in a virtual X server of its own. xvfb-run -a takes the first free display
// number; two servers starting at the same moment can pick the same one, and the one that
// loses is started again.
RunResult run_in_x(const std::string& cmd) {
    for (int attempt = 0;; ++attempt) {
        RunResult r = run("xvfb-run -a -s '-screen 0 1920x1080x24' " + cmd);
        if (attempt < 5 && r.status == 1 && r.err.find("Xvfb failed to start") != std::string::npos)
            continue;
        return r;
    }
}

#define REQUIRE_XVFB()                                                                             \
    if (!on_path("xvfb-run"))                                                                      \
    GTEST_SKIP() << "needs xvfb-run (apt-get install xvfb xauth)"

bool same_pixels(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

// The PNG in `bytes`, or an empty image when they are not one.
Image png_or_empty(const std::string& bytes) {
    try {
        return decode_png(bytes);
    } catch (const std::runtime_error&) {
        return {};
    }
}

const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

// The subcommands `--help` lists under "Subcommands:", in order.
std::vector<std::string> help_subcommands(const std::string& help) {
    std::vector<std::string> names;
    std::istringstream in(help);
    std::string line;
    bool in_list = false;
    while (std::getline(in, line)) {
        if (line == "Subcommands:") {
            in_list = true;
            continue;
        }
        if (!in_list)
            continue;
        if (line.rfind("  ", 0) != 0)
            break;
        std::istringstream words(line);
        std::string name;
        words >> name;
        names.push_back(name);
    }
    return names;
}

} // namespace

// ---- what the command line names wins; the session restores the rest -----------------------

TEST(CliConventions, TutorOnTheCommandLineWinsOverTheSession) {
    REQUIRE_XVFB();
    const std::string dir = temp_dir() + "/tutor-wins";
    std::filesystem::remove_all(dir);
    // The last session was in lightmaterial, with a material of its own.
    Session ses;
    ses.active = Tutor::LightMaterial;
    ses.scenes[0].front = *find_preset("Obsidian");
    save_session_file(dir + "/config/gltutor/session.json", ses);
    const std::string env = "env XDG_CONFIG_HOME=" + dir + "/config ";
    const std::string window = " --window-size 1280x800 --frames 3 --screenshot ";

    RunResult r =
        run_in_x(env + gltutor() + " --tutor lightposition" + window + dir + "/named.png");
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_in_x(env + gltutor() + " --fresh --tutor lightposition" + window + dir + "/fresh.png");
    ASSERT_EQ(r.status, 0) << r.err;
    // Without --tutor the session's tutor is shown: the session was there to be read.
    r = run_in_x(env + gltutor() + window + dir + "/session.png");
    ASSERT_EQ(r.status, 0) << r.err;

    const Image named = read_png(dir + "/named.png"), fresh = read_png(dir + "/fresh.png");
    EXPECT_EQ(named.width, 1280);
    EXPECT_EQ(named.height, 800);
    EXPECT_TRUE(same_pixels(named, fresh)) << "--tutor lightposition with a lightmaterial session "
                                              "is not the fresh lightposition view";
    EXPECT_FALSE(same_pixels(read_png(dir + "/session.png"), fresh));
    // A screenshot run does not save the session.
    EXPECT_TRUE(load_session_file(dir + "/config/gltutor/session.json") == ses);
}

TEST(CliConventions, TheSessionRestoresWhatTheCommandLineDoesNotName) {
    REQUIRE_XVFB();
    const std::string dir = temp_dir() + "/session-rest";
    std::filesystem::remove_all(dir);
    Session ses;
    ses.active = Tutor::LightMaterial;
    ses.pages = {"light_model", "all_code"};
    ses.scenes[0].front = *find_preset("Obsidian");
    ses.scenes[1].camera.eye = {2.5f, 1.25f, 3};
    save_session_file(dir + "/config/gltutor/session.json", ses);
    const std::string env =
        "env XDG_CONFIG_HOME=" + dir + "/config GLTUTOR_LAYOUT_FILE=" + dir + "/layout.json ";
    const std::string shot =
        " --screenshot " + dir + "/shot.png --save-state-on-exit " + dir + "/state.json";

    // --tutor: that tutor, with the session's numbers and page for it.
    RunResult r = run_in_x(env + gltutor() + " --tutor lightposition" + shot);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(load_scene_file(dir + "/state.json", Tutor::LightMaterial) == ses.scenes[1])
        << slurp(dir + "/state.json");
    json l = json::parse(slurp(dir + "/layout.json"));
    EXPECT_EQ(l["tutor"], "lightposition");
    EXPECT_EQ(l["page"], "All code");

    // --model: the session's tutor and numbers, with that model.
    r = run_in_x(env + gltutor() + " --model torus" + shot);
    ASSERT_EQ(r.status, 0) << r.err;
    Scene want = ses.scenes[0];
    want.model.name = "torus";
    EXPECT_TRUE(load_scene_file(dir + "/state.json", Tutor::LightMaterial) == want)
        << slurp(dir + "/state.json");
    l = json::parse(slurp(dir + "/layout.json"));
    EXPECT_EQ(l["page"], "Light model");

    // --state: that state for its tutor, shown; the session's page for it.
    Scene named = default_scene(Tutor::LightPosition);
    named.lights[0].position = {-1, 2, 0.5f, 1};
    write_text(dir + "/named.json", scene_to_json(named));
    r = run_in_x(env + gltutor() + " --state " + dir + "/named.json" + shot);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(load_scene_file(dir + "/state.json", Tutor::LightMaterial) == named)
        << slurp(dir + "/state.json");
    l = json::parse(slurp(dir + "/layout.json"));
    EXPECT_EQ(l["tutor"], "lightposition");
    EXPECT_EQ(l["page"], "All code");
}

// ---- `--out -` is standard output -----------------------------------------------------------

TEST(CliConventions, OutDashIsStandardOutputForRenderAndSweep) {
    const std::string dir = temp_dir() + "/out-dash";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string in_dir = "cd " + dir + " && env -u DISPLAY " + gltutor();
    const std::vector<std::string> commands = {
        " render --tutor lightposition --size 200x150 --out ",
        " sweep --param material.front.shininess --from 1 --to 64 --steps 3 --size 64x64 --out ",
    };
    for (const std::string& cmd : commands) {
        const RunResult piped = run(in_dir + cmd + "-");
        ASSERT_EQ(piped.status, 0) << cmd << piped.err;
        EXPECT_FALSE(std::filesystem::exists(dir + "/-")) << cmd << "wrote a file named -";
        const RunResult to_file = run(in_dir + cmd + "file.png");
        ASSERT_EQ(to_file.status, 0) << cmd << to_file.err;
        EXPECT_TRUE(to_file.out.empty()) << cmd;

        ASSERT_GE(piped.out.size(), 8u) << cmd;
        EXPECT_EQ(piped.out.substr(0, 8), kPngSignature) << cmd;
        EXPECT_TRUE(piped.out == slurp(dir + "/file.png"))
            << cmd << "standard output differs from the file";
        const Image decoded = png_or_empty(piped.out), from_file = read_png(dir + "/file.png");
        EXPECT_GT(decoded.width, 0) << cmd;
        EXPECT_TRUE(same_pixels(decoded, from_file)) << cmd;
    }
    EXPECT_EQ(png_or_empty(run(in_dir + commands[0] + "-").out).width, 200);
}

// ---- --version ------------------------------------------------------------------------------

TEST(CliConventions, VersionIsTheProjectVersion) {
    for (const std::string& exe : {gltutor(), headless()}) {
        const RunResult r = run("env -u DISPLAY " + exe + " --version");
        EXPECT_EQ(r.status, 0) << exe << r.err;
        EXPECT_EQ(r.out, "gltutor " GLTUTOR_PROJECT_VERSION "\n") << exe;
    }
}

namespace {

// The lines of --version --verbose as key: value.
std::map<std::string, std::string> report_lines(const std::string& out) {
    std::map<std::string, std::string> lines;
    std::istringstream in(out);
    std::string line;
    while (std::getline(in, line)) {
        const size_t colon = line.find(": ");
        if (colon != std::string::npos)
            lines[line.substr(0, colon)] = line.substr(colon + 2);
    }
    return lines;
}

}  // namespace

TEST(CliConventions, VersionVerboseWithoutADisplay) {
    const std::string config = temp_dir() + "/verbose-config";
    const RunResult r = run("env -u DISPLAY -u WAYLAND_DISPLAY XDG_CONFIG_HOME=" + config + " " +
                            gltutor() + " --version --verbose");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("gltutor " GLTUTOR_PROJECT_VERSION "\n", 0), 0u) << r.out;
    auto lines = report_lines(r.out);
    EXPECT_EQ(lines["session file"], config + "/gltutor/session.json (not written yet)") << r.out;
    EXPECT_EQ(lines["window GL"].rfind("no display", 0), 0u) << r.out;
    EXPECT_EQ(lines.count("window GL renderer"), 0u) << r.out;
    // The headless context is there without a display: Mesa's OSMesa.
    EXPECT_NE(lines["headless GL vendor"], "") << r.out;
    EXPECT_NE(lines["headless GL renderer"], "") << r.out;
    EXPECT_NE(lines["headless GL version"].find("Mesa"), std::string::npos) << r.out;
    // A session written since is just named.
    save_session_file(config + "/gltutor/session.json", Session{});
    lines = report_lines(
        run("env -u DISPLAY XDG_CONFIG_HOME=" + config + " " + gltutor() + " --version --verbose")
            .out);
    EXPECT_EQ(lines["session file"], config + "/gltutor/session.json");
}

TEST(CliConventions, VersionVerboseInAWindowNamesBothContexts) {
    REQUIRE_XVFB();
    const RunResult r = run_in_x(gltutor() + " --version --verbose");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto lines = report_lines(r.out);
    ASSERT_EQ(lines.count("window GL"), 0u) << r.out;
    for (const char* key : {"window GL vendor", "window GL renderer", "window GL version",
                            "headless GL vendor", "headless GL renderer", "headless GL version"}) {
        ASSERT_EQ(lines.count(key), 1u) << key << "\n" << r.out;
        EXPECT_FALSE(lines.at(key).empty()) << key;
    }
    // The window asks for OpenGL 2.1 or later; what it got is reported as GL reports it.
    const std::string v = lines.at("window GL version");
    EXPECT_TRUE(v[0] >= '2' && v[0] <= '9' && v[1] == '.') << v;
    // The order a bug report reads in: the version, the session, the window, the headless.
    EXPECT_LT(r.out.find("session file:"), r.out.find("window GL vendor:"));
    EXPECT_LT(r.out.find("window GL version:"), r.out.find("headless GL vendor:"));
}

// ---- the manual page ------------------------------------------------------------------------

TEST(CliConventions, ManPageListsEverySubcommandThatHelpLists) {
    const RunResult help = run(gltutor() + " --help");
    ASSERT_EQ(help.status, 0) << help.err;
    const std::vector<std::string> listed = help_subcommands(help.out);
    ASSERT_EQ(listed,
              (std::vector<std::string>{"render", "state", "models", "export", "sweep", "inspect", "lesson", "grade", "shader"}))
        << help.out;

    const std::string page_path = std::string(GLTUTOR_BINARY_DIR) + "/gltutor.1";
    ASSERT_TRUE(std::filesystem::exists(page_path)) << "the build makes gltutor.1 (help2man)";
    const std::string page = slurp(page_path);
    // The SUBCOMMANDS section, up to the next section, in roff: each subcommand a tagged paragraph.
    const size_t start = page.find("\n.SH SUBCOMMANDS\n");
    ASSERT_NE(start, std::string::npos) << page;
    const size_t end = page.find("\n.SH ", start + 1);
    std::istringstream section(page.substr(start, end - start));
    std::vector<std::string> in_page;
    std::string line;
    while (std::getline(section, line))
        if (line == ".TP" && std::getline(section, line))
            in_page.push_back(line.substr(0, line.find(' ')));
    EXPECT_EQ(in_page, listed) << page.substr(start, end - start);
    EXPECT_NE(page.find(".SH OPTIONS"), std::string::npos);
    EXPECT_NE(page.find("\\-\\-version"), std::string::npos);

    // As man shows it.
    if (!on_path("man"))
        return;
    const RunResult man = run("MANWIDTH=80 man -l " + page_path + " | cat");
    ASSERT_EQ(man.status, 0) << man.err;
    const size_t at = man.out.find("\nSUBCOMMANDS\n");
    ASSERT_NE(at, std::string::npos) << man.out;
    for (const std::string& name : listed)
        EXPECT_TRUE(man.out.find("\n       " + name + " ", at) != std::string::npos ||
                    man.out.find("\n       " + name + "\n", at) != std::string::npos)
            << name << "\n"
            << man.out;
    // Each option of --help is an option of the page, its description below it (help2man
    // needs two spaces between the two in --help to tell them apart).
    std::istringstream help_lines(help.out);
    int options = 0;
    while (std::getline(help_lines, line)) {
        if (line.rfind("  -", 0) != 0) continue;
        const size_t gap = line.find("  ", 2);
        if (gap == std::string::npos) {
            // Else the description must be on the next line, indented as CLI11 indents it.
            std::string next;
            std::getline(help_lines, next);
            EXPECT_EQ(next.rfind(std::string(20, ' '), 0), 0u) << line << " | " << next;
            continue;
        }
        const std::string tag = line.substr(2, gap - 2);
        const size_t text = line.find_first_not_of(' ', gap);
        const std::string first_word = line.substr(text, line.find(' ', text) - text);
        EXPECT_NE(man.out.find("\n       " + tag + "\n              " + first_word),
                  std::string::npos)
            << tag << "\n"
            << man.out;
        ++options;
    }
    EXPECT_GE(options, 10) << help.out;
}

// ---- the same scene options on every subcommand that draws (issue 11) -----------------------

TEST(SceneOptions, EverySubcommandThatDrawsTakesModelAndView) {
    const std::string dir = temp_dir() + "/scene-options";
    std::filesystem::create_directories(dir);
    // --model sphere must do what a state file naming the sphere does (the default is the torus).
    Scene sphere = default_scene(Tutor::LightMaterial);
    sphere.model.name = "sphere";
    write_text(dir + "/sphere.json", scene_to_json(sphere));
    const std::string exe = "env -u DISPLAY " + gltutor();
    auto must_run = [](const std::string& cmd) {
        const RunResult r = run(cmd);
        EXPECT_EQ(r.status, 0) << cmd << "\n" << r.err;
        return r.out;
    };

    // render and sweep draw a view: --model and --view world.
    for (const std::string view : {"screen", "world"}) {
        const std::string png =
            must_run(exe + " render --model sphere --view " + view + " --size 128x128 --out -");
        // (EXPECT_TRUE: a failure names the view, not the PNG's bytes.)
        EXPECT_TRUE(png == must_run(exe + " render --state " + dir + "/sphere.json --view " + view +
                                    " --size 128x128 --out -"))
            << view;
        EXPECT_TRUE(png != must_run(exe + " render --view " + view + " --size 128x128 --out -"))
            << view << ": the same as the default torus";
        // A sweep's first cell, at the state's own shininess, is that render.
        char shininess[32];
        std::snprintf(shininess, sizeof shininess, "%.9g",
                      static_cast<double>(sphere.front.shininess));
        const std::string sheet = must_run(exe + " sweep --model sphere --view " + view +
                                           " --param material.front.shininess --from " + shininess +
                                           " --to 128 --steps 2 --size 128x128 --out -");
        const Image cells = png_or_empty(sheet), one = png_or_empty(png);
        ASSERT_EQ(cells.width, 256) << view;
        ASSERT_EQ(one.width, 128);
        int differ = 0;
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 128; ++x)
                differ += std::memcmp(cells.at(x, y), one.at(x, y), 3) != 0;
        EXPECT_EQ(differ, 0) << view << ": the sweep's first cell is not the render";
    }
    const std::string world =
        must_run(exe + " render --model sphere --view world --size 128x128 --out -");
    EXPECT_TRUE(world != must_run(exe + " render --model sphere --view screen --size 128x128 --out -"));

    // inspect, export and state take --model too.
    const std::string at = " inspect --size 128x128 --at 40,64";
    const json hit = json::parse(must_run(exe + at + " --model sphere"));
    EXPECT_EQ(hit, json::parse(must_run(exe + at + " --state " + dir + "/sphere.json")));
    EXPECT_NE(hit, json::parse(must_run(exe + at)));
    const std::string glut = must_run(exe + " export --format glut --model sphere");
    EXPECT_EQ(glut, must_run(exe + " export --format glut --state " + dir + "/sphere.json"));
    EXPECT_NE(glut.find("gltutor's sphere"), std::string::npos);
    EXPECT_EQ(json::parse(must_run(exe + " state --model sphere"))["model"]["name"], "sphere");

    // A view that is not one is one line, exit 2, on both.
    for (const char* cmd :
         {" render --out x.png",
          " sweep --param material.front.shininess --from 1 --to 2 --out x.png"}) {
        const RunResult r = run("cd " + dir + " && " + exe + cmd + " --view side");
        EXPECT_EQ(r.status, 2) << cmd;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find("--view side: legal: screen, world"), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
    }
}
