// test_install.cpp: the installed program stands alone. `cmake --install` into a temporary
// prefix, the prefix moved elsewhere (so not even the install path may be baked in), then
// render, state, models and a window --screenshot run from there, from another working
// directory, under strace: no file of the build or source tree is touched, and the helper that
// runs is the prefix's own. Without its data folder it says so in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/image/image.h"
#include "test_helpers.h"
#include "x_server.h"

using namespace gt;
using namespace gt::test;
namespace fs = std::filesystem;

namespace {

// The classic ball as lightposition draws it (its own materials): white and black patches.
void expect_soccerball(const Image& img, int x0, int y0, int w, int h) {
    int white = 0, black = 0;
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) {
            const uint8_t* p = img.at(x, y);
            white += p[0] > 180 && p[1] > 180 && p[2] > 180;
            black += p[0] < 30 && p[1] < 30 && p[2] < 30;
        }
    EXPECT_GT(white, w * h / 50);
    EXPECT_GT(black, w * h / 200);
}

// Every file path the traced processes asked for, one per line of strace's output.
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

}  // namespace

TEST(Install, IntoATemporaryPrefixAndRunFromThereAlone) {
    for (const char* tool : {"strace", "Xvfb"})
        ASSERT_TRUE(on_path(tool)) << tool << " is needed (scripts/deps.sh installs it)";
    const fs::path source = fs::weakly_canonical(GLTUTOR_SOURCE_DIR);
    const fs::path build = fs::weakly_canonical(GLTUTOR_BINARY_DIR);
    const fs::path root = fs::weakly_canonical(temp_dir()) / "install";
    ASSERT_TRUE(root.string().rfind(source.string(), 0) != 0 &&
                root.string().rfind(build.string(), 0) != 0)
        << "the temporary directory " << root << " must lie outside the source and build trees";
    fs::remove_all(root);
    const fs::path prefix = root / "prefix", moved = root / "moved", elsewhere = root / "elsewhere";
    fs::create_directories(elsewhere);

    const RunResult inst = run(std::string(GLTUTOR_CMAKE_COMMAND) + " --install " + build.string() +
                               " --prefix " + prefix.string());
    ASSERT_EQ(inst.status, 0) << inst.out << inst.err;
    for (const char* f :
         {"bin/gltutor", "libexec/gltutor/gltutor-headless", "share/gltutor/models/soccerball.obj",
          "share/gltutor/models/soccerball.mtl", "share/gltutor/models/al.obj",
          "share/gltutor/models/al.mtl", "share/applications/gltutor.desktop",
          "share/icons/hicolor/256x256/apps/gltutor.png"})
        EXPECT_TRUE(fs::exists(prefix / f)) << f;
    const std::string desktop = slurp(prefix / "share/applications/gltutor.desktop");
    for (const char* line :
         {"[Desktop Entry]\n", "\nType=Application\n", "\nExec=gltutor\n", "\nIcon=gltutor\n"})
        EXPECT_NE(desktop.find(line), std::string::npos) << line << " in\n" << desktop;
    // The icon: a lit teapot on a transparent square.
    const Image icon = read_png(prefix / "share/icons/hicolor/256x256/apps/gltutor.png");
    EXPECT_EQ(icon.width, 256);
    EXPECT_EQ(icon.height, 256);
    EXPECT_EQ(icon.at(0, 0)[3], 0);
    EXPECT_EQ(icon.at(128, 128)[3], 255);
    EXPECT_GT(icon.at(128, 128)[0] + icon.at(128, 128)[1] + icon.at(128, 128)[2], 60) << "lit";

    fs::rename(prefix, moved);  // relocated: found relative to itself, or not at all
    const std::string gltutor_bin = (moved / "bin/gltutor").string();
    const std::string cfg = (root / "config").string();
    int traced = 0;
    const auto run_there = [&](const std::string& env, const std::string& args) {
        const std::string trace = (root / ("trace" + std::to_string(traced++) + ".txt")).string();
        RunResult r =
            run("cd " + elsewhere.string() +
                " && env -u DISPLAY -u WAYLAND_DISPLAY XDG_CONFIG_HOME=" + cfg + " " + env +
                " strace -f -qq -e trace=%file -o " + trace + " " + gltutor_bin + " " + args);
        const std::string t = slurp(trace);
        EXPECT_FALSE(t.empty()) << "strace wrote nothing";
        for (const std::string& l : lines_of(t)) {
            EXPECT_EQ(l.find(source.string()), std::string::npos)
                << args << ": touched the source tree: " << l;
            EXPECT_EQ(l.find(build.string()), std::string::npos)
                << args << ": touched the build tree: " << l;
            EXPECT_EQ(l.find(prefix.string() + "/"), std::string::npos)
                << args << ": the old prefix: " << l;
        }
        return std::pair{r, t};
    };

    // render: the helper that runs is the prefix's own, in libexec/gltutor.
    {
        const auto [r, trace] = run_there(
            "", "render --model soccerball --tutor lightposition --size 200x200 --out ball.png");
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
        const std::string helper = (moved / "bin/../libexec/gltutor/gltutor-headless").string();
        EXPECT_NE(trace.find("execve(\"" + helper + "\""), std::string::npos)
            << trace.substr(0, 2000);
        EXPECT_NE(trace.find((moved / "share/gltutor/models/soccerball.obj").string()),
                  std::string::npos)
            << "reads the prefix's classic model";
        const Image ball = read_png(elsewhere / "ball.png");
        EXPECT_EQ(ball.width, 200);
        expect_soccerball(ball, 0, 0, 200, 200);
    }
    {
        const auto [r, trace] = run_there("", "state --tutor lightposition");
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(nlohmann::json::parse(r.out)["tutor"], "lightposition");
    }
    {
        const auto [r, trace] = run_there("", "models");
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("\nsoccerball\nal\n"), std::string::npos) << r.out;
    }
    // The window, on an X server of this test's own.
    {
        const XServer xserver;
        ASSERT_TRUE(xserver.ok()) << "Xvfb did not start";
        const std::string layout = (root / "layout.json").string();
        const auto [r, trace] = run_there(
            "DISPLAY=" + xserver.display() + " GLTUTOR_LAYOUT_FILE=" + layout,
            "--fresh --tutor lightposition --model soccerball --screenshot shot.png --frames 3");
        ASSERT_EQ(r.status, 0) << r.err;
        const Image shot = read_png(elsewhere / "shot.png");
        EXPECT_EQ(shot.width, 1280);
        EXPECT_EQ(shot.height, 800);
        const nlohmann::json l = nlohmann::json::parse(slurp(layout));
        EXPECT_EQ(l["monospaced_ttf"], true) << "the font was found";
        const auto& sc = l["screen"];
        expect_soccerball(shot, sc[0].get<int>(), sc[1].get<int>(), sc[2].get<int>(),
                          sc[3].get<int>());
    }
    // Without its data folder, a classic model is one line that says where it looked.
    fs::rename(moved / "share/gltutor/models", moved / "share/gltutor/models.away");
    {
        const auto [r, trace] = run_there("", "render --model soccerball --out no.png");
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(r.err.rfind("gltutor: error: soccerball: gltutor's data folder with the classic "
                              "models was not found",
                              0),
                  0u)
            << r.err;
        EXPECT_NE(
            r.err.find((moved / "libexec/gltutor/../../share/gltutor").lexically_normal().string()),
            std::string::npos)
            << r.err;
        EXPECT_FALSE(fs::exists(elsewhere / "no.png"));
    }
    fs::remove_all(root);
}
