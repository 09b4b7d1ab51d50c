// lesson.cpp: reading a lesson, every field checked; the lock and the free components of a step.
#include "core/lessons/lesson.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/lessons/builtin_lessons.h"
#include "core/models/mesh.h"
#include "core/state/json_document.h"

namespace gt {

using json = nlohmann::json;

// ---- free parameters and the lock ----------------------------------------------------------

std::optional<FreeParam> parse_free_path(const std::string& path) {
    if (const ParamDesc* p = find_param(path)) return FreeParam{p, -1, path};
    if (path.empty() || path.back() != ']') return std::nullopt;
    const auto b = path.rfind('[');
    if (b == std::string::npos) return std::nullopt;
    const std::string idx = path.substr(b + 1, path.size() - b - 2);
    if (idx.empty() || idx.size() > 2 || !std::all_of(idx.begin(), idx.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); }))
        return std::nullopt;
    const ParamDesc* p = find_param(path.substr(0, b));
    const int c = std::stoi(idx);
    if (!p || p->kind != ParamKind::Float || p->count < 2 || c >= p->count) return std::nullopt;
    return FreeParam{p, c, path};
}

bool LessonStep::is_free(const ParamDesc& p, int component) const {
    if (free.empty()) return true;
    for (const auto& f : free)
        if (f.covers(p, component)) return true;
    return false;
}

namespace {

// "the material", "light 0", or the paths themselves: what the student may change.
std::string describe_free(const std::vector<FreeParam>& free) {
    auto all_start = [&](const std::string& prefix) {
        for (const auto& f : free)
            if (f.path.rfind(prefix, 0) != 0) return false;
        return true;
    };
    if (all_start("material.front.") && free.size() > 1) return "the material";
    for (int i = 0; i < kMaxLights; ++i)
        if (free.size() > 1 && all_start("lights[" + std::to_string(i) + "].")) return "light " + std::to_string(i);
    std::string out;
    for (size_t i = 0; i < free.size() && i < 3; ++i) out += (i ? ", " : "") + free[i].path;
    if (free.size() > 3) out += " and " + std::to_string(free.size() - 3) + " more";
    return out;
}

}  // namespace

std::optional<ParamLock> LessonStep::lock() const {
    if (free.empty()) return std::nullopt;
    ParamLock l;
    const std::vector<FreeParam> f = free;
    l.may_change = [f](const ParamDesc& p, int c) {
        for (const auto& e : f)
            if (e.covers(p, c)) return true;
        return false;
    };
    l.reason = std::string("locked in this ") + (is_exercise() ? "exercise" : "step") + ": only " +
               describe_free(free) + " may change";
    return l;
}

Scene LessonStep::apply_free(const Scene& student) const {
    if (free.empty()) return student;  // a step that locks nothing (an exercise always has free)
    return merge_free(state, student, [this](const ParamDesc& p, int c) { return is_free(p, c); });
}

int Lesson::exercises() const {
    int n = 0;
    for (const auto& s : steps) n += s.is_exercise() ? 1 : 0;
    return n;
}

// ---- reading -------------------------------------------------------------------------------

namespace {

std::string text_field(const JsonDocument& doc, const json& v, const std::string& path, size_t max_chars,
                       bool may_be_empty) {
    if (!v.is_string()) doc.fail(path, "expected a string, got " + describe_json(v));
    const std::string s = v.get<std::string>();
    if (s.empty() && !may_be_empty) doc.fail(path, "is empty; legal: 1.." + std::to_string(max_chars) + " characters");
    if (s.size() > max_chars)
        doc.fail(path, std::to_string(s.size()) + " characters is too long; legal: at most " +
                           std::to_string(max_chars));
    return s;
}

std::vector<FreeParam> free_field(const JsonDocument& doc, const json& v, const std::string& path) {
    if (!v.is_array()) doc.fail(path, "expected an array of parameter paths, got " + describe_json(v));
    std::vector<FreeParam> out;
    std::set<std::string> seen;
    for (size_t j = 0; j < v.size(); ++j) {
        const std::string at = path + "[" + std::to_string(j) + "]";
        const json& e = v[j];
        if (!e.is_string()) doc.fail(at, "expected a parameter path, got " + describe_json(e));
        const std::string name = e.get<std::string>();
        const auto f = parse_free_path(name);
        if (!f)
            doc.fail(at, describe_json(e) + " is not a parameter; legal: a field of the state file or one "
                                            "component of it, e.g. material.front.diffuse, lights[0].position[3]");
        if (f->param->path == "model.name" || f->param->path == "tutor")
            doc.fail(at, name + " cannot be free (an answer could name any file or tutor); legal: a number, a "
                                "choice or a switch of the state file");
        if (!seen.insert(name).second) doc.fail(at, name + " is named twice");
        out.push_back(*f);
    }
    return out;
}

float pass_field(const JsonDocument& doc, const json& v, const std::string& path) {
    if (!v.is_number()) doc.fail(path, "expected a number, got " + describe_json(v) + "; legal: [0, 255]");
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < 0 || d > 255)
        doc.fail(path, describe_json(v) + " is out of range; legal: [0, 255] (a mean difference in /255)");
    return static_cast<float>(d);
}

// A model a lesson file names by path: relative to the file's folder and never above it, so that
// a lesson and its OBJ files move together. The path becomes one the renderers open (the folder
// joined to it); a model known by name (gltutor models) is left as it is.
void model_beside_lesson(const JsonDocument& doc, Scene& s, const std::string& field, const std::string& folder) {
    const std::string& name = s.model.name;
    if (is_builtin_model(name) || is_classic_model(name)) return;
    namespace fs = std::filesystem;
    const fs::path rel = fs::path(name).lexically_normal();
    const std::string legal = "; legal: a model by name (gltutor models) or an OBJ file in the lesson's folder or "
                              "below it, as a path relative to the lesson file";
    if (rel.is_absolute()) doc.fail(field, json(name).dump() + " is an absolute path" + legal);
    if (rel.empty() || *rel.begin() == "..") doc.fail(field, json(name).dump() + " is above the lesson's folder" + legal);
    s.model.name = (fs::path(folder) / rel).lexically_normal().string();
}

LessonStep step_from(const JsonDocument& doc, const json& node, const std::string& path, const std::string& folder) {
    if (!node.is_object()) doc.fail(path, "expected a step (an object with a title), got " + describe_json(node));
    static const std::set<std::string> known{"title", "text", "state", "target", "free", "pass", "hints"};
    for (auto it = node.begin(); it != node.end(); ++it)
        if (!known.count(it.key()))
            doc.fail(path + "." + it.key(), "unknown field; legal: title, text, state, target, free, pass, hints");
    LessonStep st;
    if (!node.contains("title")) doc.fail(path, "has no title; legal: a step has a \"title\"");
    st.title = text_field(doc, node["title"], path + ".title", kMaxLessonLineChars, false);
    if (node.contains("text")) st.text = text_field(doc, node["text"], path + ".text", kMaxLessonTextChars, true);
    st.state = default_scene(Tutor::LightMaterial);
    if (node.contains("state")) st.state = scene_from_document(doc, node["state"], path + ".state", st.state);
    if (!folder.empty()) model_beside_lesson(doc, st.state, path + ".state.model.name", folder);
    if (node.contains("target")) {
        st.target = scene_from_document(doc, node["target"], path + ".target", st.state, StateBase::OverStart);
        const json& t = node["target"];
        if (!folder.empty() && t.contains("model") && t["model"].is_object() && t["model"].contains("name"))
            model_beside_lesson(doc, *st.target, path + ".target.model.name", folder);
    }
    if (node.contains("free")) st.free = free_field(doc, node["free"], path + ".free");
    if (node.contains("pass")) {
        if (!st.target) doc.fail(path + ".pass", "a step without a target is not scored; legal: pass with a target");
        st.pass = pass_field(doc, node["pass"], path + ".pass");
    }
    if (node.contains("hints")) {
        const json& h = node["hints"];
        if (!h.is_array()) doc.fail(path + ".hints", "expected an array of strings, got " + describe_json(h));
        if (h.size() > static_cast<size_t>(kMaxLessonHints))
            doc.fail(path + ".hints", std::to_string(h.size()) + " hints; legal: at most " + std::to_string(kMaxLessonHints));
        for (size_t j = 0; j < h.size(); ++j)
            st.hints.push_back(text_field(doc, h[j], path + ".hints[" + std::to_string(j) + "]", kMaxLessonLineChars, false));
    }
    if (st.target) {
        if (st.free.empty())
            doc.fail(path + ".free", "an exercise needs free parameters; legal: at least one path, e.g. "
                                     "[\"material.front.diffuse\"]");
        if (*st.target == st.state)
            doc.fail(path + ".target", "equals the state: the exercise would pass untouched; legal: a target that "
                                       "differs in a free parameter");
        const std::string locked = first_locked_difference(
            st.state, *st.target, [&st](const ParamDesc& p, int c) { return st.is_free(p, c); });
        if (!locked.empty())
            doc.fail(path + ".target", locked + " differs from the state but is not free, so no student can reach "
                                                "the target; legal: differ only in the free parameters");
    }
    return st;
}

}  // namespace

Lesson parse_lesson(const std::string& text, const std::string& source, const std::string& folder) {
    if (text.size() > kMaxStateFileBytes)  // the state file's limit, named for this file
        throw LessonError(source + ": " + std::to_string(text.size()) + " bytes is too large for a lesson file; legal: at most " +
                          std::to_string(kMaxStateFileBytes) + " bytes");
    try {
        const JsonDocument doc = parse_json_document(text, source);
        const json& root = doc.root;
        if (!root.is_object() || !root.contains("gltutor_lesson"))
            doc.fail("", "not a gltutor lesson (no \"gltutor_lesson\" field); legal: {\"gltutor_lesson\": 1, "
                         "\"title\": ..., \"steps\": [...]}");
        if (root["gltutor_lesson"] != 1)
            doc.fail("gltutor_lesson", describe_json(root["gltutor_lesson"]) + " is not a version this gltutor reads; legal: 1");
        for (auto it = root.begin(); it != root.end(); ++it)
            if (it.key() != "gltutor_lesson" && it.key() != "title" && it.key() != "steps")
                doc.fail(it.key(), "unknown field; legal: gltutor_lesson, title, steps");
        Lesson lesson;
        lesson.source = source;
        if (!root.contains("title")) doc.fail("", "has no title; legal: a lesson has a \"title\"");
        lesson.title = text_field(doc, root["title"], "title", kMaxLessonLineChars, false);
        if (!root.contains("steps")) doc.fail("", "has no steps; legal: \"steps\": [ at least one step ]");
        const json& steps = root["steps"];
        if (!steps.is_array()) doc.fail("steps", "expected an array of steps, got " + describe_json(steps));
        if (steps.empty() || steps.size() > static_cast<size_t>(kMaxLessonSteps))
            doc.fail("steps", std::to_string(steps.size()) + " steps; legal: 1.." + std::to_string(kMaxLessonSteps));
        for (size_t i = 0; i < steps.size(); ++i)
            lesson.steps.push_back(step_from(doc, steps[i], "steps[" + std::to_string(i) + "]", folder));
        return lesson;
    } catch (const LessonError&) {
        throw;
    } catch (const StateError& e) {
        throw LessonError(e.what());
    }
}

const std::vector<std::string>& builtin_lesson_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& b : builtin_lessons()) n.push_back(b.name);
        return n;
    }();
    return names;
}

std::optional<std::string> builtin_lesson_text(const std::string& name) {
    for (const auto& b : builtin_lessons())
        if (name == b.name) return std::string(b.json);
    return std::nullopt;
}

Lesson load_lesson(const std::string& name_or_path) {
    if (auto text = builtin_lesson_text(name_or_path)) return parse_lesson(*text, name_or_path);
    std::error_code ec;
    if (!std::filesystem::exists(name_or_path, ec)) {
        std::string names;
        for (const auto& n : builtin_lesson_names()) names += (names.empty() ? "" : ", ") + n;
        throw LessonError(name_or_path + ": not a built-in lesson and no such file; legal: " + names +
                          " or a lesson file (JSON)");
    }
    std::string text;
    try {
        text = read_text_file(name_or_path, kMaxStateFileBytes);
    } catch (const std::runtime_error& e) {
        throw LessonError(e.what());
    }
    return parse_lesson(text, name_or_path, lesson_folder(name_or_path));
}

std::string lesson_folder(const std::string& path) {
    const std::string dir = std::filesystem::path(path).parent_path().string();
    return dir.empty() ? "." : dir;
}

}  // namespace gt
