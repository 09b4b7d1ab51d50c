// lesson_draft_json.cpp: see lesson_draft_json.h.
#include "core/state/lesson_draft_json.h"

#include <cmath>

#include "core/state/state_json_parts.h"

namespace gt {

using json = nlohmann::json;

namespace {

// A state over `base` as a node, with the tutor where it differs from the tutor the reader
// starts from (`base_tutor`: lightmaterial for a step's start, the start's for its target).
json state_node(const Scene& base, const Scene& s, Tutor base_tutor) {
    json n = state_json_parts::scene_diff(base, s);
    if (s.tutor != base_tutor) n["tutor"] = tutor_name(s.tutor);
    return n;
}

std::string text_at(const JsonDocument& doc, const json& v, const std::string& path, size_t max_chars) {
    if (!v.is_string()) doc.fail(path, "expected a string, got " + describe_json(v));
    const std::string s = v.get<std::string>();
    if (s.size() > max_chars)
        doc.fail(path, std::to_string(s.size()) + " characters is too long; legal: at most " + std::to_string(max_chars));
    return s;
}

std::vector<std::string> strings_at(const JsonDocument& doc, const json& v, const std::string& path, size_t max_count) {
    if (!v.is_array()) doc.fail(path, "expected an array of strings, got " + describe_json(v));
    if (v.size() > max_count)
        doc.fail(path, std::to_string(v.size()) + " entries; legal: at most " + std::to_string(max_count));
    std::vector<std::string> out;
    for (size_t i = 0; i < v.size(); ++i) out.push_back(text_at(doc, v[i], path + "[" + std::to_string(i) + "]", kMaxLessonLineChars));
    return out;
}

DraftStep step_from(const JsonDocument& doc, const json& node, const std::string& path) {
    if (!node.is_object()) doc.fail(path, "expected a step, got " + describe_json(node));
    DraftStep st;
    st.state = default_scene(Tutor::LightMaterial);
    // The state first: the target is read over it.
    if (node.contains("state"))
        st.state = scene_from_document(doc, node["state"], path + ".state", st.state, StateBase::OverTutorDefaults);
    for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string at = path + "." + it.key();
        const std::string& k = it.key();
        if (k == "title") st.title = text_at(doc, *it, at, kMaxLessonLineChars);
        else if (k == "text") st.text = text_at(doc, *it, at, kMaxLessonTextChars);
        else if (k == "state") continue;
        else if (k == "target") st.target = scene_from_document(doc, *it, at, st.state, StateBase::OverStart);
        else if (k == "free") st.free = strings_at(doc, *it, at, 4096);
        else if (k == "hints") st.hints = strings_at(doc, *it, at, kMaxLessonHints);
        else if (k == "pass") {
            if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0 || it->get<double>() > 255)
                doc.fail(at, describe_json(*it) + " is out of range; legal: [0, 255]");
            st.pass = static_cast<float>(it->get<double>());
        } else {
            doc.fail(at, "unknown field; legal: title, text, state, target, free, pass, hints");
        }
    }
    return st;
}

}  // namespace

json draft_step_json(const DraftStep& s) {
    json n = json::object();
    n["title"] = s.title;
    if (!s.text.empty()) n["text"] = s.text;
    n["state"] = state_node(default_scene(s.state.tutor), s.state, Tutor::LightMaterial);
    if (s.target) {
        n["target"] = state_node(s.state, *s.target, s.state.tutor);
        n["pass"] = s.pass;
    }
    if (!s.free.empty()) n["free"] = s.free;
    if (!s.hints.empty()) n["hints"] = s.hints;
    return n;
}

json draft_json(const LessonDraft& d) {
    json steps = json::array();
    for (const DraftStep& s : d.steps) steps.push_back(draft_step_json(s));
    return {{"title", d.title}, {"path", d.path}, {"selected", d.selected}, {"steps", std::move(steps)}};
}

LessonDraft draft_from_json(const JsonDocument& doc, const json& node, const std::string& path) {
    if (!node.is_object()) doc.fail(path, "expected a lesson being written, got " + describe_json(node));
    LessonDraft d;
    for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string at = path + "." + it.key();
        const std::string& k = it.key();
        if (k == "title") {
            d.title = text_at(doc, *it, at, kMaxLessonLineChars);
        } else if (k == "path") {
            d.path = text_at(doc, *it, at, 4096);
        } else if (k == "selected") {
            if (!it->is_number_integer() || it->get<long long>() < 0 || it->get<long long>() >= kMaxLessonSteps)
                doc.fail(at, describe_json(*it) + " is not a step; legal: 0.." + std::to_string(kMaxLessonSteps - 1));
            d.selected = static_cast<int>(it->get<long long>());
        } else if (k == "steps") {
            if (!it->is_array()) doc.fail(at, "expected an array of steps, got " + describe_json(*it));
            if (it->size() > static_cast<size_t>(kMaxLessonSteps))
                doc.fail(at, std::to_string(it->size()) + " steps; legal: at most " + std::to_string(kMaxLessonSteps));
            for (size_t i = 0; i < it->size(); ++i) d.steps.push_back(step_from(doc, (*it)[i], at + "[" + std::to_string(i) + "]"));
        } else {
            doc.fail(at, "unknown field; legal: title, path, selected, steps");
        }
    }
    if (d.selected >= static_cast<int>(d.steps.size())) d.selected = d.steps.empty() ? 0 : static_cast<int>(d.steps.size()) - 1;
    return d;
}

}  // namespace gt
