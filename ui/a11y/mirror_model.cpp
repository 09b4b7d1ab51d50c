// mirror_model.cpp: the accessible mirror as data (see mirror_model.h).
#include "ui/a11y/mirror_model.h"

#include "ui/edit.h"

namespace gt::ui {

namespace {

bool is_colour_field(const std::string &field) {
    for (const char *c : {"ambient", "diffuse", "specular", "emission", "clear_color"})
        if (field == c)
            return true;
    return false;
}

std::string spaced(std::string s) {
    for (char &ch : s)
        if (ch == '_')
            ch = ' ';
    return s;
}

} // namespace

std::string param_words(const ParamDesc &p, int component) {
    // The path's parts as words: lights[0] is "light 0", material.front is "front material".
    std::vector<std::string> parts;
    for (size_t at = 0; at <= p.path.size();) {
        const size_t dot = p.path.find('.', at);
        parts.push_back(p.path.substr(at, dot == std::string::npos ? std::string::npos : dot - at));
        if (dot == std::string::npos)
            break;
        at = dot + 1;
    }
    std::string words;
    for (size_t i = 0; i < parts.size(); ++i) {
        std::string w = parts[i];
        if (const size_t b = w.find('['); b != std::string::npos) {
            std::string base = w.substr(0, b);
            if (!base.empty() && base.back() == 's')
                base.pop_back(); // lights[0]: light 0
            w = base + " " + w.substr(b + 1, w.find(']') - b - 1);
        }
        if (parts[i] == "material" && i + 1 < parts.size()) { // "front material diffuse"
            w = parts[i + 1] + " material";
            ++i;
        }
        if (!words.empty())
            words += ' ';
        words += spaced(w);
    }
    if (p.kind == ParamKind::Float && p.count > 1) {
        static const char *const kColour[] = {"red", "green", "blue", "alpha"};
        static const char *const kAxis[] = {"x", "y", "z", "w"};
        const bool colour = is_colour_field(parts.back());
        if (component >= 0 && component < 4)
            words += std::string(", ") + (colour ? kColour : kAxis)[component];
    }
    return words;
}

std::vector<MirrorItem> code_items(const std::vector<SpanHit> &spans, const Editor &ed) {
    std::vector<MirrorItem> out;
    out.reserve(spans.size());
    for (const SpanHit &h : spans) {
        const ParamDesc *p = h.param_path.empty() ? nullptr : find_param(h.param_path);
        if (!p)
            continue; // printed but not a parameter: nothing to edit
        MirrorItem it;
        it.key = h.param_path + "#" + std::to_string(h.component); // the command window's focus key
        it.group = "Code";
        it.name = param_words(*p, h.component);
        it.text = h.text;
        it.value = param_value(ed.scene(), *p, h.component);
        it.min = p->min;
        it.max = p->max;
        it.step = p->step;
        if (p->kind == ParamKind::Choice) {
            it.role = MirrorRole::Choice;
            it.choices = p->choices;
        } else if (h.is_bool || p->kind == ParamKind::Bool) {
            it.role = MirrorRole::Switch;
            it.checked = it.value != 0;
        }
        const std::optional<std::string> why = ed.locked_reason(*p, h.component);
        it.disabled = why.has_value();
        it.help = why ? *why : p->help + " Legal: " + p->range_text() + ".";
        out.push_back(std::move(it));
    }
    return out;
}

std::vector<MirrorItem> action_items(const ActionContext &c) {
    std::vector<MirrorItem> out;
    for (const Action &a : actions()) {
        if (!in(a.tutors, c.tutor) || !a.run)
            continue;
        // The command window's keyboard walk is what the mirror itself is; a page cannot quit.
        const int id = static_cast<int>(a.id);
        if ((id >= static_cast<int>(Key::FocusNext) && id <= static_cast<int>(Key::Toggle)) ||
            a.id == Key::MenuBar || a.id == Key::Escape || a.id == Key::Quit)
            continue;
        MirrorItem it;
        it.key = "action:" + std::to_string(id);
        it.role = MirrorRole::Button;
        it.group = a.places.empty() ? "Keys" : a.places.front().menu;
        it.name = a.label ? a.label(c) : a.name;
        it.text = in(a.key_in, c.tutor) ? keys_text(a) : "";
        it.disabled = !enabled(a, c);
        it.checkable = static_cast<bool>(a.checked);
        it.checked = a.checked && a.checked(c);
        it.help = a.f1;
        out.push_back(std::move(it));
    }
    return out;
}

std::string describe_canvas(const Shown &s) {
    std::string t = std::string("The ") + tutor_name(s.tutor) + " tutor, " + s.page +
                    " page: the " + s.model +
                    " lit as the code says, in the screen view (what the camera sees) and the "
                    "world view (the eye, "
                    "its frustum and the lights from outside).";
    if (s.lights_on.empty()) {
        t += " No light is on.";
    } else {
        t += s.lights_on.size() == 1 ? " Light on: " : " Lights on: ";
        for (size_t i = 0; i < s.lights_on.size(); ++i)
            t += (i ? ", GL_LIGHT" : "GL_LIGHT") + std::to_string(s.lights_on[i]);
        t += ".";
    }
    if (s.lecture)
        t += " Lecture mode.";
    if (!s.lesson.empty()) {
        t += " Lesson " + s.lesson + ", step " + std::to_string(s.step) + " of " +
             std::to_string(s.steps) + ": " + s.step_title + ".";
        if (s.exercise) {
            t += " An exercise: the screen view compares your picture with the target.";
            if (!s.score.empty())
                t += " Score: " + s.score + ".";
        }
    }
    return t;
}

MirrorDiff diff(const Mirror &before, const Mirror &after) {
    MirrorDiff d;
    d.structure = before.items.size() != after.items.size();
    for (size_t i = 0; !d.structure && i < after.items.size(); ++i)
        d.structure = before.items[i].key != after.items[i].key ||
                      before.items[i].role != after.items[i].role;
    if (!d.structure)
        for (size_t i = 0; i < after.items.size(); ++i)
            if (!(before.items[i] == after.items[i]))
                d.changed.push_back(i);
    d.status = before.text.status != after.text.status;
    d.live = before.text.score != after.text.score || before.text.verdict != after.text.verdict;
    d.canvas = before.text.canvas != after.text.canvas;
    return d;
}

} // namespace gt::ui
