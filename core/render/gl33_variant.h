// gl33_variant.h: the GLSL emulator's per-vertex program specialised to one state: the sources
// with what the state fixes made constants, so that software GL (SwiftShader, the browser's
// WebGL without a GPU), which runs both sides of a branch on a uniform for every vertex and
// pixel, runs only the side taken. The same equation in the same order: the pixels do not
// change (test_gl33.cpp holds the emulator to Mesa's fixed function). Pure string functions;
// the renderer (gl33.cpp) builds and caches the programs.
#pragma once

#include <optional>
#include <string>

#include "core/render/execute.h"

namespace gt {

// Equal keys, equal sources: the lights' range, two-sided lighting, flat shading, and what the
// lights that are on have in common.
int gl33_variant_key(const TracedGlState& st);

struct Gl33VariantSources {
    std::string vertex, fragment;
};
// The per-vertex program's sources (per_pixel already a constant false) for `st`:
//   - the lights' loop over the lights from the first on to the last on;
//   - two_side, flat_shading, lighting, local_viewer, normalize_normals constants;
//   - a spot's cone, attenuation, and the position-or-direction branch made constant when no
//     light that is on needs them (or all need the same side);
//   - only the colours the fragment stage reads passed between the stages (the smooth or the
//     flat ones, the back's only when lit on both sides), the rest plain variables.
// nullopt when the sources are not the emulator's (a test's mutant, say): draw unspecialised.
std::optional<Gl33VariantSources> gl33_variant_sources(std::string vertex, std::string fragment,
                                                       const TracedGlState& st);

}  // namespace gt
