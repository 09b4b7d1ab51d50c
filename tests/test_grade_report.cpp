// test_grade_report.cpp: `gltutor grade --report FILE.html` through the real executables: the
// page parsed by Python's html.parser: a student named <script>alert(1)</script> only escaped, no
// src or href but data: and #, no URL at all, every picture a PNG of 128x128 (decoded), a card
// per exercise with its pass rate, a row per file; the report beside --format csv; a student's
// shader drawn for the report by a child process; a report path whose folder is missing refused
// before grading.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/lessons/answers.h"
#include "core/lessons/lesson.h"
#include "core/lessons/report_html.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

// What Python's html.parser sees: the start tags with their attributes, the text (character
// references decoded), and each data: PNG written to a file of its own.
constexpr const char* kParse = R"PY(
import base64, html.parser, json, sys
class P(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.tags, self.text, self.pngs = [], [], []
    def handle_starttag(self, tag, attrs):
        self.tags.append([tag, dict(attrs)])
        src = dict(attrs).get('src') or ''
        if tag == 'img' and src.startswith('data:image/png;base64,'):
            path = '%s.%d.png' % (sys.argv[1], len(self.pngs))
            open(path, 'wb').write(base64.b64decode(src.split(',', 1)[1], validate=True))
            self.pngs.append(path)
    def handle_data(self, d):
        self.text.append(d)
p = P()
p.feed(open(sys.argv[1], encoding='utf-8').read())
p.close()
print(json.dumps({'tags': p.tags, 'text': ''.join(p.text), 'pngs': p.pngs}))
)PY";

}  // namespace

TEST(GradeReport, EscapingAndBase64) {
    EXPECT_EQ(html_escape("<script>alert('x') & \"y\"</script>"),
              "&lt;script&gt;alert(&#39;x&#39;) &amp; &quot;y&quot;&lt;/script&gt;");
    EXPECT_EQ(base64(""), "");
    EXPECT_EQ(base64("f"), "Zg==");
    EXPECT_EQ(base64("fo"), "Zm8=");
    EXPECT_EQ(base64("foo"), "Zm9v");
    EXPECT_EQ(base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

TEST(GradeReport, SelfContainedPageWithEscapedNamesAndPictures) {
    if (run("python3 -c 'import html.parser'").status != 0) GTEST_SKIP() << "needs python3";
    const Lesson l = load_lesson("lecture11");
    const int n = l.exercises();
    const std::string dir = temp_dir() + "/grade-report";
    std::filesystem::create_directories(dir);
    // The last exercise is a shader one: two students change its fragment shader (a comment:
    // it builds, draws the start's picture, and fails), so the most common wrong picture there
    // is a student's shader, drawn by a child process.
    int last = 0;
    for (size_t i = 0; i < l.steps.size(); ++i)
        if (l.steps[i].is_exercise()) last = static_cast<int>(i) + 1;
    ASSERT_TRUE(l.steps[static_cast<size_t>(last) - 1].state.shader.active());
    auto write = [&](const std::string& name, const std::string& student, int solved, bool edit_shader) {
        Answers a;
        a.lesson = l.title;
        a.student = student;
        int e = 0;
        for (size_t i = 0; i < l.steps.size(); ++i) {
            const LessonStep& st = l.steps[i];
            if (!st.is_exercise()) continue;
            Scene s = e++ < solved ? *st.target : st.state;
            if (edit_shader && static_cast<int>(i) + 1 == last) {
                s = st.state;
                s.shader.fragment += "\n// my change\n";
            }
            a.states[static_cast<int>(i) + 1] = s;
        }
        const std::string path = dir + "/" + name;
        save_answers(path, a);
        return path;
    };
    const std::string script = "<script>alert(1)</script>";
    const std::vector<std::string> files = {write("ada.json", "Ada & \"Lovelace\"", n, false),
                                            write("x.json", script, n, true), write("bob.json", "Bob", n / 2, true),
                                            write("none.json", "", 0, false)};
    const std::string broken = dir + "/<b>broken.json";
    write_text(broken, "{\"gltutor_answers\": 2}");
    std::string args;
    for (const auto& f : files) args += " '" + f + "'";
    args += " '" + broken + "'";
    const std::string report = dir + "/report.html";

    const auto r = run(gltutor() + " grade --lesson lecture11 --size 64x64 --format csv --report " + report + args);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("file,student,3 ", 0), 0u) << r.out;  // stdout is the CSV still
    const std::string page = slurp(report);
    ASSERT_FALSE(page.empty());

    // Escaped, never markup; no URL outside the page, not even in the style.
    EXPECT_EQ(page.find("<script"), std::string::npos);
    EXPECT_NE(page.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
    EXPECT_NE(page.find("Ada &amp; &quot;Lovelace&quot;"), std::string::npos);
    EXPECT_EQ(page.find("://"), std::string::npos);
    EXPECT_EQ(page.find("url("), std::string::npos);
    EXPECT_EQ(page.find("@import"), std::string::npos);

    write_text(dir + "/parse.py", kParse);
    const auto py = run("python3 " + dir + "/parse.py " + report);
    ASSERT_EQ(py.status, 0) << py.err;
    const auto parsed = nlohmann::json::parse(py.out);
    int sections = 0, rows = 0;
    for (const auto& t : parsed["tags"]) {
        const std::string tag = t[0];
        EXPECT_NE(tag, "script");
        EXPECT_NE(tag, "link");
        EXPECT_NE(tag, "iframe");
        for (const auto& [k, v] : t[1].items()) {
            const std::string value = v.is_string() ? v.get<std::string>() : "";
            if (k == "src" || k == "href" || k == "action" || k == "srcset") {
                EXPECT_TRUE(value.rfind("data:", 0) == 0 || value.rfind("#", 0) == 0) << tag << " " << k << "=" << value;
            }
            EXPECT_NE(k.rfind("on", 0), 0u) << tag << " " << k;  // no event handlers
        }
        if (tag == "section") ++sections;
        if (tag == "tr") ++rows;
    }
    EXPECT_EQ(sections, n);
    EXPECT_EQ(rows, static_cast<int>(files.size()) + 2);  // the head, a row per file
    const std::string text = parsed["text"];
    EXPECT_NE(text.find(script), std::string::npos);  // the name as written, shown as text
    EXPECT_NE(text.find("<b>broken.json"), std::string::npos);
    EXPECT_NE(text.find("not a version this gltutor reads"), std::string::npos);
    // Every exercise: the target and a wrong picture (the untouched file fails each one), each a
    // real PNG of 128x128; none missing.
    EXPECT_EQ(page.find("class=\"missing\""), std::string::npos);
    ASSERT_EQ(parsed["pngs"].size(), static_cast<size_t>(2 * n));
    for (const auto& p : parsed["pngs"]) {
        const Image img = read_png(p.get<std::string>());
        EXPECT_EQ(img.width, 128);
        EXPECT_EQ(img.height, 128);
    }
    // The last exercise: 1 of 4 passed; its most common wrong picture is the two students' shader.
    const std::string card = page.substr(page.find("id=\"step-" + std::to_string(last) + "\""));
    EXPECT_NE(card.find("<dd>1 of 4 (25%)</dd>"), std::string::npos) << card.substr(0, 2000);
    EXPECT_NE(card.find("the most common wrong picture: 2 of 3 failed"), std::string::npos) << card.substr(0, 2000);
    // The first exercise: all but the untouched file passed.
    const std::string first = page.substr(page.find("id=\"step-3\""));
    EXPECT_NE(first.find("<dd>3 of 4 (75%)</dd>"), std::string::npos) << first.substr(0, 2000);
}

TEST(GradeReport, AMissingFolderIsRefusedBeforeGrading) {
    const auto r = run(gltutor() + " grade --lesson lecture11 --report " + temp_dir() + "/no/such/dir/r.html " +
                       temp_dir() + "/none.json");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--report " + temp_dir() + "/no/such/dir/r.html: its folder"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
}
