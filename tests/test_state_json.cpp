// test_state_json.cpp: the state file. Round trips, partial files, and one clear error per
// kind of bad input, with the file, line and field named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "core/state/params.h"
#include "core/state/state_json.h"

using namespace gt;

namespace {

std::string error_of(const std::string& text, Tutor t = Tutor::LightMaterial) {
    try {
        scene_from_json(text, "state.json", t);
    } catch (const StateError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(StateJson, DefaultsRoundTripExactly) {
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        const Scene s = default_scene(t);
        const std::string text = scene_to_json(s);
        const Scene back = scene_from_json(text, "x.json", Tutor::LightMaterial);
        EXPECT_TRUE(back == s) << text;
        EXPECT_EQ(scene_to_json(back), text);
    }
}

TEST(StateJson, FieldsAreNamedAsGlNamesThem) {
    const auto j = nlohmann::json::parse(scene_to_json(default_scene(Tutor::LightMaterial)));
    EXPECT_EQ(j["tutor"], "lightmaterial");
    EXPECT_EQ(j["lights"].size(), 8u);
    EXPECT_EQ(j["lights"][0]["position"], nlohmann::json::parse("[-2, 2, 2, 1]"));
    EXPECT_EQ(j["lights"][0]["spot_cutoff"], 180);
    EXPECT_EQ(j["lights"][0]["quadratic_attenuation"], 0);
    EXPECT_NEAR(j["material"]["front"]["shininess"].get<double>(), 9.84615, 1e-5);
    EXPECT_EQ(j["material"]["front"]["diffuse"].size(), 4u);
    EXPECT_EQ(j["light_model"]["local_viewer"], false);
    EXPECT_EQ(j["camera"]["eye"], nlohmann::json::parse("[0, 0, 3]"));
    EXPECT_EQ(j["model"]["name"], "torus");
}

TEST(StateJson, RandomEditsRoundTrip) {
    std::mt19937 rng(7);
    for (int iter = 0; iter < 200; ++iter) {
        Scene s = default_scene(iter % 2 ? Tutor::LightPosition : Tutor::LightMaterial);
        for (const auto& p : param_table()) {
            if (p.kind != ParamKind::Float) continue;
            for (int c = 0; c < p.count; ++c) {
                const float hi = std::isinf(p.max) ? 5.0f : p.max;
                float v = std::uniform_real_distribution<float>(p.min, hi)(rng);
                if (p.cutoff_special) v = std::uniform_real_distribution<float>(0, 90)(rng);
                p.floats(s)[c] = v;
            }
        }
        s.camera.znear = 0.5f;
        s.camera.zfar = 9.0f;
        const Scene back = scene_from_json(scene_to_json(s), "r.json", Tutor::LightMaterial);
        ASSERT_TRUE(back == s) << scene_to_json(s);
    }
}

TEST(StateJson, PartialFileFillsFromTheTutorsDefaults) {
    const Scene s = scene_from_json(R"({"tutor": "lightposition",
        "lights": [{"spot_cutoff": 45}], "material": {"front": {"shininess": 100}}})",
                                    "p.json", Tutor::LightMaterial);
    Scene expect = default_scene(Tutor::LightPosition);
    expect.lights[0].spot_cutoff = 45;
    expect.front.shininess = 100;
    EXPECT_TRUE(s == expect);
    // Without "tutor" the caller's tutor decides the defaults.
    EXPECT_EQ(scene_from_json("{}", "e.json", Tutor::LightPosition).model.name, "teapot");
}

TEST(StateJson, MalformedJsonNamesFileAndLine) {
    const std::string e = error_of("{\n  \"lights\": [\n    {\"enabled\": true,,}\n  ]\n}\n");
    EXPECT_EQ(e.rfind("state.json:3: ", 0), 0u) << e;
    EXPECT_NE(e.find("syntax error"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

TEST(StateJson, UnknownFieldIsNamedWithItsLine) {
    const std::string e = error_of("{\n  \"camera\": {\n    \"eyes\": [0, 0, 3]\n  }\n}");
    EXPECT_EQ(e, "state.json:3: field camera.eyes: unknown field");
}

TEST(StateJson, WrongTypeSaysWhatWasExpected) {
    const std::string e = error_of("{\"light_model\": {\"local_viewer\": 1}}");
    EXPECT_NE(e.find("field light_model.local_viewer: expected true or false"), std::string::npos) << e;
    const std::string e2 = error_of("{\"lights\": [{\"position\": [1, 2, 3]}]}");
    EXPECT_NE(e2.find("lights[0].position: expected an array of 4 numbers"), std::string::npos) << e2;
}

TEST(StateJson, OutOfRangeGivesTheLegalRange) {
    const std::string e = error_of("{\n\"lights\": [\n{\n\"spot_cutoff\": 95\n}\n]\n}");
    EXPECT_EQ(e, "state.json:4: field lights[0].spot_cutoff: 95 is out of range; legal: [0, 90] "
                 "or exactly 180");
    EXPECT_NE(error_of("{\"material\": {\"front\": {\"shininess\": 200}}}").find("legal: [0, 128]"),
              std::string::npos);
    EXPECT_NE(error_of("{\"lights\": [{\"linear_attenuation\": -1}]}").find("legal: >= 0"),
              std::string::npos);
    EXPECT_NE(error_of("{\"lights\": [{}, {}, {}, {}, {}, {}, {}, {}, {}]}").find("GL_LIGHT7"),
              std::string::npos);
    EXPECT_NE(error_of("{\"shade_model\": \"phong\"}").find("legal: one of smooth, flat"),
              std::string::npos);
    EXPECT_NE(error_of("{\"camera\": {\"near\": 5, \"far\": 2}}").find("camera.far"), std::string::npos);
}

TEST(StateJson, DuplicateFieldIsAnError) {
    EXPECT_NE(error_of("{\"rotation\": [0,0,0], \"rotation\": [1,1,1]}").find("appears twice"),
              std::string::npos);
}

TEST(StateJson, UnreadableFileIsAStateError) {
    EXPECT_THROW(load_scene_file("/nonexistent/state.json", Tutor::LightMaterial), StateError);
    try {
        load_scene_file("/nonexistent/state.json", Tutor::LightMaterial);
    } catch (const StateError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/state.json"), std::string::npos);
    }
}

namespace {

std::string repeat(const std::string& s, int n) {
    std::string out;
    out.reserve(s.size() * static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

const std::string kTooDeep = "arrays and objects nested more than 32 deep; legal: at most 32 levels";

}  // namespace

// A file of 50 000 nested brackets once took 45 s and 7.5 GB before it crashed; it is refused
// at the 33rd bracket with one line. (The time is not asserted; the suite's timeout would see it.)
TEST(StateJson, DeepNestingIsRefusedWithTheLimit) {
    const std::string arrays = repeat("[", 50000) + repeat("]", 50000);
    const std::string objects = repeat("{\"a\":", 50000);
    for (const std::string* text : {&arrays, &objects}) {
        const std::string e = error_of(*text);
        EXPECT_EQ(e, "state.json:1: " + kTooDeep) << e.substr(0, 200);
    }
    // On its own line: the error names where the 33rd level opens.
    EXPECT_EQ(error_of("{\"lights\":\n" + repeat("[", 40)), "state.json:2: " + kTooDeep);
    // 32 levels are a JSON document like any other: what is wrong with it is its content.
    const std::string at_limit = "{\"camera\": " + repeat("[", 31) + repeat("]", 31) + "}";
    EXPECT_EQ(error_of(at_limit).find(kTooDeep), std::string::npos) << error_of(at_limit);
    EXPECT_NE(error_of(at_limit).find("field camera: expected an object"), std::string::npos) << error_of(at_limit);
    EXPECT_NE(error_of("{\"camera\": " + repeat("[", 32) + repeat("]", 32) + "}").find(kTooDeep), std::string::npos);
}

TEST(StateJson, OversizedTextIsRefusedBeforeParsing) {
    std::string text = "{}";
    text.resize(kMaxStateFileBytes, ' ');  // trailing white space: still a state, exactly at the limit
    EXPECT_TRUE(scene_from_json(text, "big.json", Tutor::LightMaterial) == default_scene(Tutor::LightMaterial));
    text += ' ';
    EXPECT_EQ(error_of(text), "state.json: " + std::to_string(kMaxStateFileBytes + 1) +
                                  " bytes is too large for a state or session file; legal: at most " +
                                  std::to_string(kMaxStateFileBytes) + " bytes");
    // Balanced nested objects 50 000 deep are 300 000 bytes: refused for their size alone.
    const std::string objects = repeat("{\"a\":", 50000) + "0" + repeat("}", 50000);
    EXPECT_NE(error_of(objects).find("is too large for a state or session file"), std::string::npos);
}

TEST(StateJson, FilesOverTheLimitAreRefusedUnread) {
    const std::string dir = ::testing::TempDir();
    const std::string path = dir + "/gltutor-big-state.json";
    {
        std::ofstream out(path, std::ios::binary);
        out << "{}" << std::string(kMaxStateFileBytes, ' ');
    }
    try {
        load_scene_file(path, Tutor::LightMaterial);
        FAIL() << "accepted a file over the limit";
    } catch (const StateError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": " + std::to_string(kMaxStateFileBytes + 2) +
                                             " bytes is too large; legal: at most " +
                                             std::to_string(kMaxStateFileBytes) + " bytes");
    }
    // A file with no size that never ends is cut off at the limit, not read forever.
    try {
        load_scene_file("/dev/zero", Tutor::LightMaterial);
        FAIL() << "accepted /dev/zero";
    } catch (const StateError& e) {
        EXPECT_NE(std::string(e.what()).find("/dev/zero: more than " + std::to_string(kMaxStateFileBytes)),
                  std::string::npos)
            << e.what();
    }
    std::remove(path.c_str());
}

// Sessions go through the same loader, with the same limits.
TEST(StateJson, SessionsHaveTheSameLimits) {
    const std::string deep = "{\"gltutor_session\": 1, \"lightmaterial\": {\"state\": " + repeat("[", 50000);
    try {
        session_from_json(deep, "ses.json");
        FAIL() << "accepted a session nested 50 000 deep";
    } catch (const StateError& e) {
        EXPECT_EQ(std::string(e.what()), "ses.json:1: " + kTooDeep);
    }
    const std::string path = ::testing::TempDir() + "/gltutor-deep-session.json";
    std::ofstream(path, std::ios::binary) << deep;
    try {
        load_session_file(path);
        FAIL() << "accepted a session file nested 50 000 deep";
    } catch (const StateError& e) {
        EXPECT_EQ(std::string(e.what()), path + ":1: " + kTooDeep);
    }
    std::string big = session_to_json(Session{});
    big.resize(kMaxStateFileBytes + 1, '\n');
    EXPECT_THROW(session_from_json(big, "big-session.json"), StateError);
    std::remove(path.c_str());
}

TEST(Params, TableCoversTheRangesGlDefines) {
    EXPECT_EQ(find_param("material.front.shininess")->range_text(), "[0, 128]");
    EXPECT_EQ(find_param("lights[3].spot_exponent")->range_text(), "[0, 128]");
    EXPECT_EQ(find_param("lights[7].spot_cutoff")->range_text(), "[0, 90] or exactly 180");
    EXPECT_EQ(find_param("lights[0].quadratic_attenuation")->range_text(), ">= 0");
    const ParamDesc& cut = *find_param("lights[0].spot_cutoff");
    EXPECT_EQ(cut.clamp(95), 180);
    EXPECT_EQ(cut.clamp(-3), 0);
    EXPECT_EQ(cut.clamp(45), 45);
    EXPECT_FALSE(cut.in_range(120));
    EXPECT_TRUE(cut.in_range(180));
}

TEST(Params, PresetsHaveThePublishedValues) {
    EXPECT_EQ(material_presets().size(), 19u);
    const Material p = *find_preset("Pewter");
    EXPECT_FLOAT_EQ(p.ambient[0], 0.105882f);
    EXPECT_FLOAT_EQ(p.diffuse[2], 0.541176f);
    EXPECT_FLOAT_EQ(p.specular[2], 0.521569f);
    EXPECT_FLOAT_EQ(p.shininess, 9.84615f);
    for (const auto& m : material_presets()) {
        Scene s;
        s.front = m.material;
        EXPECT_EQ(clamp_scene(s), 0) << m.name << " is outside GL's ranges";
    }
}

TEST(Params, DefaultsAreTheClassicTutors) {
    const Scene lm = default_scene(Tutor::LightMaterial);
    EXPECT_EQ(lm.lights[0].position, (Vec4{-2, 2, 2, 1}));
    EXPECT_EQ(lm.lights[0].spot_direction, (Vec3{1, -1, -1}));
    EXPECT_EQ(lm.lights[0].spot_exponent, 30);
    EXPECT_EQ(lm.lights[0].spot_cutoff, 180);
    EXPECT_EQ(lm.light_model.ambient, (Vec4{0.2f, 0.2f, 0.2f, 1}));
    EXPECT_EQ(lm.camera.eye, (Vec3{0, 0, 3}));
    EXPECT_EQ(lm.camera.fovy, 60);
    EXPECT_EQ(lm.camera.znear, 0.5f);
    EXPECT_EQ(lm.camera.zfar, 8);
    EXPECT_EQ(lm.model.name, "torus");
    EXPECT_EQ(lm.model.tessellation, 28);
    const Scene lp = default_scene(Tutor::LightPosition);
    EXPECT_EQ(lp.lights[0].position, (Vec4{1.5f, 1, 1, 0}));
    EXPECT_EQ(lp.camera.eye, (Vec3{0, 0, 2}));
    EXPECT_EQ(lp.model.name, "teapot");
    for (int i = 1; i < kMaxLights; ++i) EXPECT_FALSE(lm.lights[i].enabled);
}
