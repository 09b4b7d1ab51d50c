// answers.cpp: reading and writing answers files, checked like lesson and state files.
#include "core/lessons/answers.h"

#include <set>

#include "core/image/image.h"
#include "core/state/json_document.h"

namespace gt {

using json = nlohmann::json;

std::string student_name_problem(const std::string& name) {
    size_t chars = 0;
    for (size_t i = 0; i < name.size(); ++chars) {
        const auto c = static_cast<unsigned char>(name[i]);
        const size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
        if (len == 0 || i + len > name.size()) return "is not UTF-8 text";
        for (size_t k = 1; k < len; ++k)
            if ((static_cast<unsigned char>(name[i + k]) >> 6) != 0x2) return "is not UTF-8 text";
        if (c < 0x20 || c == 0x7F) return "holds a control character";
        i += len;
    }
    if (chars > kMaxStudentNameChars)
        return "is " + std::to_string(chars) + " characters long; legal: at most " + std::to_string(kMaxStudentNameChars);
    return "";
}

std::string answers_to_json(const Answers& a) {
    // Each state as `gltutor state` prints it (floats exact and short), indented into place.
    std::string out = "{\n  \"gltutor_answers\": 1,\n  \"lesson\": " + json(a.lesson).dump() + ",";
    if (!a.student.empty()) out += "\n  \"student\": " + json(a.student).dump(-1, ' ', false, json::error_handler_t::replace) + ",";
    out += "\n  \"answers\": [";
    size_t i = 0;
    for (const auto& [step, scene] : a.states) {
        std::string state = scene_to_json(scene);
        while (!state.empty() && state.back() == '\n') state.pop_back();
        std::string indented;
        for (char ch : state) {
            indented += ch;
            if (ch == '\n') indented += "      ";
        }
        out += std::string(i++ ? "," : "") + "\n    {\n      \"step\": " + std::to_string(step) +
               ",\n      \"state\": " + indented + "\n    }";
    }
    out += a.states.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

Answers parse_answers(const std::string& text, const std::string& source, const Lesson& lesson) {
    if (text.size() > kMaxStateFileBytes)  // the state file's limit, named for this file
        throw LessonError(source + ": " + std::to_string(text.size()) + " bytes is too large for a answers file; legal: at most " +
                          std::to_string(kMaxStateFileBytes) + " bytes");
    try {
        const JsonDocument doc = parse_json_document(text, source);
        const json& root = doc.root;
        if (!root.is_object() || !root.contains("gltutor_answers"))
            doc.fail("", "not a gltutor answers file (no \"gltutor_answers\" field); legal: {\"gltutor_answers\": 1, "
                         "\"lesson\": ..., \"answers\": [...]}");
        if (root["gltutor_answers"] != 1)
            doc.fail("gltutor_answers", describe_json(root["gltutor_answers"]) + " is not a version this gltutor reads; legal: 1");
        for (auto it = root.begin(); it != root.end(); ++it)
            if (it.key() != "gltutor_answers" && it.key() != "lesson" && it.key() != "student" && it.key() != "answers")
                doc.fail(it.key(), "unknown field; legal: gltutor_answers, lesson, student, answers");
        Answers a;
        if (!root.contains("lesson") || !root["lesson"].is_string())
            doc.fail(root.contains("lesson") ? "lesson" : "", "expected the lesson's title as a string");
        a.lesson = root["lesson"].get<std::string>();
        if (a.lesson != lesson.title)
            doc.fail("lesson", "answers for another lesson, " + json(a.lesson).dump() + ", not for " +
                                   json(lesson.title).dump() + " (" + lesson.source +
                                   "); legal: answers saved from that lesson");
        if (root.contains("student")) {
            if (!root["student"].is_string())
                doc.fail("student", "expected the student's name as a string, got " + describe_json(root["student"]));
            a.student = root["student"].get<std::string>();
            if (const std::string why = student_name_problem(a.student); !why.empty())
                doc.fail("student", "the name " + why);
        }
        if (!root.contains("answers")) return a;
        const json& list = root["answers"];
        if (!list.is_array()) doc.fail("answers", "expected an array of answers, got " + describe_json(list));
        const int n = static_cast<int>(lesson.steps.size());
        if (list.size() > lesson.steps.size())
            doc.fail("answers", std::to_string(list.size()) + " answers for " + std::to_string(n) +
                                    " steps; legal: at most one per step");
        for (size_t i = 0; i < list.size(); ++i) {
            const std::string at = "answers[" + std::to_string(i) + "]";
            const json& e = list[i];
            if (!e.is_object()) doc.fail(at, "expected {\"step\": N, \"state\": {...}}, got " + describe_json(e));
            for (auto it = e.begin(); it != e.end(); ++it)
                if (it.key() != "step" && it.key() != "state") doc.fail(at + "." + it.key(), "unknown field; legal: step, state");
            if (!e.contains("step")) doc.fail(at, "has no step; legal: \"step\": 1.." + std::to_string(n));
            const json& s = e["step"];
            if (!s.is_number_integer() || s.get<long long>() < 1 || s.get<long long>() > n)
                doc.fail(at + ".step", describe_json(s) + " is not a step of this lesson; legal: 1.." + std::to_string(n));
            const int step = static_cast<int>(s.get<long long>());
            if (a.states.count(step)) doc.fail(at + ".step", "step " + std::to_string(step) + " is answered twice");
            const Scene& start = lesson.steps[static_cast<size_t>(step - 1)].state;
            a.states[step] =
                e.contains("state") ? scene_from_document(doc, e["state"], at + ".state", start, StateBase::OverStart) : start;
        }
        return a;
    } catch (const LessonError&) {
        throw;
    } catch (const StateError& e) {
        throw LessonError(e.what());
    }
}

Answers load_answers(const std::string& path, const Lesson& lesson) {
    std::string text;
    try {
        text = read_text_file(path, kMaxStateFileBytes);
    } catch (const std::runtime_error& e) {
        throw LessonError(e.what());
    }
    return parse_answers(text, path, lesson);
}

void save_answers(const std::string& path, const Answers& a) { write_file_atomic(path, answers_to_json(a)); }

}  // namespace gt
