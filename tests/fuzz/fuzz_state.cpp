// fuzz_state.cpp: libFuzzer target for the state and session loaders. Any input must either
// parse into a legal scene or throw StateError with one line; nothing else.
#include <cmath>
#include <cstdint>
#include <string>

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
    return 0;
}
