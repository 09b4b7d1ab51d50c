// test_cli_output.cpp: what the command line writes is checked to the last byte. Standard
// output on a full device (/dev/full) is an error, exit 2, one line; so is --out on one, which
// is written in place (a device is never replaced by a renamed file). And the state it prints
// is for people: shortest decimals that read back exactly, no exponent for the defaults.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <regex>

#include "core/state/state_json.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

// A full device to name with --out. As root, a node of our own (mknod c 1 7, what /dev/full
// is): if writing in place ever broke, a rename would replace our node, not the system's
// /dev/full. Others cannot replace /dev/full and use it.
std::string full_device() {
    static const std::string path = [] {
        if (::geteuid() == 0) {
            const std::string p = temp_dir() + "/full";
            ::unlink(p.c_str());
            if (::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, 7)) == 0) return p;
        }
        return std::string("/dev/full");
    }();
    return path;
}

struct Outcome {
    int status = -1;
    std::string err;
};

// Runs a shell command line whose standard output the command itself redirects.
Outcome run_to(const std::string& cmd) {
    static int n = 0;
    const std::string err_path = temp_dir() + "/full" + std::to_string(n++) + ".err";
    const int rc = std::system((cmd + " 2>" + err_path).c_str());
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(err_path)};
}

void expect_one_error(const Outcome& o, const std::string& message, const std::string& what) {
    EXPECT_EQ(o.status, 2) << what << ": " << o.err;
    EXPECT_EQ(o.err, "gltutor: error: " + message + "\n") << what;
}

const std::string kStdoutFull = "standard output: No space left on device";

}  // namespace

TEST(CliOutput, StandardOutputOnAFullDeviceIsAnError) {
    const std::string g = "env -u DISPLAY " + gltutor();
    expect_one_error(run_to(g + " export > /dev/full"), kStdoutFull, "export");
    expect_one_error(run_to(g + " export --format glut > /dev/full"), kStdoutFull, "export --format glut");
    expect_one_error(run_to(g + " state > /dev/full"), kStdoutFull, "state");
    expect_one_error(run_to(g + " models > /dev/full"), kStdoutFull, "models");
    expect_one_error(run_to(g + " --version > /dev/full"), kStdoutFull, "--version");
    expect_one_error(run_to(g + " render --size 32x32 --out - > /dev/full"), kStdoutFull, "render --out -");
    expect_one_error(run_to(g + " inspect --size 32x32 --at 16,16 > /dev/full"), kStdoutFull, "inspect");
    const Outcome help = run_to(g + " --help > /dev/full");
    EXPECT_EQ(help.status, 2) << help.err;
    EXPECT_NE(help.err.find(kStdoutFull), std::string::npos) << help.err;
    // What works still exits 0 and prints everything.
    const RunResult ok = run(g + " state");
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_EQ(ok.err, "");
    EXPECT_TRUE(scene_from_json(ok.out, "out", Tutor::LightMaterial) == default_scene(Tutor::LightMaterial));
}

TEST(CliOutput, OutOnAFullDeviceIsAnErrorAndTheDeviceStays) {
    const std::string g = "env -u DISPLAY " + gltutor();
    const std::string dev = full_device();
    const std::string full = dev + ": cannot write: No space left on device";
    expect_one_error(run_to(g + " render --size 32x32 --out " + dev), full, "render --out");
    expect_one_error(run_to(g + " export --out " + dev), full, "export --out");
    expect_one_error(run_to(g + " sweep --param camera.fovy --from 30 --to 60 --steps 2 --size 32x32 --out " + dev),
                     full, "sweep --out");
    struct stat st {};
    ASSERT_EQ(::stat(dev.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << dev << " is still the device, not a file renamed over it";
    // --out /dev/stdout with standard output on the full device: its name, its error.
    expect_one_error(run_to(g + " render --size 32x32 --out /dev/stdout > /dev/full"),
                     "/dev/stdout: cannot write: No space left on device", "render --out /dev/stdout");
    // Through a pipe, /dev/stdout is written in place and every byte arrives.
    const RunResult piped = run(g + " export --out /dev/stdout | cat");
    EXPECT_EQ(piped.status, 0) << piped.err;
    EXPECT_EQ(piped.out, run(g + " export").out);
}

TEST(CliOutput, OutThroughALinkReplacesTheFileAndKeepsTheLink) {
    const std::string dir = temp_dir() + "/link";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    write_text(dir + "/real.c", "old\n");
    std::filesystem::create_symlink("real.c", dir + "/link.c");
    const RunResult r = run(gltutor() + " export --out " + dir + "/link.c");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::filesystem::is_symlink(dir + "/link.c"));
    EXPECT_EQ(slurp(dir + "/real.c"), run(gltutor() + " export").out);
    for (const auto& e : std::filesystem::directory_iterator(dir))
        EXPECT_TRUE(e.path().filename() == "real.c" || e.path().filename() == "link.c") << e.path();
}

TEST(StateNumbers, TheDefaultsHaveNoExponent) {
    for (const char* tutor : {"lightmaterial", "lightposition"}) {
        const RunResult r = run(gltutor() + " state --tutor " + tutor);
        ASSERT_EQ(r.status, 0) << r.err;
        std::smatch m;
        EXPECT_FALSE(std::regex_search(r.out, m, std::regex("[0-9][eE][-+]?[0-9]"))) << "a number with an exponent: " << m.str(0);
        EXPECT_TRUE(std::regex_search(r.out, m, std::regex("\"fovy\": 60,")));
        EXPECT_TRUE(std::regex_search(r.out, m, std::regex("\"spot_cutoff\": 180,")));
    }
}

TEST(StateNumbers, ShortestDecimalsThatReadBackExactly) {
    Scene s = default_scene(Tutor::LightMaterial);
    const auto far_text = [&](float v) {
        s.camera.zfar = v;
        const std::string j = scene_to_json(s);
        const size_t at = j.find("\"far\": ") + 7;
        return j.substr(at, j.find_first_of(",\n", at) - at);
    };
    EXPECT_EQ(far_text(60), "60");
    EXPECT_EQ(far_text(180), "180");
    EXPECT_EQ(far_text(30), "30");
    EXPECT_EQ(far_text(0.1f), "0.1");
    EXPECT_EQ(far_text(100000), "100000");
    EXPECT_EQ(far_text(0.0001f), "0.0001");
    EXPECT_EQ(far_text(9.846154f), "9.846154");
    EXPECT_EQ(far_text(1e-7f), "1e-07") << "far from 1, an exponent is the readable form";
    EXPECT_EQ(far_text(3e20f), "3e+20");
    // Random floats of every magnitude: each printed number reads back to the same float,
    // whether read as a float or as a double narrowed to float, and no shorter one would.
    std::mt19937 rng(25);
    std::uniform_real_distribution<float> mantissa(1, 10);
    std::uniform_int_distribution<int> exponent(-8, 20);
    for (int i = 0; i < 3000; ++i) {
        const float v = mantissa(rng) * std::pow(10.0f, static_cast<float>(exponent(rng)));
        if (!std::isfinite(v) || v <= s.camera.znear) continue;
        const std::string t = far_text(v);
        ASSERT_EQ(std::strtof(t.c_str(), nullptr), v) << t;
        ASSERT_EQ(static_cast<float>(std::strtod(t.c_str(), nullptr)), v) << t;
        if (v <= 1000) {  // camera.far's legal range: the whole state reads back too
            const Scene back = scene_from_json(scene_to_json(s), "x.json", Tutor::LightMaterial);
            ASSERT_TRUE(back == s) << t;
        }
        // Significant digits: the mantissa without its point and its leading and trailing zeros.
        std::string digits;
        for (char c : t.substr(0, t.find('e')))
            if (c >= '0' && c <= '9') digits += c;
        digits.erase(0, digits.find_first_not_of('0'));
        digits.erase(digits.find_last_not_of('0') + 1);
        if (digits.size() > 1) {
            char shorter[64];
            std::snprintf(shorter, sizeof shorter, "%.*e", static_cast<int>(digits.size()) - 2, static_cast<double>(v));
            EXPECT_NE(std::strtof(shorter, nullptr), v) << t << " has a shorter form " << shorter;
        }
    }
}
