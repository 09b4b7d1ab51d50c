// test_grade_csv.cpp: `gltutor grade --format csv` through the real executables, read back by
// Python's csv module: names with commas, quotes, non-ASCII and a formula, a file name with a
// newline, an error row; the formula neutralised, the line ends CRLF, the numbers numbers equal
// to the json output's. And the field rules of core/lessons/grade_csv.h on their own.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/lessons/answers.h"
#include "core/lessons/grade_csv.h"
#include "core/lessons/lesson.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

// An answers file answering every exercise, the first `solved` with the target, the rest at
// their start.
std::string answers_file(const std::string& path, const Lesson& l, const std::string& student, int solved) {
    Answers a;
    a.lesson = l.title;
    a.student = student;
    int e = 0;
    for (size_t i = 0; i < l.steps.size(); ++i) {
        const LessonStep& st = l.steps[i];
        if (st.is_exercise()) a.states[static_cast<int>(i) + 1] = e++ < solved ? *st.target : st.state;
    }
    save_answers(path, a);
    return path;
}

// Single quotes for sh: the name may hold anything but a single quote.
std::string sh(const std::string& s) { return "'" + s + "'"; }

// Every line end outside a quoted field is CRLF.
bool crlf_outside_quotes(const std::string& csv) {
    bool quoted = false;
    for (size_t i = 0; i < csv.size(); ++i) {
        if (csv[i] == '"') quoted = !quoted;
        if (!quoted && csv[i] == '\n' && (i == 0 || csv[i - 1] != '\r')) return false;
    }
    return !quoted && csv.size() >= 2 && csv.substr(csv.size() - 2) == "\r\n";
}

}  // namespace

TEST(GradeCsv, FieldsQuotedAndFormulasNeutralised) {
    EXPECT_EQ(csv_field("plain"), "plain");
    EXPECT_EQ(csv_field("Smith, Jo"), "\"Smith, Jo\"");
    EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
    EXPECT_EQ(csv_field("=1+2"), "\"'=1+2\"");
    EXPECT_EQ(csv_field("+cmd"), "\"'+cmd\"");
    EXPECT_EQ(csv_field("@SUM(A1)"), "\"'@SUM(A1)\"");
    EXPECT_EQ(csv_field("\tx"), "\"'\tx\"");
    EXPECT_EQ(csv_field("\rx"), "\"'\rx\"");
    EXPECT_EQ(csv_field("-x"), "\"'-x\"");
    // A number is a number, whatever its sign.
    EXPECT_EQ(csv_field("-1.5"), "-1.5");
    EXPECT_EQ(csv_field("+2e3"), "+2e3");
    EXPECT_EQ(csv_field("-"), "\"'-\"");
    EXPECT_EQ(csv_field(""), "");
    EXPECT_EQ(grade_mean_text(2.34567), "2.346");
    EXPECT_EQ(grade_mean_text(0), "0.0");
}

TEST(GradeCsv, ReadBackByPythonsCsvModuleEqualsTheJson) {
    if (run("python3 -c 'import csv'").status != 0) GTEST_SKIP() << "needs python3";
    const Lesson l = load_lesson("lecture11");
    const int n = l.exercises();
    const std::string dir = temp_dir() + "/grade-csv";
    std::filesystem::create_directories(dir);
    const std::vector<std::string> names = {"Smith, \"Jo\"", "Zoë Łukasz 学生", "=HYPERLINK(\"http://example.com\",\"x\")",
                                            "-1", "@bob"};
    std::vector<std::string> files;
    for (size_t k = 0; k < names.size(); ++k)
        files.push_back(answers_file(dir + "/student" + std::to_string(k) + ".json", l, names[k], static_cast<int>(k) * 3));
    // A file name with a comma and a newline in it, a student without a name, and a file that
    // does not read.
    files.push_back(answers_file(dir + "/odd, name\nhere.json", l, "", n));
    const std::string broken = dir + "/broken.json";
    write_text(broken, "{\"gltutor_answers\": 1, \"lesson\": \"Lecture 11: OpenGL lighting\", \"answers\": [{\"step\": 99}]}");
    files.push_back(broken);
    std::string args;
    for (const auto& f : files) args += " " + sh(f);

    const auto csv = run(gltutor() + " grade --lesson lecture11 --size 64x64 --format csv" + args);
    ASSERT_EQ(csv.status, 0) << csv.err;
    const auto js = run(gltutor() + " grade --lesson lecture11 --size 64x64 --format json" + args);
    ASSERT_EQ(js.status, 0) << js.err;
    EXPECT_TRUE(crlf_outside_quotes(csv.out)) << csv.out;
    // The formula is inside quotes, after a single quote: no spreadsheet evaluates it.
    EXPECT_NE(csv.out.find("\"'=HYPERLINK(\"\"http://example.com\"\",\"\"x\"\")\""), std::string::npos) << csv.out;

    const std::string csv_path = dir + "/grades.csv";
    write_text(csv_path, csv.out);
    const auto py = run("python3 -c 'import csv, json, sys\n"
                        "with open(sys.argv[1], newline=\"\", encoding=\"utf-8\") as f:\n"
                        "    print(json.dumps(list(csv.reader(f, strict=True))))' " + csv_path);
    ASSERT_EQ(py.status, 0) << py.err;
    const auto rows = nlohmann::json::parse(py.out);
    const auto grades = nlohmann::json::parse(js.out)["results"];
    ASSERT_EQ(rows.size(), files.size() + 1);

    const auto& head = rows[0];
    ASSERT_EQ(head.size(), static_cast<size_t>(n) + 5);
    EXPECT_EQ(head[0], "file");
    EXPECT_EQ(head[1], "student");
    EXPECT_EQ(head[2], "3 " + l.steps[2].title);  // the first exercise: step 3
    EXPECT_EQ(head[static_cast<size_t>(n) + 2], "passed");
    EXPECT_EQ(head[static_cast<size_t>(n) + 3], "exercises");
    EXPECT_EQ(head[static_cast<size_t>(n) + 4], "error");

    for (size_t k = 0; k < files.size(); ++k) {
        const auto& row = rows[k + 1];
        const auto& g = grades[k];
        ASSERT_EQ(row.size(), head.size()) << row.dump();
        EXPECT_EQ(row[0], files[k]);
        if (k < names.size()) {
            const std::string& name = names[k];
            const bool formula = name[0] == '=' || name[0] == '@';
            EXPECT_EQ(row[1], formula ? "'" + name : name);
        } else {
            EXPECT_EQ(row[1], "");
        }
        if (g.contains("error")) {
            EXPECT_EQ(row.back(), g["error"]);
            EXPECT_NE(row.back().get<std::string>().find("99 is not a step of this lesson"), std::string::npos);
            for (size_t c = 2; c < head.size() - 1; ++c) EXPECT_EQ(row[c], "") << c;
            continue;
        }
        EXPECT_EQ(row.back(), "");
        for (int e = 0; e < n; ++e) {
            const std::string cell = row[static_cast<size_t>(e) + 2];
            const double mean = g["steps"][static_cast<size_t>(e)]["mean"];
            EXPECT_EQ(cell, nlohmann::json(mean).dump());
            EXPECT_EQ(std::stod(cell), mean);  // a number, the json's
        }
        EXPECT_EQ(row[static_cast<size_t>(n) + 2], std::to_string(g["passed"].get<int>()));
        EXPECT_EQ(row[static_cast<size_t>(n) + 3], std::to_string(n));
    }
    // The solved file passed everything; the first student nothing that was not solved.
    EXPECT_EQ(grades[names.size()]["passed"], n);
}
