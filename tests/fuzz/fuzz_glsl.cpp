// fuzz_glsl.cpp: libFuzzer target for the student-GLSL guard (core/shader/glsl_source.h). Any
// input: check_glsl answers with at most one one-line diagnostic; bound_loops (on any input,
// checked or not) only inserts: removing its listed insertions gives the input back byte for
// byte, and no insertion but the appended main() breaks a line, so the line count is the
// input's (plus the two line breaks of that main); when the check passed, every for and while
// of the code was rewritten. parse_glsl_log reads the input as a log. No GL is called.
#include <algorithm>
#include <cstdint>
#include <string>

#include "core/shader/glsl_source.h"
#include "core/shader/glsl_tokens.h"

namespace {

long newlines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

void bound_and_verify(const std::string& text, gt::ShaderStage stage, bool checked) {
    const gt::BoundedGlsl b = gt::bound_loops(text, stage);
    std::string removed;
    std::size_t from = 0;
    long inserted_breaks = 0;
    for (const gt::GlslInsertion& i : b.insertions) {
        if (i.at < from || i.at + i.size > b.text.size()) __builtin_trap();
        removed.append(b.text, from, i.at - from);
        const long breaks = std::count(b.text.begin() + static_cast<long>(i.at),
                                       b.text.begin() + static_cast<long>(i.at + i.size), '\n');
        // Only the appended main() holds line breaks, and it is the last thing.
        if (breaks && (breaks != 2 || i.at + i.size != b.text.size())) __builtin_trap();
        inserted_breaks += breaks;
        from = i.at + i.size;
    }
    removed.append(b.text, from, std::string::npos);
    if (removed != text) __builtin_trap();
    if (newlines(b.text) != newlines(text) + inserted_breaks) __builtin_trap();
    if (b.unbounded_lines.size() > static_cast<std::size_t>(b.loops)) __builtin_trap();
    for (const int line : b.unbounded_lines)
        if (line < 1 || line > newlines(text) + 1) __builtin_trap();
    if (!checked) return;
    // What check_glsl lets through has no loop that bound_loops could not read.
    int keywords = 0;
    for (const gt::GlslToken& t : gt::tokenize_glsl(text).tokens) {
        if (t.kind != gt::GlslTokenKind::Identifier) continue;
        const std::string_view s = gt::token_text(text, t);
        keywords += s == "for" || s == "while";
    }
    if (b.loops != keywords) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const long lines = newlines(text) + 1;
    for (const gt::ShaderStage stage : {gt::ShaderStage::Vertex, gt::ShaderStage::Fragment}) {
        const std::optional<gt::GlslDiagnostic> d = gt::check_glsl(text, stage);
        if (d && (d->message.empty() || d->message.find('\n') != std::string::npos ||
                  d->line < 0 || d->line > lines || d->stage != stage))
            __builtin_trap();
        bound_and_verify(text, stage, !d);
    }
    (void)gt::glsl_dialect(text);
    for (const gt::GlslDiagnostic& d : gt::parse_glsl_log(text, gt::ShaderStage::Vertex))
        if (d.message.find('\n') != std::string::npos || d.line < 0) __builtin_trap();
    return 0;
}
