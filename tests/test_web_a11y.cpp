// test_web_a11y.cpp: the page for everyone, in Debian's headless Chromium, driven by
// tests/web/mirror_test.mjs: the accessible mirror agrees with every number the command window
// drew and with the state, keys in it change the scene one undo step per press and the picture
// follows (held to `gltutor render` of the state, as a drag is), axe-core finds no WCAG 2.1 A
// or AA violation, the live region says the score and the verdict; a finger drags a number,
// orbits and zooms the world view and opens a colour's picker; and at a phone's and a tablet's
// size, portrait, with lecture11 open, nothing overlaps and no widget is cut.
//
// Skipped, with the reason, where the page is not built or Chromium or the driver's npm packages
// are not installed (tests/web_page.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "test_helpers.h"
#include "ui/edit.h"
#include "web_page.h"

using namespace gt;
using namespace gt::test;
using nlohmann::json;

namespace {

// The work directory of one run of mirror_test.mjs for every test here (one browser, a few pages).
const std::string &mirror_run() {
    static std::string work, failure;
    static bool ran = false;
    if (!ran) {
        ran = true;
        work = temp_dir() + "/web_a11y";
        std::filesystem::remove_all(work);
        std::filesystem::create_directories(work);
        if (!std::filesystem::exists(std::string(GLTUTOR_SOURCE_DIR) +
                                     "/tests/web/node_modules/axe-core")) {
            failure = "no tests/web/node_modules/axe-core (npm ci in tests/web)";
        } else {
            const RunResult r =
                run("cd " + std::string(GLTUTOR_SOURCE_DIR) +
                    "/tests/web && timeout 600 node mirror_test.mjs " + web_dir() + " " + work);
            if (r.status != 0)
                failure = r.out + r.err + slurp(work + "/a11y/console.txt");
        }
        if (!failure.empty())
            work = "";
    }
    if (work.empty())
        ADD_FAILURE() << "mirror_test.mjs: " << failure;
    return work;
}

json read_json(const std::string &name) {
    return json::parse(slurp(mirror_run() + "/a11y/" + name));
}

Scene scene_of(const json &state) {
    return scene_from_json(state.dump(), "the page's state", Tutor::LightMaterial);
}

long pixels_changed(const Image &a, const Image &b) {
    long n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])) > 2) {
                    ++n;
                    break;
                }
    return n;
}

double mean_difference(const Image &a, const Image &b) {
    double sum = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c)
                sum += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
    return sum / (3.0 * a.width * a.height);
}

bool inside(const json &r, const json &outer, float slack = 0.5f) {
    const float x = r[0], y = r[1], w = r[2], h = r[3], ox = outer[0], oy = outer[1], ow = outer[2],
                oh = outer[3];
    return x >= ox - slack && y >= oy - slack && x + w <= ox + ow + slack &&
           y + h <= oy + oh + slack;
}

bool overlap(const json &a, const json &b) {
    const float ax = a[0], ay = a[1], aw = a[2], ah = a[3], bx = b[0], by = b[1], bw = b[2],
                bh = b[3];
    return ax < bx + bw && bx < ax + aw && ay < by + bh && by < ay + ah;
}

void TheMirrorAgreesWithEveryDrawnNumber() {
    const json m = read_json("mirror.json");
    const Scene s = scene_of(m["state"]);
    std::map<std::string, json> elements;
    for (const json &e : m["elements"])
        elements[e["key"]] = e;
    int numbers = 0, switches = 0;
    for (const json &sp : m["spans"]) {
        const ParamDesc *p = find_param(sp["path"].get<std::string>());
        if (!p)
            continue;
        const int k = sp["component"];
        const std::string key = p->path + "#" + std::to_string(k);
        ASSERT_TRUE(elements.count(key)) << key << " is drawn but not in the mirror";
        const json &e = elements[key];
        const float v = ui::param_value(s, *p, k);
        if (e["role"] == "spinbutton") {
            ++numbers;
            EXPECT_EQ(e["text"], sp["text"]) << key;  // aria-valuetext: the drawn text
            EXPECT_EQ(e["value"], sp["text"]) << key; // what the field shows
            EXPECT_NEAR(std::stof(e["now"].get<std::string>()), v, 1e-5) << key;
            EXPECT_EQ(std::stof(e["min"].get<std::string>()), p->min) << key;
            if (std::isfinite(p->max))
                EXPECT_EQ(std::stof(e["max"].get<std::string>()), p->max) << key;
            else
                EXPECT_TRUE(e["max"].is_null()) << key;
            EXPECT_NE(e["help"].get<std::string>().find(p->help), std::string::npos) << key;
        } else if (e["role"] == "switch") {
            ++switches;
            EXPECT_EQ(e["checked"], v != 0 ? "true" : "false") << key;
        }
        EXPECT_FALSE(e["name"].get<std::string>().empty()) << key;
    }
    EXPECT_GE(numbers, 20);
    ASSERT_TRUE(elements.count("material.front.diffuse#0"));
    EXPECT_EQ(elements["material.front.diffuse#0"]["name"], "front material diffuse, red");
    EXPECT_EQ(elements["lights[0].position#0"]["name"], "light 0 position, x");
    // The actions are buttons; the canvas says what it shows.
    int buttons = 0;
    for (const json &e : m["elements"])
        buttons += e["role"] == "button";
    EXPECT_GE(buttons, 30);
    EXPECT_NE(
        m["canvas"].get<std::string>().find("The lightmaterial tutor, Material page: the torus"),
        std::string::npos)
        << m["canvas"];
}

void KeysInTheMirrorChangeTheSceneOneStepEachAndThePictureFollows() {
    const json k = read_json("keys.json");
    const ParamDesc &kd = *find_param("material.front.diffuse");
    float v = k["before"]["material"]["front"]["diffuse"][0];
    size_t depth = k["undo_depth_before"];
    EXPECT_EQ(k["focus_in_code"]["path"], "material.front.diffuse")
        << "the focused element's number has the ring";
    const float steps[] = {1, 0.1f, 10, -1};
    ASSERT_EQ(k["presses"].size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        const json &p = k["presses"][i];
        v = kd.clamp(v + steps[i] * kd.step);
        EXPECT_NEAR(p["kd"].get<float>(), v, 1e-5) << p;
        EXPECT_EQ(p["undo_depth"].get<size_t>(), ++depth) << "one undo step per press: " << p;
        EXPECT_NEAR(std::stof(p["now"].get<std::string>()), v, 1e-5) << p;
        EXPECT_EQ(p["text"], p["value"]);
    }
    EXPECT_EQ(k["typed"], 77.5);
    EXPECT_EQ(k["refused"]["shininess"], 77.5);
    const std::string error = k["refused"]["error"];
    EXPECT_EQ(error, "'lots' is not a number for material.front.shininess; legal: [0, 128]");
    EXPECT_NE(k["refused"]["live"].get<std::string>().find(error), std::string::npos)
        << "said in the live region";
    EXPECT_NE(k["undone"].get<float>(), 77.5f) << "the Undo button took the typed value back";
    EXPECT_EQ(k["back_to_canvas"], "canvas");

    // The picture: it changed, and it is what `gltutor render` draws of the state the keys made.
    const std::string dir = mirror_run() + "/a11y/";
    const Image before = read_png(dir + "key_before.png"), after = read_png(dir + "key_after.png");
    ASSERT_EQ(before.width, after.width);
    EXPECT_GT(pixels_changed(before, after), 1000) << "the keys moved the picture";
    write_text(dir + "keyed.json", k["keyed"].dump());
    const RunResult r = run("env -u DISPLAY " + gltutor() + " render --state " + dir +
                            "keyed.json --size " + std::to_string(after.width) + "x" +
                            std::to_string(after.height) + " --out " + dir + "keyed_render.png");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_LE(mean_difference(read_png(dir + "keyed_render.png"), after), 0.5);
}

void AxeFindsNoWcag21AOrAAViolation() {
    const json runs = read_json("axe.json");
    ASSERT_EQ(runs.size(), 3u);
    for (const json &r : runs) {
        EXPECT_GT(r["passes"].get<int>(), 5) << r["label"] << ": axe ran its rules";
        EXPECT_TRUE(r["violations"].empty()) << r["label"] << ": " << r["violations"].dump(2);
    }
}

void TheLiveRegionSaysTheScoreAndTheVerdict() {
    const json l = read_json("lesson.json");
    const std::string verdict = l["lesson"]["verdict"];
    ASSERT_FALSE(verdict.empty());
    EXPECT_EQ(l["verdict"], verdict);
    EXPECT_NE(l["score"].get<std::string>().find("passes at"), std::string::npos) << l["score"];
    EXPECT_NE(l["canvas"].get<std::string>().find("step 5 of 23"), std::string::npos)
        << l["canvas"];
    EXPECT_NE(l["canvas"].get<std::string>().find("Score: difference"), std::string::npos)
        << l["canvas"];
}

void AFingerDragsANumberOrbitsAndZoomsTheWorldViewAndOpensAPicker() {
    const json t = read_json("touch.json");
    EXPECT_GT(t["dragged"]["after"].get<float>(), t["dragged"]["before"].get<float>() + 0.05f)
        << t["dragged"];
    EXPECT_EQ(t["dragged"]["undo_depth"], 1) << "one drag, one undo step";
    EXPECT_FALSE(t["dragged"]["dragging"].get<bool>());
    EXPECT_NE(t["cam1"]["yaw"], t["cam0"]["yaw"]) << "a finger orbits the world view";
    EXPECT_LT(t["cam2"]["distance"].get<float>(), t["cam1"]["distance"].get<float>() - 0.5f)
        << "spreading fingers zoom in";
    EXPECT_TRUE(t["picker"].get<bool>()) << "a long press on a colour opens its picker";
    EXPECT_EQ(t["counts"]["long_presses"], 1) << t["counts"];
    EXPECT_EQ(t["counts"]["drags"], 2) << t["counts"];
}

void PortraitLayoutsOverlapNothingAndCutNoWidget() {
    const json layouts = read_json("layouts.json");
    ASSERT_EQ(layouts.size(), 2u);
    for (const json &l : layouts) {
        const std::string size = l["size"].dump();
        EXPECT_TRUE(l["stacked"].get<bool>()) << size;
        const json parts[] = {l["screen"], l["world"], l["command"]};
        for (int i = 0; i < 3; ++i) {
            EXPECT_TRUE(inside(parts[i], json{0, 0, l["window"][0], l["window"][1]})) << size;
            for (int j = i + 1; j < 3; ++j)
                EXPECT_FALSE(overlap(parts[i], parts[j])) << size << " parts " << i << " " << j;
        }
        // The lesson panel over the world view, and each of its widgets whole inside it.
        const json &panel = l["lesson"]["panel"];
        EXPECT_TRUE(inside(panel, l["world"])) << size << " " << panel;
        EXPECT_GE(l["lesson"]["items"].size(), 23u + 5u) << size;
        for (const auto &[id, r] : l["lesson"]["items"].items())
            EXPECT_TRUE(inside(r, panel)) << size << " lesson widget '" << id << "' " << r
                                          << " is cut by the panel " << panel;
        // Every number of the code across the command window: none cut at its right edge.
        for (const json &r : l["spans"])
            EXPECT_TRUE(inside(r, l["command"], 2)) << size << " " << r;
    }
}

} // namespace

// One browser for all of it: each part a scope of its own in the report.
TEST(WebPageA11y, MirrorKeysAxeLiveRegionTouchAndPortraitLayouts) {
    const std::string why = missing();
    if (!why.empty())
        GTEST_SKIP() << why;
    if (mirror_run().empty())
        return;
    {
        SCOPED_TRACE("TheMirrorAgreesWithEveryDrawnNumber");
        TheMirrorAgreesWithEveryDrawnNumber();
    }
    {
        SCOPED_TRACE("KeysInTheMirrorChangeTheSceneOneStepEachAndThePictureFollows");
        KeysInTheMirrorChangeTheSceneOneStepEachAndThePictureFollows();
    }
    {
        SCOPED_TRACE("AxeFindsNoWcag21AOrAAViolation");
        AxeFindsNoWcag21AOrAAViolation();
    }
    {
        SCOPED_TRACE("TheLiveRegionSaysTheScoreAndTheVerdict");
        TheLiveRegionSaysTheScoreAndTheVerdict();
    }
    {
        SCOPED_TRACE("AFingerDragsANumberOrbitsAndZoomsTheWorldViewAndOpensAPicker");
        AFingerDragsANumberOrbitsAndZoomsTheWorldViewAndOpensAPicker();
    }
    {
        SCOPED_TRACE("PortraitLayoutsOverlapNothingAndCutNoWidget");
        PortraitLayoutsOverlapNothingAndCutNoWidget();
    }
}
