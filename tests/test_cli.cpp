// test_cli.cpp: the command line as a student meets it: exit codes, one-line errors, no
// partial output files, and rendering with no display at all.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/state/state_json.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// Runs `gltutor render` with bad input and checks the promise: exit 2, one line naming what,
// and no output file at all.
void expect_bad_render(const std::string& args, const std::string& must_mention) {
    const std::string out = temp_dir() + "/bad.png";
    std::filesystem::remove(out);
    const RunResult r = run("env -u DISPLAY " + gltutor() + " render " + args + " --out " + out);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("gltutor: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(must_mention), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << "a partial file was written for " << args;
    for (const auto& e : std::filesystem::directory_iterator(temp_dir()))
        EXPECT_EQ(e.path().filename().string().find("bad.png.tmp"), std::string::npos);
}

}  // namespace

TEST(Cli, RenderWritesTheDefaultViewWithNoDisplay) {
    const std::string out = temp_dir() + "/default.png";
    const RunResult r = run("env -u DISPLAY " + gltutor() + " render --size 268x256 --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const Image img = read_png(out);
    EXPECT_EQ(img.width, 268);
    EXPECT_EQ(img.height, 256);
    // The corner is the clear colour, 0.2 grey: 0.2 * 255 = 51 exactly.
    EXPECT_EQ(img.at(0, 0)[0], 51);
    EXPECT_EQ(img.at(0, 0)[1], 51);
    EXPECT_EQ(img.at(0, 0)[2], 51);
}

TEST(Cli, RenderWorldViewAndBothTutors) {
    for (const char* tutor : {"lightmaterial", "lightposition"}) {
        for (const char* view : {"screen", "world"}) {
            const std::string out = temp_dir() + "/" + tutor + "-" + view + ".png";
            const RunResult r = run("env -u DISPLAY " + gltutor() + " render --tutor " + tutor +
                                    " --view " + view + " --size 320x240 --out " + out);
            ASSERT_EQ(r.status, 0) << r.err;
            const Image img = read_png(out);
            // Something other than the background was drawn.
            int lit = 0;
            for (int y = 0; y < img.height; ++y)
                for (int x = 0; x < img.width; ++x) lit += img.at(x, y)[0] != img.at(0, 0)[0];
            EXPECT_GT(lit, 1000) << tutor << " " << view;
        }
    }
}

TEST(Cli, StatePrintsJsonThatRenderAccepts) {
    const RunResult r = run(gltutor() + " state --tutor lightposition");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["tutor"], "lightposition");
    EXPECT_EQ(j["lights"][0]["position"], nlohmann::json::parse("[1.5, 1, 1, 0]"));
    // Edited and fed back.
    auto edited = j;
    edited["material"]["front"]["shininess"] = 100;
    const std::string path = temp_dir() + "/edited.json";
    write_text(path, edited.dump(2));
    const RunResult r2 = run(gltutor() + " state --state " + path);
    ASSERT_EQ(r2.status, 0) << r2.err;
    EXPECT_EQ(nlohmann::json::parse(r2.out)["material"]["front"]["shininess"], 100);
    const RunResult r3 = run("env -u DISPLAY " + gltutor() + " render --state " + path +
                             " --size 64x64 --out " + temp_dir() + "/edited.png");
    EXPECT_EQ(r3.status, 0) << r3.err;
}

TEST(Cli, ModelsListsTheBuiltInsAndTheClassicModels) {
    const RunResult r = run(gltutor() + " models");
    ASSERT_EQ(r.status, 0);
    EXPECT_EQ(r.out, "teapot\ntorus\nsphere\ncube\ncone\ncylinder\nplane\nicosahedron\nsoccerball\nal\n");
}

// The classic models load by name, from the data folder beside the executables (here the
// build tree's copy of the project's data/models), on the command line and in state files.
TEST(Cli, ClassicModelsRenderByNameAndFromAStateFile) {
    const std::string d = temp_dir();
    const RunResult r = run("env -u DISPLAY " + gltutor() + " render --model soccerball --tutor lightposition "
                            "--size 200x200 --out " + d + "/ball.png");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // lightposition draws the ball in its own materials: white and black patches.
    const Image ball = read_png(d + "/ball.png");
    int white = 0, black = 0;
    for (int y = 0; y < ball.height; ++y)
        for (int x = 0; x < ball.width; ++x) {
            const uint8_t* p = ball.at(x, y);
            white += p[0] > 180 && p[1] > 180 && p[2] > 180;
            black += p[0] < 30 && p[1] < 30 && p[2] < 30;
        }
    EXPECT_GT(white, 2000);
    EXPECT_GT(black, 500);
    write_text(d + "/al.json", R"({"tutor": "lightmaterial", "model": {"name": "al"}})");
    const RunResult s = run("env -u DISPLAY " + gltutor() + " state --state " + d + "/al.json");
    ASSERT_EQ(s.status, 0) << s.err;
    EXPECT_EQ(nlohmann::json::parse(s.out)["model"]["name"], "al");
    const RunResult a = run("env -u DISPLAY " + gltutor() + " render --state " + d + "/al.json --size 64x64 --out " +
                            d + "/al.png");
    ASSERT_EQ(a.status, 0) << a.err;
    const RunResult g = run(gltutor() + " export --format glut --model soccerball --out " + d + "/ball.c");
    ASSERT_EQ(g.status, 0) << g.err;
    EXPECT_NE(slurp(d + "/ball.c").find("soccerball: "), std::string::npos);
    // A misspelt name is one line that lists the names.
    expect_bad_render("--model soccerbal", "--model soccerbal: not a model's name (see gltutor models)");
}

TEST(Cli, BadInputGivesOneLineAndNoFile) {
    const std::string d = temp_dir();
    write_text(d + "/malformed.json", "{\n  \"lights\": [ {\"enabled\": tru } ]\n}\n");
    expect_bad_render("--state " + d + "/malformed.json", "malformed.json:2:");
    write_text(d + "/unknown.json", "{\n  \"lights\": [ {\"colour\": [1,1,1,1]} ]\n}\n");
    expect_bad_render("--state " + d + "/unknown.json", "unknown.json:2: field lights[0].colour: unknown field");
    write_text(d + "/type.json", "{\"material\": {\"front\": {\"shininess\": \"shiny\"}}}");
    expect_bad_render("--state " + d + "/type.json", "material.front.shininess: expected a number");
    write_text(d + "/range.json", "{\"material\": {\"front\": {\"shininess\": 129}}}");
    expect_bad_render("--state " + d + "/range.json", "legal: [0, 128]");
    expect_bad_render("--state " + d + "/does-not-exist.json", "does-not-exist.json");
    expect_bad_render("--state " + d, "is a directory");
    expect_bad_render("--size 0x100", "--size 0x100");
    expect_bad_render("--size big", "WIDTHxHEIGHT");
    expect_bad_render("--tutor lightshow", "lightshow");
    expect_bad_render("--view side", "--view side");
    expect_bad_render("--model nosuchmodel", "nosuchmodel");
}

// The issue's hostile files: 50 000 nested arrays (100 KB) and objects. Refused with one line
// naming the file and the limit, like any other bad state.
TEST(Cli, DeeplyNestedStateIsOneLineExit2) {
    const std::string d = temp_dir();
    std::string arrays(50000, '[');
    arrays += std::string(50000, ']');
    write_text(d + "/deep-arrays.json", arrays);
    std::string objects;
    for (int i = 0; i < 50000; ++i) objects += "{\"a\":";
    write_text(d + "/deep-objects.json", objects);
    for (const char* name : {"deep-arrays.json", "deep-objects.json"})
        expect_bad_render("--state " + d + "/" + name,
                          std::string(name) + ":1: arrays and objects nested more than 32 deep; legal: at most 32 levels");
    write_text(d + "/huge.json", "{}" + std::string(kMaxStateFileBytes, ' '));
    expect_bad_render("--state " + d + "/huge.json", "huge.json: " + std::to_string(kMaxStateFileBytes + 2) +
                                                         " bytes is too large; legal: at most " +
                                                         std::to_string(kMaxStateFileBytes) + " bytes");
}

TEST(Cli, UnwritableOutputIsOneLineExit2) {
    const RunResult r = run("env -u DISPLAY " + gltutor() + " render --out /nonexistent-dir/x.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("/nonexistent-dir/x.png"), std::string::npos) << r.err;
}

TEST(Cli, UnknownOptionIsExit2) {
    const RunResult r = run(gltutor() + " render --colour red --out x.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
}
