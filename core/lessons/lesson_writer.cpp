// lesson_writer.cpp: see lesson_writer.h.
#include "core/lessons/lesson_writer.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/models/mesh.h"
#include "core/state/lesson_draft_json.h"
#include "core/state/state_json_parts.h"

namespace gt {

using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

// `v` in the state file's layout, each line after the first indented by `pad` spaces.
std::string indented(const json& v, size_t pad) {
    const std::string text = state_json_parts::write_json(v);
    std::string out;
    for (char ch : text) {
        out += ch;
        if (ch == '\n') out.append(pad, ' ');
    }
    return out;
}

// The model of `s` as the lesson file names it: a name as it is, an OBJ file relative to `folder`.
void model_relative_to(Scene& s, const fs::path& folder, const std::string& where) {
    const std::string& name = s.model.name;
    if (is_builtin_model(name) || is_classic_model(name)) return;
    std::error_code ec;
    const fs::path file = fs::absolute(name, ec).lexically_normal();
    const fs::path rel = file.lexically_relative(folder);
    if (ec || rel.empty() || *rel.begin() == "..")
        throw LessonError(where + ": the model " + json(name).dump() + " is not in the lesson's folder " +
                          folder.string() + "; legal: a model by name (gltutor models) or an OBJ file in that folder "
                          "or below it (copy it there)");
    s.model.name = rel.string();
}

}  // namespace

std::string lesson_text(const LessonDraft& d, const std::string& lesson_path) {
    std::error_code ec;
    const fs::path folder = fs::absolute(lesson_folder(lesson_path), ec).lexically_normal();
    // The fields in the order a person reads them (JSON objects have none).
    static const char* const kOrder[] = {"title", "text", "state", "target", "free", "pass", "hints"};
    std::string out = "{\n  \"gltutor_lesson\": 1,\n  \"title\": " + json(d.title).dump() + ",\n  \"steps\": [";
    for (size_t i = 0; i < d.steps.size(); ++i) {
        DraftStep st = d.steps[i];
        const std::string where = lesson_path + ": step " + std::to_string(i + 1);
        // A target shares its start's model unless it names another.
        const bool same_model = st.target && st.target->model.name == st.state.model.name;
        model_relative_to(st.state, folder, where);
        if (st.target) {
            if (same_model) st.target->model.name = st.state.model.name;
            else model_relative_to(*st.target, folder, where + " (its target)");
        }
        const json node = draft_step_json(st);
        out += std::string(i ? "," : "") + "\n    {";
        bool first = true;
        for (const char* k : kOrder) {
            if (!node.contains(k)) continue;
            out += std::string(first ? "" : ",") + "\n      " + json(k).dump() + ": " + indented(node[k], 6);
            first = false;
        }
        out += "\n    }";
    }
    out += d.steps.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

Lesson save_lesson(const LessonDraft& d, const std::string& path) {
    const std::string text = lesson_text(d, path);
    Lesson back = parse_lesson(text, path, lesson_folder(path));  // as `lesson show` reads it
    write_file_atomic(path, text);
    return back;
}

LessonStep lesson_step_of(const DraftStep& s) {
    LessonStep st;
    st.title = s.title;
    st.text = s.text;
    st.state = s.state;
    st.target = s.target;
    for (const std::string& p : s.free)
        if (auto f = parse_free_path(p)) st.free.push_back(*f);
    st.pass = s.pass;
    st.hints = s.hints;
    return st;
}

Lesson lesson_of(const LessonDraft& d) {
    Lesson l;
    l.title = d.title;
    l.source = d.path.empty() ? "lesson being written" : d.path;
    for (const DraftStep& s : d.steps) l.steps.push_back(lesson_step_of(s));
    return l;
}

LessonDraft draft_of(const Lesson& l, const std::string& path) {
    LessonDraft d;
    d.title = l.title;
    d.path = path;
    for (const LessonStep& s : l.steps) {
        DraftStep st;
        st.title = s.title;
        st.text = s.text;
        st.state = s.state;
        st.target = s.target;
        for (const FreeParam& f : s.free) st.free.push_back(f.path);
        st.pass = s.pass;
        st.hints = s.hints;
        d.steps.push_back(std::move(st));
    }
    return d;
}

}  // namespace gt
