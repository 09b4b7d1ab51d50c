// report_html.cpp: the page of report_html.h.
#include "core/lessons/report_html.h"

#include <algorithm>
#include <cstdio>

#include "core/lessons/grade_csv.h"

namespace gt {

std::string html_escape(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        unsigned v = 0;
        for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (size_t k = 0; k < 4; ++k) out += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

namespace {

constexpr const char* kStyle = R"(
body { font: 15px/1.45 system-ui, sans-serif; margin: 2em auto; max-width: 74em; padding: 0 1em; color: #1d1d1f; background: #fff; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.15em; margin: 0 0 0.4em; }
.lead { color: #444; margin-top: 0; }
.exercises { display: grid; grid-template-columns: repeat(auto-fill, minmax(22em, 1fr)); gap: 1em; }
.exercise { border: 1px solid #ccc; border-radius: 6px; padding: 0.8em 1em; }
.bar { background: #eee; border-radius: 3px; height: 0.6em; margin: 0.2em 0 0.5em; }
.bar span { display: block; height: 100%; border-radius: 3px; background: #2a7a2a; }
dl { display: grid; grid-template-columns: auto 1fr; gap: 0.1em 0.8em; margin: 0 0 0.6em; }
dt { color: #555; }
dd { margin: 0; }
.pictures { display: flex; gap: 0.8em; }
figure { margin: 0; text-align: center; max-width: 10em; }
figure img { width: 128px; height: 128px; image-rendering: pixelated; border: 1px solid #999; display: block; margin: 0 auto; }
figcaption { font-size: 0.85em; color: #444; }
.missing { width: 128px; height: 128px; border: 1px dashed #999; display: flex; align-items: center; justify-content: center; font-size: 0.8em; color: #555; padding: 0.4em; box-sizing: border-box; }
.students { overflow-x: auto; }
table { border-collapse: collapse; margin-top: 0.5em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.45em; text-align: right; white-space: nowrap; }
th { background: #f3f3f3; }
td.name, th.name { text-align: left; white-space: normal; }
td.pass { background: #e2f3e2; }
td.fail { background: #fbe3e3; }
td.error { text-align: left; color: #8a1010; white-space: normal; }
a { color: #1a4fa0; }
)";

std::string number(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::string image(const std::string& png, const std::string& alt, int size) {
    return "<img src=\"data:image/png;base64," + base64(png) + "\" width=\"" + std::to_string(size) + "\" height=\"" +
           std::to_string(size) + "\" alt=\"" + html_escape(alt) + "\">";
}

std::string exercise_card(const ExerciseSummary& s, const ExercisePictures& p, int size) {
    std::string out = "<section class=\"exercise\" id=\"step-" + std::to_string(s.step) + "\">\n<h2>Step " +
                      std::to_string(s.step) + ": " + html_escape(s.title) + "</h2>\n";
    const double rate = s.graded ? 100.0 * s.passed / s.graded : 0;
    out += "<div class=\"bar\" title=\"pass rate\"><span style=\"width:" + number(rate, 0) + "%\"></span></div>\n<dl>\n";
    out += "<dt>passed</dt><dd>" + std::to_string(s.passed) + " of " + std::to_string(s.graded) + " (" + number(rate, 0) +
           "%)</dd>\n";
    out += "<dt>median difference</dt><dd>" + number(s.median, 2) + "/255 (passes at &le; " + number(s.pass, 1) +
           ")</dd>\n";
    std::string terms;
    for (const auto& [t, n] : s.terms) terms += (terms.empty() ? "" : ", ") + std::string(term_name(t)) + " " + std::to_string(n);
    out += "<dt>terms named</dt><dd>" + (terms.empty() ? std::string("none") : terms) + "</dd>\n</dl>\n";
    out += "<div class=\"pictures\">\n<figure>" +
           (p.target_png.empty() ? "<div class=\"missing\">not drawn</div>"
                                 : image(p.target_png, "the target of step " + std::to_string(s.step), size)) +
           "<figcaption>the target</figcaption></figure>\n";
    if (s.wrong) {
        out += "<figure>" +
               (p.wrong_png.empty() ? "<div class=\"missing\">" + html_escape(p.wrong_why) + "</div>"
                                    : image(p.wrong_png, "the most common wrong picture of step " + std::to_string(s.step), size)) +
               "<figcaption>the most common wrong picture: " + std::to_string(s.wrong_count) + " of " +
               std::to_string(s.failed) + " failed, difference " + number(s.wrong_mean, 2) +
               (s.wrong_advice.empty() ? "" : "; " + html_escape(s.wrong_advice)) + "</figcaption></figure>\n";
    } else {
        out += "<figure><div class=\"missing\">no answer failed</div><figcaption>&nbsp;</figcaption></figure>\n";
    }
    return out + "</div>\n</section>\n";
}

}  // namespace

std::string class_report_html(const ClassReport& r) {
    const Lesson& l = *r.lesson;
    const auto& grades = *r.grades;
    int errors = 0;
    for (const auto& g : grades) errors += g.error.empty() ? 0 : 1;
    std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                      html_escape(l.title) + ": class report</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
    out += "<h1>" + html_escape(l.title) + "</h1>\n<p class=\"lead\">Class report: " + std::to_string(grades.size()) +
           " answers files, " + std::to_string(grades.size() - static_cast<size_t>(errors)) + " graded" +
           (errors ? ", " + std::to_string(errors) + " did not grade" : "") + "; " + std::to_string(r.exercises.size()) +
           " exercises. Differences are mean absolute differences in /255 over the model, measured at " +
           html_escape(r.graded_size) + "; the pictures are drawn at " + std::to_string(r.picture_size) + "x" +
           std::to_string(r.picture_size) + ".</p>\n<div class=\"exercises\">\n";
    for (size_t e = 0; e < r.exercises.size(); ++e)
        out += exercise_card(r.exercises[e], e < r.pictures.size() ? r.pictures[e] : ExercisePictures{}, r.picture_size);
    out += "</div>\n<h2 style=\"margin-top:1.2em\">Students</h2>\n<div class=\"students\">\n<table>\n<thead><tr><th class=\"name\">file</th>"
           "<th class=\"name\">student</th><th>passed</th>";
    for (const auto& s : r.exercises)
        out += "<th title=\"" + html_escape(s.title) + "\"><a href=\"#step-" + std::to_string(s.step) + "\">" +
               std::to_string(s.step) + "</a></th>";
    out += "</tr></thead>\n<tbody>\n";
    for (const auto& g : grades) {
        out += "<tr><td class=\"name\">" + html_escape(g.file) + "</td><td class=\"name\">" + html_escape(g.student) + "</td>";
        if (!g.error.empty() || g.steps.size() != r.exercises.size()) {
            out += "<td></td><td class=\"error\" colspan=\"" + std::to_string(r.exercises.size()) + "\">" +
                   html_escape(g.error.empty() ? "not every exercise graded" : g.error) + "</td></tr>\n";
            continue;
        }
        out += "<td>" + std::to_string(g.passed) + " of " + std::to_string(g.exercises) + "</td>";
        for (const auto& s : g.steps)
            out += std::string("<td class=\"") + (s.passed ? "pass" : "fail") + "\" title=\"" +
                   html_escape(s.passed ? "passed" : s.advice.empty() ? "failed" : s.advice) + "\">" +
                   grade_mean_text(s.mean) + "</td>";
        out += "</tr>\n";
    }
    return out + "</tbody>\n</table>\n</div>\n</body>\n</html>\n";
}

}  // namespace gt
