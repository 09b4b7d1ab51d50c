// fuzz_state.cpp: libFuzzer target for the state, session, lesson and answers loaders. Any input
// must either parse into a legal scene (or lesson) or throw StateError with one line; nothing else.
#include <cmath>
#include <cstdint>
#include <string>

#include "core/lessons/answers.h"
#include "core/lessons/lesson.h"
#include "core/state/params.h"
#include "core/state/state_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const gt::Scene s = gt::scene_from_json(text, "fuzz.json", gt::Tutor::LightMaterial);
        for (const auto& p : gt::param_table()) {
            if (p.kind != gt::ParamKind::Float) continue;
            for (int c = 0; c < p.count; ++c)
                if (!p.in_range(p.floats_of(s)[c])) __builtin_trap();
        }
        // What loads must save and load back to the same scene.
        if (!(gt::scene_from_json(gt::scene_to_json(s), "again.json", s.tutor) == s)) __builtin_trap();
    } catch (const gt::StateError& e) {
        if (std::string(e.what()).find('\n') != std::string::npos) __builtin_trap();
    }
    try {
        (void)gt::session_from_json(text, "fuzz-session.json");
    } catch (const gt::StateError&) {
    }
    // A lesson reads into steps whose targets differ from their starts only where they are free;
    // answers read against the built-in lesson.
    try {
        const gt::Lesson l = gt::parse_lesson(text, "fuzz-lesson.json");
        for (const auto& st : l.steps)
            if (st.target && !(st.apply_free(*st.target) == *st.target)) __builtin_trap();
    } catch (const gt::StateError& e) {
        if (std::string(e.what()).find('\n') != std::string::npos) __builtin_trap();
    }
    static const gt::Lesson lecture = gt::load_lesson("lecture11");
    try {
        (void)gt::parse_answers(text, "fuzz-answers.json", lecture);
    } catch (const gt::StateError& e) {
        if (std::string(e.what()).find('\n') != std::string::npos) __builtin_trap();
    }
    return 0;
}
