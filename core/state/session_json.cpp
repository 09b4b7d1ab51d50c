// session_json.cpp: the session file (both tutors, their pages, lecture mode, a lesson's
// progress, a lesson being written), read with the state file's located reader so its errors name lines too.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/image/image.h"
#include "core/lessons/answers.h"  // student_name_problem: a session's name is an answers file's
#include "core/state/lesson_draft_json.h"
#include "core/state/state_json.h"
#include "core/state/state_json_parts.h"

namespace gt {

using namespace state_json_parts;

namespace {

// A session's "lesson": {"source": NAME, "step": N, "passed": [N...], "states": [{"step": N, "state": {...}}]}.
LessonProgress lesson_progress_from_node(const json& node, const Located& top) {
    constexpr int64_t kMaxStep = 100000;
    const std::string legal_step = "legal: 1.." + std::to_string(kMaxStep);
    auto step_of = [&](const json& v, const std::string& path) {
        if (!v.is_number_integer() || v.get<int64_t>() < 1 || v.get<int64_t>() > kMaxStep)
            top.fail(path, describe_value(v) + " is not a step; " + legal_step);
        return static_cast<int>(v.get<int64_t>());
    };
    if (!node.is_object()) top.fail("lesson", "expected an object with \"source\", \"step\", \"passed\", \"states\"");
    LessonProgress p;
    for (auto f = node.begin(); f != node.end(); ++f) {
        const std::string path = "lesson." + f.key();
        if (f.key() == "source") {
            if (!f->is_string() || f->get<std::string>().empty()) top.fail(path, "expected a lesson's name or file, got " + describe_value(*f));
            p.lesson = f->get<std::string>();
        } else if (f.key() == "step") {
            p.step = step_of(*f, path);
        } else if (f.key() == "passed") {
            if (!f->is_array()) top.fail(path, "expected an array of steps, got " + describe_value(*f));
            for (size_t i = 0; i < f->size(); ++i) p.passed.push_back(step_of((*f)[i], path + "[" + std::to_string(i) + "]"));
            std::sort(p.passed.begin(), p.passed.end());
            p.passed.erase(std::unique(p.passed.begin(), p.passed.end()), p.passed.end());
        } else if (f.key() == "states") {
            if (!f->is_array()) top.fail(path, "expected an array of {\"step\", \"state\"}, got " + describe_value(*f));
            for (size_t i = 0; i < f->size(); ++i) {
                const json& e = (*f)[i];
                const std::string at = path + "[" + std::to_string(i) + "]";
                if (!e.is_object() || !e.contains("step") || !e.contains("state") || e.size() != 2)
                    top.fail(at, "expected {\"step\": N, \"state\": {...}}");
                const int step = step_of(e["step"], at + ".step");
                Located loc{top.text, top.source, top.where, at + ".state."};
                p.states[step] = scene_at(e["state"], loc, Tutor::LightMaterial);
            }
        } else {
            top.fail(path, "unknown field");
        }
    }
    if (p.lesson.empty()) top.fail("lesson", "no \"source\": the lesson's name or file");
    return p;
}

}  // namespace

std::string session_to_json(const Session& ses) {
    json root = json::object();
    root["gltutor_session"] = 1;
    root["active"] = tutor_name(ses.active);
    root["lecture"] = ses.lecture;
    root["lecture_panel"] = ses.lecture_panel;
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition}) {
        json part = json::object();
        part["page"] = ses.pages[static_cast<size_t>(t)];
        part["light"] = ses.selected_lights[static_cast<size_t>(t)];
        part["state"] = json::parse(scene_to_json(ses.scenes[static_cast<size_t>(t)]));
        root[tutor_name(t)] = std::move(part);
    }
    if (ses.lesson) {
        json l = json::object();
        l["source"] = ses.lesson->lesson;
        l["step"] = ses.lesson->step;
        l["passed"] = ses.lesson->passed;
        json states = json::array();
        for (const auto& [step, scene] : ses.lesson->states)
            states.push_back({{"step", step}, {"state", json::parse(scene_to_json(scene))}});
        l["states"] = std::move(states);
        root["lesson"] = std::move(l);
    }
    if (ses.student) root["student"] = *ses.student;
    if (ses.authoring) root["authoring"] = draft_json(*ses.authoring);
    return write_json(root) + "\n";
}

Session session_from_json(const std::string& text, const std::string& source) {
    std::map<std::string, size_t> where;
    const json root = parse_with_lines(text, source, where);
    Located top{text, source, where, ""};
    if (!root.is_object() || !root.contains("gltutor_session"))
        throw StateError(source + ":1: not a gltutor session (no \"gltutor_session\" field); "
                         "a state file goes to --state");
    if (root["gltutor_session"] != 1)
        top.fail("gltutor_session", describe_value(root["gltutor_session"]) + " is not a version this gltutor reads; legal: 1");
    Session ses;
    for (auto it = root.begin(); it != root.end(); ++it) {
        const std::string& k = it.key();
        if (k == "gltutor_session") continue;
        if (k == "active") {
            if (!it->is_string() || !parse_tutor(it->get<std::string>(), ses.active))
                top.fail(k, describe_value(*it) + " is not a tutor; legal: one of lightmaterial, lightposition");
        } else if (k == "lecture") {
            if (!it->is_boolean()) top.fail(k, "expected true or false, got " + describe_value(*it));
            ses.lecture = it->get<bool>();
        } else if (k == "lecture_panel") {
            if (!it->is_boolean()) top.fail(k, "expected true or false, got " + describe_value(*it));
            ses.lecture_panel = it->get<bool>();
        } else if (k == "student") {
            if (!it->is_string()) top.fail(k, "expected the student's name as a string, got " + describe_value(*it));
            if (const std::string why = student_name_problem(it->get<std::string>()); !why.empty())
                top.fail(k, "the name " + why);
            ses.student = it->get<std::string>();
        } else if (k == "lesson") {
            ses.lesson = lesson_progress_from_node(*it, Located{text, source, where, ""});
        } else if (k == "authoring") {
            const JsonDocument doc{text, source, json(), where};  // the draft's states, read as a lesson's are
            ses.authoring = draft_from_json(doc, *it, "authoring");
        } else if (Tutor t; parse_tutor(k, t)) {
            const json& part = *it;
            if (!part.is_object()) top.fail(k, "expected an object with \"page\" and \"state\"");
            for (auto p = part.begin(); p != part.end(); ++p) {
                if (p.key() == "page") {
                    if (!p->is_string()) top.fail(k + ".page", "expected a page name, got " + describe_value(*p));
                    ses.pages[static_cast<size_t>(t)] = p->get<std::string>();
                } else if (p.key() == "light") {
                    if (!p->is_number_integer() || p->get<int64_t>() < 0 || p->get<int64_t>() >= kMaxLights)
                        top.fail(k + ".light", describe_value(*p) + " is not a light; legal: 0.." + std::to_string(kMaxLights - 1));
                    ses.selected_lights[static_cast<size_t>(t)] = static_cast<int>(p->get<int64_t>());
                } else if (p.key() == "state") {
                    Located loc{text, source, where, k + ".state."};
                    Scene sc = scene_at(*p, loc, t);
                    sc.tutor = t;
                    ses.scenes[static_cast<size_t>(t)] = sc;
                } else {
                    top.fail(k + "." + p.key(), "unknown field");
                }
            }
        } else {
            top.fail(k, "unknown field");
        }
    }
    return ses;
}

Session load_session_file(const std::string& path) {
    std::string text;
    try {
        text = read_text_file(path, kMaxStateFileBytes);
    } catch (const std::runtime_error& e) {
        throw StateError(e.what());
    }
    return session_from_json(text, path);
}

std::string default_session_path() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    if (xdg && *xdg) return std::string(xdg) + "/gltutor/session.json";
    const char* home = std::getenv("HOME");
    if (home && *home) return std::string(home) + "/.config/gltutor/session.json";
    return "";
}

void save_session_file(const std::string& path, const Session& s) {
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir.string() + ": cannot create: " + ec.message());
    write_file_atomic(path, session_to_json(s));
}

}  // namespace gt
