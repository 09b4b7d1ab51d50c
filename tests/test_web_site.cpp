// test_web_site.cpp: the web page on a course site (app/web/lesson_site.h), driven by
// tests/web/site_test.mjs in Debian's headless Chromium: a lesson from the site's lessons/
// folder opened by ?lesson=, its progress kept across a reload and reset, Copy link opened in a
// fresh browser (the same state on the same step, the same pixels), and what must be refused:
// another site's lesson, a path above the page's folder (percent-encoded too), a broken lesson,
// a hostile link (not base64url, a zip bomb, broken JSON, a value out of range), with the
// lesson and state parsers' own messages, the page unchanged. A full browser storage and a
// closed clipboard get a message.
//
// Skipped, with the reason, where the page is not built or Chromium or puppeteer-core is not
// installed (tests/web_page.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/lessons/lesson.h"
#include "core/state/state_json.h"
#include "test_helpers.h"
#include "web_page.h"

using namespace gt;
using namespace gt::test;
using nlohmann::json;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The course site: the page's four files, and lessons/ as a course adds them.
void make_site(const std::string& site) {
    namespace fs = std::filesystem;
    fs::create_directories(site + "/lessons");
    for (const char* f : {"gltutor.html", "gltutor.js", "gltutor.wasm", "gltutor.data"})
        fs::copy_file(web_dir() + "/" + f, site + "/" + f, fs::copy_options::overwrite_existing);
    // week3: four of the lecture's steps; its step 3 is the material's colour (one free row).
    json l = json::parse(*builtin_lesson_text("lecture11"));
    l["title"] = "Week 3: light and material";
    json steps = json::array();
    for (int i : {0, 1, 3, 9}) steps.push_back(l["steps"][static_cast<size_t>(i)]);
    l["steps"] = steps;
    write_text(site + "/lessons/week3.json", l.dump(2));
    // A lesson whose line 6 is out of range: the parser's message names the file and line.
    write_text(site + "/lessons/broken.json",
               "{\n  \"gltutor_lesson\": 1,\n  \"title\": \"Broken\",\n  \"steps\": [\n    {\"title\": \"One\", \"text\": \"t\",\n"
               "     \"state\": {\"material\": {\"front\": {\"shininess\": 500}}}}\n  ]\n}\n");
    // The built-in, as scripts/package.sh writes it into the web tarball.
    const RunResult r = run(gltutor() + " lesson show lecture11 --format source > " + site + "/lessons/lecture11.json");
    ASSERT_EQ(r.status, 0) << r.err;
    // A lesson above the site, which no address may reach.
    write_text(site + "/../outside.json", l.dump());
}

}  // namespace

TEST(WebSite, OpensItsLessonsKeepsProgressCopiesLinksAndRefusesWhatIsNotItsOwn) {
    const std::string why = missing();
    if (!why.empty()) GTEST_SKIP() << why;
    const std::string work = temp_dir() + "/web_site";
    std::filesystem::remove_all(work);
    const std::string site = work + "/site";
    make_site(site);
    const RunResult r = run("cd " + std::string(GLTUTOR_SOURCE_DIR) + "/tests/web && timeout 600 node site_test.mjs " +
                            site + " " + work);
    ASSERT_EQ(r.status, 0) << r.out << r.err << slurp(work + "/site_console.txt");
    const json res = json::parse(slurp(work + "/site.json"));

    // The site's lesson, opened from the address: its title, step 1, and a note saying so.
    const json& opened = res["opened"];
    EXPECT_EQ(opened["title"], "Week 3: light and material");
    EXPECT_EQ(opened["step"], 1);
    EXPECT_EQ(opened["steps"], 4);
    EXPECT_FALSE(opened["status_is_error"].get<bool>());
    EXPECT_TRUE(has(opened["status"], "Opened lessons/week3.json: Week 3: light and material, step 1 of 4")) << opened;

    // Step 3 and a changed number, back after a reload; Reset progress starts over.
    const json& changed = res["changed"];
    EXPECT_EQ(changed["step"], 3);
    EXPECT_NE(changed["diffuse_before"], changed["diffuse_after"]);
    const json& reloaded = res["reloaded"];
    EXPECT_EQ(reloaded["step"], 3) << reloaded;
    EXPECT_EQ(reloaded["diffuse"], changed["diffuse_after"]);
    EXPECT_TRUE(reloaded["same_state"].get<bool>());
    EXPECT_TRUE(has(reloaded["status"], "where you left off")) << reloaded;
    EXPECT_EQ(res["reset"]["step"], 1) << res["reset"];
    EXPECT_TRUE(res["reset"]["passed"].empty());
    EXPECT_EQ(res["reset"]["kept_step"], 1);
    EXPECT_EQ(res["reset"]["kept_states"], json::array({1})) << res["reset"];

    // Copy link: on the clipboard, and a fresh browser opens the same state on the same step.
    const json& copied = res["copied"];
    const std::string url = copied["url"];
    EXPECT_EQ(copied["clipboard"], url);
    EXPECT_TRUE(has(url, "/gltutor.html?lesson=lessons/week3.json#s=")) << url;
    EXPECT_TRUE(has(url, "&step=3")) << url;
    EXPECT_TRUE(has(copied["status"], "Copied a link to this state")) << copied;
    const json& link = res["link_opened"];
    EXPECT_EQ(link["step"], 3);
    EXPECT_EQ(link["source"], "lessons/week3.json");
    EXPECT_TRUE(link["same_state"].get<bool>()) << link;
    EXPECT_FALSE(link["status_is_error"].get<bool>()) << link;
    EXPECT_TRUE(has(link["status"], "the link's state")) << link;
    EXPECT_FALSE(has(link["address_after"], "#")) << link;  // a reload opens the kept progress, not the link
    const Image from = read_png(work + "/link_from.png"), to = read_png(work + "/link_to.png");
    ASSERT_EQ(from.width, to.width);
    ASSERT_EQ(from.height, to.height);
    long differ = 0;
    for (int y = 0; y < from.height; ++y)
        for (int x = 0; x < from.width; ++x)
            for (int c = 0; c < 3; ++c) differ += from.at(x, y)[c] != to.at(x, y)[c];
    EXPECT_EQ(differ, 0) << "the link's page draws another picture";

    // Refused, each with one message naming what and why, and the page as it was.
    const json& refused = res["refused"];
    const std::map<std::string, std::vector<std::string>> expected = {
        {"another_site", {"Lesson not opened: ?lesson=http://127.0.0.1:", "another site's address",
                          "Link not opened: the link: its state is not base64url"}},
        {"other_host", {"?lesson=//evil.example/x: another site's address", "Link not opened: the link:1:"}},
        {"above", {"?lesson=lessons/../../outside.json: goes above the page's folder",
                   "its state inflates to more than 262144 bytes"}},
        {"broken", {"Lesson not opened: lessons/broken.json:6: field steps[0].state.material.front.shininess: 500 is "
                    "out of range; legal: [0, 128]",
                    "Link not opened: the link:1: field material.front.shininess: 500 is out of range; legal: [0, 128]"}},
    };
    const Scene defaults = default_scene(Tutor::LightMaterial);
    for (const auto& [name, parts] : expected) {
        const json& c = refused[name];
        EXPECT_TRUE(c["status_is_error"].get<bool>()) << name << ": " << c;
        EXPECT_TRUE(c["lesson"].is_null()) << name << ": " << c;
        EXPECT_TRUE(scene_from_json(c["state"].dump(), name, Tutor::LightMaterial) == defaults) << name << ": " << c;
        for (const std::string& p : parts) EXPECT_TRUE(has(c["status"], p)) << name << ": no \"" << p << "\" in " << c["status"];
        EXPECT_FALSE(has(c["address_after"], "#s=")) << name;  // the refused link is gone from the address
    }
    EXPECT_TRUE(refused["site_asked"].empty()) << refused["site_asked"];
    EXPECT_TRUE(refused["other_origin_asked"].empty()) << refused["other_origin_asked"];

    // A full storage: said once, and the lesson goes on.
    const json& full = res["full_storage"];
    EXPECT_TRUE(full["status_is_error"].get<bool>());
    EXPECT_TRUE(has(full["status"], "did not keep the lesson's progress (QuotaExceededError")) << full;
    EXPECT_EQ(full["step"], 1);
    EXPECT_EQ(full["next_step"], 2);
    // No clipboard: the link is shown, selected, and the status line says where.
    const json& nc = res["no_clipboard"];
    ASSERT_TRUE(nc["shown"].is_object()) << nc;
    EXPECT_EQ(nc["shown"]["value"], nc["link"]);
    EXPECT_EQ(nc["shown"]["selected"], nc["link"].get<std::string>().size());
    EXPECT_TRUE(has(nc["status"], "is shown above, selected")) << nc;
}
