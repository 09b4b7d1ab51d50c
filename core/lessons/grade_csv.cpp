// grade_csv.cpp: the CSV of grade_csv.h.
#include "core/lessons/grade_csv.h"

#include <cctype>
#include <cmath>

#include <nlohmann/json.hpp>

namespace gt {

namespace {

// A decimal number as a spreadsheet reads one: [+-]digits[.digits][e[+-]digits].
bool is_number(const std::string& s) {
    size_t i = 0;
    auto digits = [&] {
        const size_t from = i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
        return i > from;
    };
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    bool any = digits();
    if (i < s.size() && s[i] == '.') {
        ++i;
        any = digits() || any;
    }
    if (!any) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (!digits()) return false;
    }
    return i == s.size();
}

bool starts_formula(const std::string& s) {
    if (s.empty()) return false;
    const char c = s[0];
    return (c == '=' || c == '+' || c == '-' || c == '@' || c == '\t' || c == '\r') && !is_number(s);
}

std::string row(const std::vector<std::string>& fields) {
    std::string out;
    for (size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
    return out + "\r\n";
}

}  // namespace

std::string csv_field(const std::string& text) {
    const bool formula = starts_formula(text);
    if (!formula && text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string out = formula ? "\"'" : "\"";
    for (char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string grade_mean_text(double mean) { return nlohmann::json(std::round(mean * 1000) / 1000).dump(); }

std::string grade_csv(const Lesson& lesson, const std::vector<FileGrade>& grades) {
    std::vector<std::string> head = {"file", "student"};
    size_t exercises = 0;
    for (size_t i = 0; i < lesson.steps.size(); ++i)
        if (lesson.steps[i].is_exercise()) {
            head.push_back(csv_field(std::to_string(i + 1) + " " + lesson.steps[i].title));
            ++exercises;
        }
    for (const char* h : {"passed", "exercises", "error"}) head.push_back(h);
    std::string out = row(head);
    for (const FileGrade& fg : grades) {
        std::vector<std::string> r = {csv_field(fg.file), csv_field(fg.student)};
        if (fg.error.empty() && fg.steps.size() == exercises) {
            for (const StepGrade& s : fg.steps) r.push_back(grade_mean_text(s.mean));
            r.push_back(std::to_string(fg.passed));
            r.push_back(std::to_string(fg.exercises));
            r.push_back("");
        } else {
            r.resize(r.size() + exercises + 2);
            r.push_back(csv_field(fg.error.empty() ? "graded " + std::to_string(fg.steps.size()) + " of " +
                                                         std::to_string(exercises) + " exercises"
                                                   : fg.error));
        }
        out += row(r);
    }
    return out;
}

}  // namespace gt
