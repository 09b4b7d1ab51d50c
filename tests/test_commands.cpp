// test_commands.cpp: the command list. What lower() emits, that print() shows exactly that
// list, and that executing it puts exactly those values into a real GL (OSMesa).
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <map>
#include <regex>
#include <sstream>

#include "core/render/execute.h"
#include "core/code/gl_calls.h"
#include "core/render/offscreen.h"
#include "core/state/params.h"
#include "core/code/printer.h"

using namespace gt;

TEST(Commands, LightMaterialDefaultPrintsTheClassicCode) {
    const std::string code = print_code(lower(default_scene(Tutor::LightMaterial))).text;
    EXPECT_NE(code.find("GLfloat light_pos[] = { -2.00 , 2.00 , 2.00 , 1.00 };"), std::string::npos)
        << code;
    EXPECT_NE(code.find("glLightfv(GL_LIGHT0, GL_POSITION, light_pos);"), std::string::npos);
    EXPECT_NE(code.find("glMaterialfv(GL_FRONT, GL_DIFFUSE, material_Kd);"), std::string::npos);
    EXPECT_NE(code.find("GLfloat material_Se   = 9.85;"), std::string::npos) << code;
    EXPECT_NE(code.find("glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);"), std::string::npos);
    EXPECT_NE(code.find("glEnable(GL_LIGHTING);"), std::string::npos);
    EXPECT_NE(code.find("glEnable(GL_LIGHT0);"), std::string::npos);
    EXPECT_EQ(code.find("GL_LIGHT1"), std::string::npos) << "disabled lights are not shown";
    // The light position comes after the viewing transform: the light stays put in the world.
    EXPECT_LT(code.find("gluLookAt("), code.find("glLightfv(GL_LIGHT0, GL_POSITION"));
}

TEST(Commands, LightSpaceEyePutsThePositionBeforeLookAt) {
    Scene s = default_scene(Tutor::LightPosition);
    s.light_space = LightSpace::Eye;
    const std::string code = print_code(lower(s)).text;
    EXPECT_GT(code.find("gluLookAt("), code.find("glLightfv(GL_LIGHT0, GL_POSITION"));
}

TEST(Commands, EveryPrintedNumberIsTheCallsValueAndNamesItsParameter) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.lights[2].enabled = true;
    s.lights[2].spot_cutoff = 30;
    s.light_model.two_side = true;
    const auto calls = lower(s);
    for (bool exact : {false, true}) {
        PrintOptions po;
        po.round_trip = exact;
        const CodeText ct = print_code(calls, po);
        ASSERT_FALSE(ct.spans.empty());
        for (const NumberSpan& sp : ct.spans) {
            const std::string text = ct.text.substr(sp.begin, sp.end - sp.begin);
            if (sp.is_bool || sp.param_path.empty()) continue;
            const ParamDesc* p = find_param(sp.param_path);
            ASSERT_NE(p, nullptr) << sp.param_path;
            const float value = p->floats_of(s)[sp.component];
            const float printed = std::strtof(text.c_str(), nullptr);
            if (exact)
                EXPECT_EQ(printed, value) << sp.param_path << " " << text;
            else
                EXPECT_NEAR(printed, value, 0.005f) << sp.param_path << " " << text;
        }
    }
}

TEST(Commands, RoundTripLiteralsReadBackExactly) {
    for (float v : {0.427451f, 9.84615f, 1.0f / 3.0f, -2.0f, 1e-7f, 123456.789f, 0.0f}) {
        const std::string s = format_float(v, true);
        EXPECT_EQ(s.back(), 'f');
        EXPECT_EQ(std::strtof(s.c_str(), nullptr), v) << s;
    }
    EXPECT_EQ(format_float(-0.001f, false), "0.00");
}

// Executing the list leaves GL holding exactly the scene's values (eye-space positions).
TEST(Commands, ExecuteSetsTheGlState) {
    OffscreenContext ctx(64, 64);
    Scene s = default_scene(Tutor::LightMaterial);
    s.lights[0].spot_cutoff = 25;
    s.lights[0].quadratic_attenuation = 0.5f;
    s.front = *find_preset("Ruby");
    s.light_model.local_viewer = true;
    execute(lower(s));
    float v[4];
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, v);
    EXPECT_EQ(v[0], 25);
    glGetLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, v);
    EXPECT_EQ(v[0], 0.5f);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    EXPECT_EQ(v[0], s.front.diffuse[0]);
    EXPECT_EQ(v[3], s.front.diffuse[3]);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    EXPECT_FLOAT_EQ(v[0], s.front.shininess);
    GLint lv = 0;
    glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, &lv);
    EXPECT_EQ(lv, GL_TRUE);
    // GL stores the position in eye space: the eye is at (0,0,3), so (-2,2,2,1) becomes (-2,2,-1,1).
    glGetLightfv(GL_LIGHT0, GL_POSITION, v);
    EXPECT_NEAR(v[0], -2, 1e-5);
    EXPECT_NEAR(v[1], 2, 1e-5);
    EXPECT_NEAR(v[2], -1, 1e-5);
    EXPECT_NEAR(v[3], 1, 1e-6);
    EXPECT_TRUE(glIsEnabled(GL_LIGHTING));
    EXPECT_TRUE(glIsEnabled(GL_LIGHT0));
    EXPECT_FALSE(glIsEnabled(GL_LIGHT1));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Parse the printed declarations back: the shown code holds every lighting value in effect.
TEST(Commands, PrintedDeclarationsParseBackToTheScene) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.front = *find_preset("Polished Gold");
    PrintOptions po;
    po.round_trip = true;
    const std::string code = print_code(lower(s), po).text;
    const std::regex decl(R"(GLfloat (\w+)(\[\])?\s*=\s*\{?([^;}]*)\}?;)");
    std::map<std::string, std::vector<float>> vars;
    for (auto it = std::sregex_iterator(code.begin(), code.end(), decl); it != std::sregex_iterator(); ++it) {
        std::vector<float> vals;
        std::string body = (*it)[3];
        std::stringstream ss(body);
        std::string tok;
        while (std::getline(ss, tok, ',')) vals.push_back(std::strtof(tok.c_str(), nullptr));
        vars[(*it)[1]] = vals;
    }
    EXPECT_EQ(vars["material_Kd"], (std::vector<float>(s.front.diffuse.begin(), s.front.diffuse.end())));
    EXPECT_EQ(vars["material_Se"], std::vector<float>{s.front.shininess});
    EXPECT_EQ(vars["light_pos"], (std::vector<float>{-2, 2, 2, 1}));
    EXPECT_EQ(vars["spot_cutoff"], std::vector<float>{180});
}
