// test_site_paths.cpp: what the web page's ?lesson= may name on its course site
// (app/web/site_paths.h): files under the page's folder, and nothing of another site's or
// above the folder, however spelt. The page's own test (test_web_site.cpp) fetches them.
#include <gtest/gtest.h>

#include "app/web/site_paths.h"

using namespace gt::web;

TEST(SitePaths, ANameIsALessonsJsonFileAndABuiltinsNameFallsBackToIt) {
    EXPECT_EQ(site_lesson_path("week3").path, "lessons/week3.json");
    EXPECT_EQ(site_lesson_path("week3").builtin, "");
    EXPECT_EQ(site_lesson_path("lecture11").path, "lessons/lecture11.json");
    EXPECT_EQ(site_lesson_path("lecture11").builtin, "lecture11");
    EXPECT_EQ(site_lesson_path("lessons/week3.json").path, "lessons/week3.json");
    EXPECT_EQ(site_lesson_path("course/2024-fall/week_3.json").path, "course/2024-fall/week_3.json");
    EXPECT_EQ(site_lesson_path("week3.json").path, "week3.json");
    EXPECT_EQ(site_lesson_path("week3").refusal, "");
}

TEST(SitePaths, AnotherSitesAddressOrAPathAboveThePagesFolderIsRefusedNamingIt) {
    const struct {
        const char* asked;
        const char* why;
    } refused[] = {
        {"https://evil.example/x.json", "another site's address"},
        {"HTTP://evil.example/x.json", "another site's address"},
        {"//evil/x", "another site's address"},
        {"//evil/x.json", "another site's address"},
        {"javascript:alert(1)", "another site's address"},
        {"data:application/json,{}", "another site's address"},
        {"/etc/lesson.json", "an absolute path"},
        {"../x.json", "goes above the page's folder"},
        {"lessons/../../x.json", "goes above the page's folder"},
        {"lessons/..", "goes above the page's folder"},
        {"..", "goes above the page's folder"},
        {"%2e%2e/x.json", "goes above the page's folder"},
        {"lessons/%2E%2E/%2e%2e/x.json", "goes above the page's folder"},
        {"..%2fx.json", "goes above the page's folder"},
        {"%2f%2fevil/x.json", "another site's address"},
        {"https%3a//evil/x.json", "another site's address"},
        {"%252e%252e/x.json", "percent-encoded twice"},
        {"lessons\\..\\x.json", "a backslash"},
        {"\\\\evil\\x.json", "another site's address"},
        {"lessons//week3.json", "an empty or \".\" part"},
        {"./week3.json", "an empty or \".\" part"},
        {"lessons/week 3.json", "the character ' '"},
        {"lessons/week3.json?x=1", "the character '?'"},
        {"lessons/week3.json#x", "the character '#'"},
        {"lessons/week3.txt", "not a .json file"},
        {"lessons/week3", "not a .json file"},
        {"", "names no lesson"},
    };
    for (const auto& r : refused) {
        const SiteLessonPath p = site_lesson_path(r.asked);
        EXPECT_EQ(p.path, "") << r.asked;
        EXPECT_NE(p.refusal.find(std::string("?lesson=") + r.asked + ": "), std::string::npos) << p.refusal;
        EXPECT_NE(p.refusal.find(r.why), std::string::npos) << r.asked << " -> " << p.refusal;
        EXPECT_NE(p.refusal.find("legal: "), std::string::npos) << p.refusal;
    }
    const SiteLessonPath long_one = site_lesson_path(std::string(300, 'a'));
    EXPECT_EQ(long_one.path, "");
    EXPECT_NE(long_one.refusal.find("300 characters; legal: at most 200"), std::string::npos) << long_one.refusal;
}

TEST(SitePaths, ProgressIsKeptByPathAndTitle) {
    EXPECT_NE(progress_key("lessons/week3.json", "Week 3"), progress_key("lessons/week3.json", "Week 3, again"));
    EXPECT_NE(progress_key("lessons/week3.json", "Week 3"), progress_key("lessons/week4.json", "Week 3"));
    EXPECT_EQ(progress_key("lecture11", "L"), progress_key("lecture11", "L"));
}
