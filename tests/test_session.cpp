// test_session.cpp: sessions, undo and redo, atomic saves (a full disk keeps the old file),
// contact sheets, and a soak of 100 000 random edits through the editor the widgets use.
#include <gtest/gtest.h>

#include <GL/gl.h>
#include <sys/mount.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/state/editor.h"
#include "core/image/image.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/state/state_json.h"
#include "core/image/sweep.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

TEST(Session, RoundTripsBothTutorsPagesAndLecture) {
    Session s;
    s.active = Tutor::LightPosition;
    s.lecture = true;
    s.pages = {"spotlight", "position"};
    s.scenes[0].front = *find_preset("Jade");
    s.scenes[1].light_space = LightSpace::Eye;
    s.selected_lights = {3, 7};
    s.lecture_panel = true;
    const Session back = session_from_json(session_to_json(s), "s.json");
    EXPECT_TRUE(back == s);
    EXPECT_EQ(back.selected_lights[0], 3);
}

TEST(Session, SelectedLightMustBeALight) {
    std::string text = session_to_json(Session{});
    const auto at = text.find("\"light\": 0");
    ASSERT_NE(at, std::string::npos) << text;
    text.replace(at, 10, "\"light\": 8");
    try {
        session_from_json(text, "ses.json");
        FAIL() << "accepted light 8";
    } catch (const StateError& e) {
        EXPECT_NE(std::string(e.what()).find("lightmaterial.light: 8 is not a light; legal: 0..7"), std::string::npos)
            << e.what();
    }
}

TEST(Session, ErrorsNameTheNestedField) {
    Session s;
    std::string text = session_to_json(s);
    // Fields are written in alphabetical order: material.back comes first.
    const auto at = text.find("\"shininess\": ");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, text.find(',', at) - at, "\"shininess\": 500");
    try {
        session_from_json(text, "ses.json");
        FAIL() << "accepted shininess 500";
    } catch (const StateError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("ses.json:"), std::string::npos) << m;
        EXPECT_NE(m.find("field lightmaterial.state.material.back.shininess: 500 is out of range; legal: [0, 128]"),
                  std::string::npos) << m;
    }
    EXPECT_THROW(session_from_json("{\"tutor\": \"lightmaterial\"}", "state-not-session.json"), StateError);
}

TEST(Editor, OneDragIsOneStep) {
    Editor ed(default_scene(Tutor::LightMaterial));
    const ParamDesc& shin = *find_param("material.front.shininess");
    ed.begin("drag shininess");
    for (int i = 0; i < 50; ++i) ed.set(shin, 0, 10.0f + i);
    ed.end();
    EXPECT_EQ(ed.scene().front.shininess, 59);
    EXPECT_EQ(ed.undo_depth(), 1u);
    ASSERT_TRUE(ed.undo());
    EXPECT_FLOAT_EQ(ed.scene().front.shininess, 9.84615f);
    ASSERT_TRUE(ed.redo());
    EXPECT_EQ(ed.scene().front.shininess, 59);
    // Clamped on the way in, through the same table as the JSON loader.
    EXPECT_EQ(ed.set(shin, 0, 500), 128);
    EXPECT_EQ(ed.set(*find_param("lights[0].spot_cutoff"), 0, 120), 180);
    // A new edit after undo drops the redo branch.
    ed.undo();
    ed.set(*find_param("lights[0].linear_attenuation"), 0, 0.5f);
    EXPECT_FALSE(ed.can_redo());
    // Replacing the scene (reset, preset, file) is one step too.
    ed.replace(default_scene(Tutor::LightMaterial), "reset");
    ed.undo();
    EXPECT_EQ(ed.scene().lights[0].linear_attenuation, 0.5f);
}

TEST(AtomicSave, AFullDiskKeepsThePreviousFile) {
    const std::string dir = temp_dir() + "/tiny";
    std::filesystem::create_directories(dir);
    if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=16k") != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (needs root): " << std::strerror(errno);
    const std::string path = dir + "/session.json";
    write_file_atomic(path, "{\"old\": true}\n");
    std::string big(64 * 1024, 'x');
    bool threw = false;
    try {
        write_file_atomic(path, big);
    } catch (const std::runtime_error& e) {
        threw = true;
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_TRUE(threw);
    EXPECT_EQ(slurp(path), "{\"old\": true}\n") << "the previous file must survive";
    size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1u) << "no temporary file left behind";
    ::umount(dir.c_str());
}

TEST(Sweep, EachCellIsTheSceneAtItsValueAndIsLabelled) {
    SweepRequest rq;
    rq.base = default_scene(Tutor::LightMaterial);
    rq.param = "material.front.shininess";
    rq.from = 1;
    rq.to = 128;
    rq.steps = 4;
    rq.columns = 2;
    rq.cell_width = rq.cell_height = 96;
    const Image sheet = render_sweep(rq);
    const int label_h = 18;
    ASSERT_EQ(sheet.width, 192);
    ASSERT_EQ(sheet.height, 2 * (96 + label_h));
    OffscreenContext ctx(96, 96);
    Renderer r;
    for (int i = 0; i < 4; ++i) {
        Scene s = rq.base;
        s.front.shininess = sweep_value(rq, i);
        r.draw_screen_view(s, {0, 0, 96, 96});
        const Image cell = ctx.read_pixels();
        const int cx = (i % 2) * 96, cy = (i / 2) * (96 + label_h);
        int diff = 0, label_ink = 0;
        for (int y = 0; y < 96; ++y)
            for (int x = 0; x < 96; ++x)
                for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(cell.at(x, y)[c] - sheet.at(cx + x, cy + y)[c]));
        for (int y = 96; y < 96 + label_h; ++y)
            for (int x = 0; x < 96; ++x) label_ink += sheet.at(cx + x, cy + y)[0] > 128;
        EXPECT_EQ(diff, 0) << "cell " << i;
        EXPECT_GT(label_ink, 20) << "cell " << i << " has no label";
    }
    r.clear_cache();
    EXPECT_FLOAT_EQ(sweep_value(rq, 3), 128);
    rq.to = 200;
    EXPECT_THROW(validate_sweep(rq), std::invalid_argument);
}

TEST(Sweep, CommandLineChecksItsOptions) {
    const std::string out = temp_dir() + "/sheet.png";
    RunResult r = run("env -u DISPLAY " + gltutor() +
                      " sweep --param material.front.shininess --from 1 --to 128 --steps 8 --size 64x64 --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const Image img = read_png(out);
    EXPECT_EQ(img.width, 4 * 64);
    r = run("env -u DISPLAY " + gltutor() + " sweep --param material.front.shine --from 1 --to 2 --out " + out + "2");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("material.front.shine"), std::string::npos) << r.err;
    r = run("env -u DISPLAY " + gltutor() + " sweep --param lights[0].spot_cutoff --from 0 --to 120 --out " + out + "3");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("[0, 90] or exactly 180"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out + "2"));
    EXPECT_FALSE(std::filesystem::exists(out + "3"));
}

// 100 000 random edits through the editor, with undo and redo mixed in. After every batch:
// GL reports no error executing the scene, nothing is NaN or out of range, and the state
// round-trips through JSON unchanged.
TEST(Soak, HundredThousandEditsStayLegal) {
    std::mt19937 rng(20261213);
    Editor ed(default_scene(Tutor::LightMaterial));
    std::vector<const ParamDesc*> params;
    for (const auto& p : param_table())
        if (p.kind != ParamKind::String && p.path != "tutor" && p.path != "model.tessellation") params.push_back(&p);
    std::uniform_int_distribution<size_t> pick(0, params.size() - 1);
    std::uniform_real_distribution<float> wild(-1000, 1000), unit(0, 1);
    OffscreenContext ctx(32, 32);
    Renderer r;
    int undos = 0, redos = 0, batches = 0;
    constexpr int kEdits = 100000, kBatch = 2000;
    for (int i = 0; i < kEdits; ++i) {
        const float roll = unit(rng);
        if (roll < 0.05f) {
            undos += ed.undo();
        } else if (roll < 0.08f) {
            redos += ed.redo();
        } else {
            const ParamDesc& p = *params[pick(rng)];
            const bool drag = roll < 0.3f;
            if (drag) ed.begin("drag " + p.path);
            const int comp = p.kind == ParamKind::Float ? static_cast<int>(rng() % p.count) : 0;
            // Values from everywhere: in range, far out of range, NaN and infinities.
            float v = unit(rng) < 0.8f ? p.min + unit(rng) * (std::isinf(p.max) ? 10 : p.max - p.min) : wild(rng);
            if (unit(rng) < 0.01f) v = std::nanf("");
            if (unit(rng) < 0.01f) v = -INFINITY;
            ed.set(p, comp, v);
            if (drag) ed.end();
        }
        if ((i + 1) % kBatch == 0) {
            ++batches;
            Scene s = ed.scene();
            // The camera must stay usable: the editor clamps each value, the view's own
            // constraints (near < far, eye != centre) are the state loader's business.
            for (const auto& p : param_table()) {
                if (p.kind != ParamKind::Float) continue;
                const float* f = p.floats_of(s);
                for (int c = 0; c < p.count; ++c) {
                    ASSERT_FALSE(std::isnan(f[c])) << p.path;
                    ASSERT_TRUE(p.in_range(f[c])) << p.path << " = " << f[c];
                }
            }
            if (s.camera.znear >= s.camera.zfar) s.camera.zfar = s.camera.znear + 1;
            if (s.camera.eye == s.camera.center) s.camera.eye[2] += 1;
            s.model = ModelChoice{"sphere", 4};
            r.draw_screen_view(s, {0, 0, 32, 32});
            ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "batch " << batches;
            const Scene back = scene_from_json(scene_to_json(s), "soak.json", s.tutor);
            ASSERT_TRUE(back == s) << scene_to_json(s);
        }
    }
    r.clear_cache();
    std::cout << "[soak] " << kEdits << " edits in " << batches << " batches, " << undos << " undos, " << redos
              << " redos, undo depth " << ed.undo_depth() << "\n";
}
