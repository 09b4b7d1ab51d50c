// test_readme_picture.cpp: the README's picture (docs/gltutor.png) is what the window draws
// today, as it opens with a fresh session at 1280x800, so the first thing a newcomer sees never
// goes stale. After a change to what the window draws, scripts/readme_picture.sh makes it again.
#include <gtest/gtest.h>

#include <cstdlib>

#include "running_tutor.h"

using namespace gt;
using namespace gt::test;

TEST(Window, TheReadmePictureIsWhatTheWindowDrawsToday) {
    REQUIRE_X();
    const std::string committed = std::string(GLTUTOR_SOURCE_DIR) + "/docs/gltutor.png";
    ASSERT_TRUE(std::filesystem::exists(committed));
    const std::string png = temp_dir() + "/readme-picture.png";
    const std::string config = temp_dir() + "/readme-picture-config";
    std::filesystem::remove(png);
    const RunResult r = run("env DISPLAY=" + xserver.display() + " XDG_CONFIG_HOME=" + config + " " + gltutor() +
                            " --fresh --window-size 1280x800 --screenshot " + png + " --frames 3");
    ASSERT_EQ(r.status, 0) << r.err;
    const Image now = read_png(png), readme = read_png(committed);
    ASSERT_EQ(now.width, readme.width);
    ASSERT_EQ(now.height, readme.height);
    // The same program on the same kind of machine draws the same pixels; a little room for a
    // font rasteriser's rounding, none for a changed layout, colour or text.
    long long sum = 0;
    int differing = 0;
    for (size_t i = 0; i < now.rgba.size(); i += 4) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(now.rgba[i + c]) - int(readme.rgba[i + c])));
        sum += worst;
        differing += worst > 16;
    }
    const double pixels = static_cast<double>(now.width) * now.height;
    EXPECT_LE(static_cast<double>(sum) / pixels, 0.5) << "run scripts/readme_picture.sh";
    EXPECT_LE(differing, static_cast<int>(pixels / 1000)) << "run scripts/readme_picture.sh";
}
