// glsl_translate.cpp: the lecture's dialect made GLSL ES 3.00 or GLSL 3.30 core
// (glsl_translate.h), over the tokens of glsl_tokens.h: one pass over the tokens finds what to
// rename and what to declare, one over the text writes the result. Text only; no GL.
#include "core/shader/glsl_translate.h"

#include <algorithm>
#include <array>
#include <set>
#include <string_view>

#include "core/shader/glsl_tokens.h"
#include "core/state/scene.h"

namespace gt {

namespace {

using Kind = GlslTokenKind;

constexpr unsigned kVertex = 1, kFragment = 2, kBoth = 3;
static_assert(kMaxLights == 8, "the declarations below size the light arrays 8");

// What gltutor declares, in the order it is declared (what another entry needs comes first).
struct Decl {
    std::string_view name;
    unsigned stages;
    std::array<std::string_view, 2> needs;
    std::string_view text;
};

// The compatibility built-ins as GL 2.1 defines them (GLSL 1.20, section 7.5), without textures.
constexpr Decl kDecls[] = {
    {"gltutor_LightSourceParameters", kBoth, {},
     "struct gltutor_LightSourceParameters { vec4 ambient; vec4 diffuse; vec4 specular; vec4 position; "
     "vec4 halfVector; vec3 spotDirection; float spotExponent; float spotCutoff; float spotCosCutoff; "
     "float constantAttenuation; float linearAttenuation; float quadraticAttenuation; };"},
    {"gltutor_MaterialParameters", kBoth, {},
     "struct gltutor_MaterialParameters { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; "
     "float shininess; };"},
    {"gltutor_LightModelParameters", kBoth, {}, "struct gltutor_LightModelParameters { vec4 ambient; };"},
    {"gltutor_LightModelProducts", kBoth, {}, "struct gltutor_LightModelProducts { vec4 sceneColor; };"},
    {"gltutor_LightProducts", kBoth, {},
     "struct gltutor_LightProducts { vec4 ambient; vec4 diffuse; vec4 specular; };"},
    {"gltutor_LightSource", kBoth, {"gltutor_LightSourceParameters"},
     "uniform gltutor_LightSourceParameters gltutor_LightSource[8];"},
    {"gltutor_FrontMaterial", kBoth, {"gltutor_MaterialParameters"},
     "uniform gltutor_MaterialParameters gltutor_FrontMaterial;"},
    {"gltutor_BackMaterial", kBoth, {"gltutor_MaterialParameters"},
     "uniform gltutor_MaterialParameters gltutor_BackMaterial;"},
    {"gltutor_LightModel", kBoth, {"gltutor_LightModelParameters"},
     "uniform gltutor_LightModelParameters gltutor_LightModel;"},
    {"gltutor_FrontLightModelProduct", kBoth, {"gltutor_LightModelProducts"},
     "uniform gltutor_LightModelProducts gltutor_FrontLightModelProduct;"},
    {"gltutor_BackLightModelProduct", kBoth, {"gltutor_LightModelProducts"},
     "uniform gltutor_LightModelProducts gltutor_BackLightModelProduct;"},
    {"gltutor_FrontLightProduct", kBoth, {"gltutor_LightProducts"},
     "uniform gltutor_LightProducts gltutor_FrontLightProduct[8];"},
    {"gltutor_BackLightProduct", kBoth, {"gltutor_LightProducts"},
     "uniform gltutor_LightProducts gltutor_BackLightProduct[8];"},
    {"gltutor_ModelViewMatrix", kBoth, {}, "uniform mat4 gltutor_ModelViewMatrix;"},
    {"gltutor_ProjectionMatrix", kBoth, {}, "uniform mat4 gltutor_ProjectionMatrix;"},
    {"gltutor_ModelViewProjectionMatrix", kBoth, {}, "uniform mat4 gltutor_ModelViewProjectionMatrix;"},
    {"gltutor_ModelViewMatrixInverse", kBoth, {}, "uniform mat4 gltutor_ModelViewMatrixInverse;"},
    {"gltutor_ProjectionMatrixInverse", kBoth, {}, "uniform mat4 gltutor_ProjectionMatrixInverse;"},
    {"gltutor_ModelViewProjectionMatrixInverse", kBoth, {}, "uniform mat4 gltutor_ModelViewProjectionMatrixInverse;"},
    {"gltutor_ModelViewMatrixTranspose", kBoth, {}, "uniform mat4 gltutor_ModelViewMatrixTranspose;"},
    {"gltutor_ProjectionMatrixTranspose", kBoth, {}, "uniform mat4 gltutor_ProjectionMatrixTranspose;"},
    {"gltutor_ModelViewProjectionMatrixTranspose", kBoth, {},
     "uniform mat4 gltutor_ModelViewProjectionMatrixTranspose;"},
    {"gltutor_ModelViewMatrixInverseTranspose", kBoth, {}, "uniform mat4 gltutor_ModelViewMatrixInverseTranspose;"},
    {"gltutor_ProjectionMatrixInverseTranspose", kBoth, {}, "uniform mat4 gltutor_ProjectionMatrixInverseTranspose;"},
    {"gltutor_ModelViewProjectionMatrixInverseTranspose", kBoth, {},
     "uniform mat4 gltutor_ModelViewProjectionMatrixInverseTranspose;"},
    {"gltutor_NormalMatrix", kBoth, {}, "uniform mat3 gltutor_NormalMatrix;"},
    {"gltutor_MaxLights", kBoth, {}, "const int gltutor_MaxLights = 8;"},
    // The emulator's vertex buffers: positions at location 0, normals at 1 (w = 1 is GL's).
    {"gltutor_Vertex", kVertex, {}, "layout(location = 0) in vec4 gltutor_Vertex;"},
    {"gltutor_Normal", kVertex, {}, "layout(location = 1) in vec3 gltutor_Normal;"},
    {"gltutor_Color", kVertex, {}, "uniform vec4 gltutor_Color;"},  // the current colour: no colour array
    {"gltutor_ftransform", kVertex, {"gltutor_ModelViewProjectionMatrix", "gltutor_Vertex"},
     "vec4 gltutor_ftransform() { return gltutor_ModelViewProjectionMatrix * gltutor_Vertex; }"},
    // What the student writes to gl_FrontColor goes out clamped to [0, 1], as a compatibility
    // context clamps it (GL_CLAMP_VERTEX_COLOR) before it is interpolated: see kVertexMain.
    // And twice: interpolated, and flat for glShadeModel(GL_FLAT), which a compatibility context
    // applies to the colours (the last vertex's, as flat outputs take it).
    {"gltutor_FrontColorWritten", kVertex, {},
     "vec4 gltutor_FrontColorWritten; out vec4 gltutor_FrontColor; flat out vec4 gltutor_FrontColorFlat;"},
    {"gltutor_BackColorWritten", kVertex, {}, "vec4 gltutor_BackColorWritten; out vec4 gltutor_BackColor;"},
    // gl_Color of the fragment stage: the front colour (gltutor sets no two-sided vertex program).
    {"gltutor_FrontColorIn", kFragment, {},
     "in vec4 gltutor_FrontColor; flat in vec4 gltutor_FrontColorFlat; uniform bool gltutor_ShadeFlat; "
     "vec4 gltutor_FrontColorIn() { return gltutor_ShadeFlat ? gltutor_FrontColorFlat : gltutor_FrontColor; }"},
    {"gltutor_FragColor", kFragment, {}, "out vec4 gltutor_FragColor;"},
    {"gltutor_FragData", kFragment, {}, "out vec4 gltutor_FragData[gl_MaxDrawBuffers];"},
};

// The student's word and what it becomes, in the stages where it is a built-in.
struct Rename {
    std::string_view from, to;
    unsigned stages;
};

constexpr Rename kBuiltins[] = {
    {"gl_LightSource", "gltutor_LightSource", kBoth},
    {"gl_LightSourceParameters", "gltutor_LightSourceParameters", kBoth},
    {"gl_FrontMaterial", "gltutor_FrontMaterial", kBoth},
    {"gl_BackMaterial", "gltutor_BackMaterial", kBoth},
    {"gl_MaterialParameters", "gltutor_MaterialParameters", kBoth},
    {"gl_LightModel", "gltutor_LightModel", kBoth},
    {"gl_LightModelParameters", "gltutor_LightModelParameters", kBoth},
    {"gl_FrontLightModelProduct", "gltutor_FrontLightModelProduct", kBoth},
    {"gl_BackLightModelProduct", "gltutor_BackLightModelProduct", kBoth},
    {"gl_LightModelProducts", "gltutor_LightModelProducts", kBoth},
    {"gl_FrontLightProduct", "gltutor_FrontLightProduct", kBoth},
    {"gl_BackLightProduct", "gltutor_BackLightProduct", kBoth},
    {"gl_LightProducts", "gltutor_LightProducts", kBoth},
    {"gl_ModelViewMatrix", "gltutor_ModelViewMatrix", kBoth},
    {"gl_ProjectionMatrix", "gltutor_ProjectionMatrix", kBoth},
    {"gl_ModelViewProjectionMatrix", "gltutor_ModelViewProjectionMatrix", kBoth},
    {"gl_ModelViewMatrixInverse", "gltutor_ModelViewMatrixInverse", kBoth},
    {"gl_ProjectionMatrixInverse", "gltutor_ProjectionMatrixInverse", kBoth},
    {"gl_ModelViewProjectionMatrixInverse", "gltutor_ModelViewProjectionMatrixInverse", kBoth},
    {"gl_ModelViewMatrixTranspose", "gltutor_ModelViewMatrixTranspose", kBoth},
    {"gl_ProjectionMatrixTranspose", "gltutor_ProjectionMatrixTranspose", kBoth},
    {"gl_ModelViewProjectionMatrixTranspose", "gltutor_ModelViewProjectionMatrixTranspose", kBoth},
    {"gl_ModelViewMatrixInverseTranspose", "gltutor_ModelViewMatrixInverseTranspose", kBoth},
    {"gl_ProjectionMatrixInverseTranspose", "gltutor_ProjectionMatrixInverseTranspose", kBoth},
    {"gl_ModelViewProjectionMatrixInverseTranspose", "gltutor_ModelViewProjectionMatrixInverseTranspose", kBoth},
    {"gl_NormalMatrix", "gltutor_NormalMatrix", kBoth},
    {"gl_MaxLights", "gltutor_MaxLights", kBoth},
    {"gl_Vertex", "gltutor_Vertex", kVertex},
    {"gl_Normal", "gltutor_Normal", kVertex},
    {"gl_Color", "gltutor_Color", kVertex},
    {"ftransform", "gltutor_ftransform", kVertex},
    {"gl_FrontColor", "gltutor_FrontColorWritten", kVertex},
    {"gl_BackColor", "gltutor_BackColorWritten", kVertex},
    {"gl_Color", "gltutor_FrontColorIn", kFragment},  // a call: see kCalls
    {"gl_FragColor", "gltutor_FragColor", kFragment},
    {"gl_FragData", "gltutor_FragData", kFragment},
    // GLSL 1.30's names for the stages' interfaces (GLSL ES 3.00 has no varying nor attribute).
    {"attribute", "in", kVertex},
    {"varying", "out", kVertex},
    {"varying", "in", kFragment},
    // Undefined on the desktop, predefined (and not to be #undef'd) in GLSL ES: a lecture's
    // "#ifdef GL_ES / precision mediump float; / #endif" then reads as the desktop reads it.
    {"GL_ES", "gltutor_GL_ES", kBoth},
};

// The gl_ names GLSL ES 3.00 and GLSL 3.30 have as they are.
constexpr std::string_view kKept[] = {
    "gl_Position", "gl_PointSize", "gl_FragCoord", "gl_FrontFacing", "gl_PointCoord", "gl_FragDepth",
    "gl_VertexID", "gl_InstanceID", "gl_DepthRange", "gl_DepthRangeParameters", "gl_MaxVertexAttribs",
    "gl_MaxVertexUniformVectors", "gl_MaxVertexOutputVectors", "gl_MaxFragmentInputVectors",
    "gl_MaxVertexTextureImageUnits", "gl_MaxCombinedTextureImageUnits", "gl_MaxTextureImageUnits",
    "gl_MaxFragmentUniformVectors", "gl_MaxDrawBuffers", "gl_MinProgramTexelOffset", "gl_MaxProgramTexelOffset",
};

// Words GLSL ES 3.00 or GLSL 3.30 reserve (keywords, words kept for the future, built-in
// functions a shader may not redefine there) that GLSL 1.20 leaves to the student.
constexpr std::string_view kTargetWords[] = {
    "layout", "flat", "smooth", "noperspective", "sample", "patch", "subroutine", "uint", "uvec2", "uvec3",
    "uvec4", "coherent", "restrict", "readonly", "writeonly", "resource", "atomic_uint", "common", "partition",
    "active", "superp", "filter", "row_major", "samplerCubeShadow", "sampler2DArray", "sampler2DArrayShadow",
    "isampler2D", "isampler3D", "isamplerCube", "isampler2DArray", "usampler2D", "usampler3D", "usamplerCube",
    "usampler2DArray", "sampler1DArray", "sampler1DArrayShadow", "isampler1D", "isampler1DArray", "usampler1D",
    "usampler1DArray", "isampler2DRect", "usampler2DRect", "samplerBuffer", "isamplerBuffer", "usamplerBuffer",
    "sampler2DMS", "isampler2DMS", "usampler2DMS", "sampler2DMSArray", "isampler2DMSArray", "usampler2DMSArray",
    "image1D", "image2D", "image3D", "imageCube", "iimage1D", "iimage2D", "iimage3D", "iimageCube", "uimage1D",
    "uimage2D", "uimage3D", "uimageCube", "image1DArray", "image2DArray", "iimage1DArray", "iimage2DArray",
    "uimage1DArray", "uimage2DArray", "imageBuffer", "iimageBuffer", "uimageBuffer",
    "determinant", "inverse", "round", "roundEven", "trunc", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh",
    "isnan", "isinf", "modf", "floatBitsToInt", "floatBitsToUint", "intBitsToFloat", "uintBitsToFloat",
    "packSnorm2x16", "unpackSnorm2x16", "packUnorm2x16", "unpackUnorm2x16", "packHalf2x16", "unpackHalf2x16",
    "texture", "textureSize", "textureProj", "textureLod", "textureOffset", "texelFetch", "texelFetchOffset",
    "textureProjOffset", "textureLodOffset", "textureProjLod", "textureProjLodOffset", "textureGrad",
    "textureGradOffset", "textureProjGrad", "textureProjGradOffset",
};
// ... and those GLSL 1.20 has taken itself (keywords, reserved words, built-in functions), which
// GLSL 1.10 leaves to the student.
constexpr std::string_view kTargetWords110[] = {
    "centroid", "invariant", "lowp", "mediump", "highp", "precision", "transpose", "outerProduct",
};

constexpr std::string_view kWordPrefix = "gltutor_id_";
// Renames that are calls of a function gltutor declares (gl_Color reads as gltutor_FrontColorIn()).
constexpr std::string_view kCalls[] = {"gltutor_FrontColorIn"};
// A vertex stage that writes gl_FrontColor or gl_BackColor: its main is renamed, and a main()
// appended after its last line, behind a line break of its own (no student line moves), calls
// it and clamps the colours on their way out.
constexpr std::string_view kVertexMain = "gltutor_vertex_main";

template <typename List>
bool listed(const List& list, std::string_view word) {
    return std::find(std::begin(list), std::end(list), word) != std::end(list);
}

unsigned stage_bit(ShaderStage s) { return s == ShaderStage::Vertex ? kVertex : kFragment; }

struct Edit {
    std::size_t begin = 0, end = 0;
    std::string text;
};

// The #version line, when the text starts with one (comments may come first), and its number.
const GlslToken* version_line(std::string_view src, const std::vector<GlslToken>& tokens, std::string* number) {
    for (const GlslToken& t : tokens) {
        if (t.kind == Kind::Comment) continue;
        if (t.kind != Kind::Directive) return nullptr;
        const GlslDirective d = read_directive(src, t);
        if (d.name() != "version") return nullptr;
        for (std::size_t i = 2; i < d.tokens.size(); ++i)
            if (d.tokens[i].kind != Kind::Comment) {
                *number = std::string(d.spelling(d.tokens[i]));
                break;
            }
        return &t;
    }
    return nullptr;
}

class Translator {
public:
    Translator(std::string_view src, ShaderStage stage, bool v110) : src_(src), stage_(stage_bit(stage)), v110_(v110) {}

    // A word of the text at [begin, begin + word.size()): renamed when it is to be, else checked.
    void word(std::string_view w, std::size_t begin, int line, bool code) {
        std::string to;
        for (const Rename& r : kBuiltins)
            if (r.from == w && (r.stages & stage_)) to = std::string(r.to);
        if (to.empty() && (listed(kTargetWords, w) || (v110_ && listed(kTargetWords110, w))))
            to = std::string(kWordPrefix) + std::string(w);
        if (!to.empty()) {
            edits.push_back({begin, begin + w.size(), listed(kCalls, to) ? to + "()" : to});
            if (used.insert(to).second && to.starts_with("gltutor_")) renamed.emplace_back(to, std::string(w));
            return;
        }
        if (code && w.starts_with("gl_") && !listed(kKept, w) && reported_.insert(std::string(w)).second)
            unsupported.push_back({stage_ == kVertex ? ShaderStage::Vertex : ShaderStage::Fragment, line,
                                   unsupported_message(w)});
    }

    std::string declarations() const {
        std::set<std::string_view> needed;
        for (const Decl& d : kDecls)
            if ((d.stages & stage_) && used.count(std::string(d.name))) {
                needed.insert(d.name);
                for (std::string_view n : d.needs)
                    if (!n.empty()) needed.insert(n);
            }
        std::string out;
        for (const Decl& d : kDecls)
            if ((d.stages & stage_) && needed.count(d.name)) {
                if (!out.empty()) out += ' ';
                out += d.text;
            }
        return out;
    }

    std::vector<Edit> edits;
    std::set<std::string> used;
    std::vector<std::pair<std::string, std::string>> renamed;
    std::vector<GlslDiagnostic> unsupported;

private:
    std::string unsupported_message(std::string_view w) const {
        for (const Rename& r : kBuiltins)
            if (r.from == w)
                return std::string(w) + " is a " + (r.stages == kVertex ? "vertex" : "fragment") +
                       " shader's built-in, not this stage's";
        return std::string(w) +
               ": gltutor's emulator provides the lecture's lighting built-ins only (no textures, fog or "
               "clip planes)";
    }
    std::string_view src_;
    unsigned stage_;
    bool v110_;
    std::set<std::string> reported_;
};

int lines_between(std::string_view s, std::size_t from, std::size_t to) {
    return static_cast<int>(std::count(s.begin() + static_cast<std::ptrdiff_t>(from),
                                       s.begin() + static_cast<std::ptrdiff_t>(to), '\n'));
}

bool ident_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// The student's word for a name gltutor put in the text (a driver may name one it only
// declared, such as a struct type); any other name as it is (bound_loops' gltutor_loop, ...).
std::string student_spelling(const std::string& name, ShaderStage stage, const TranslatedGlsl& t) {
    for (const auto& [to, from] : t.renamed)
        if (to == name) return from;
    for (const Rename& r : kBuiltins)
        if (r.to == name && (r.stages & stage_bit(stage))) return std::string(r.from);
    if (name.starts_with(kWordPrefix)) return name.substr(kWordPrefix.size());
    return name;
}

}  // namespace

TranslatedGlsl translate_glsl(const std::string& src, ShaderStage stage, GlslTarget target) {
    const std::vector<GlslToken> tokens = tokenize_glsl(src).tokens;
    std::string number;
    const GlslToken* version = version_line(src, tokens, &number);
    Translator tr(src, stage, number.empty() || number == "110");
    if (version) tr.edits.push_back({version->begin, version->end, ""});
    std::vector<std::size_t> mains;  // main at file scope
    if (number != "330") {  // the lecture's dialect; a 3.30 text names the emulator's own uniforms
        int depth = 0;
        for (const GlslToken& t : tokens) {
            if (t.kind == Kind::Punct && (src[t.begin] == '{' || src[t.begin] == '}'))
                depth += src[t.begin] == '{' ? 1 : -1;
            if (t.kind == Kind::Identifier) {
                if (depth == 0 && token_text(src, t) == "main") mains.push_back(t.begin);
                tr.word(token_text(src, t), t.begin, t.line, true);
            } else if (t.kind == Kind::Directive && &t != version) {
                // Only where the preprocessor reads names as code: a macro's body, a condition.
                const GlslDirective d = read_directive(src, t);
                const std::string_view name = d.name();
                if (name != "define" && name != "undef" && name != "if" && name != "ifdef" && name != "ifndef" &&
                    name != "elif")
                    continue;
                for (std::size_t i = 2; i < d.tokens.size(); ++i) {
                    const GlslToken& dt = d.tokens[i];
                    if (dt.kind != Kind::Identifier) continue;
                    const std::size_t at = d.origin[dt.begin];
                    // A name split by a line continuation is left as it is (no rename can split it).
                    if (d.origin[dt.end - 1] - at != dt.end - 1 - dt.begin) continue;
                    tr.word(d.spelling(dt), at, t.line + lines_between(src, t.begin, at), false);
                }
            }
        }
    }
    const bool front = tr.used.count("gltutor_FrontColorWritten") > 0;
    const bool back = tr.used.count("gltutor_BackColorWritten") > 0;
    std::string colours_main;
    if (stage == ShaderStage::Vertex && (front || back)) {
        for (const std::size_t at : mains) tr.edits.push_back({at, at + 4, std::string(kVertexMain)});
        tr.renamed.emplace_back(std::string(kVertexMain), "main");
        colours_main = (src.empty() || src.back() != '\n' ? "\n" : "") + std::string("void main() { ") +
                       std::string(kVertexMain) + "();";
        if (front)
            colours_main += " gltutor_FrontColor = clamp(gltutor_FrontColorWritten, 0.0, 1.0);"
                            " gltutor_FrontColorFlat = gltutor_FrontColor;";
        if (back) colours_main += " gltutor_BackColor = clamp(gltutor_BackColorWritten, 0.0, 1.0);";
        colours_main += " }\n";
    }
    std::sort(tr.edits.begin(), tr.edits.end(), [](const Edit& a, const Edit& b) { return a.begin < b.begin; });

    TranslatedGlsl out;
    out.lines_added = 2;
    out.text = target == GlslTarget::Es300 ? "#version 300 es\n" : "#version 330 core\n";
    // The one line of everything gltutor adds (a #version must stand alone on the line before).
    std::string line = target == GlslTarget::Es300 ? "precision highp float; precision highp int;" : "";
    const std::string decls = tr.declarations();
    if (!decls.empty()) line += (line.empty() ? "" : " ") + decls;
    out.text += line + "\n";
    std::size_t from = 0;
    for (const Edit& e : tr.edits) {
        out.text.append(src, from, e.begin - from);
        out.text += e.text;
        from = e.end;
    }
    out.text.append(src, from, std::string::npos);
    out.text += colours_main;
    out.renamed = std::move(tr.renamed);
    out.unsupported = std::move(tr.unsupported);
    return out;
}

GlslDiagnostic student_diagnostic(const GlslDiagnostic& driver, const TranslatedGlsl& t) {
    GlslDiagnostic d = driver;
    d.line = driver.line > t.lines_added ? driver.line - t.lines_added : 0;
    std::string message;
    const std::string& m = driver.message;
    for (std::size_t i = 0; i < m.size();) {
        const std::size_t at = m.find("gltutor_", i);
        if (at == std::string::npos || (at > 0 && ident_char(m[at - 1]))) {
            const std::size_t stop = at == std::string::npos ? m.size() : at + 1;
            message.append(m, i, stop - i);
            i = stop;
            continue;
        }
        std::size_t end = at;
        while (end < m.size() && ident_char(m[end])) ++end;
        const std::string name = m.substr(at, end - at);
        message.append(m, i, at - i);
        message += student_spelling(name, d.stage, t);
        i = end;
    }
    d.message = std::move(message);
    return d;
}

}  // namespace gt
