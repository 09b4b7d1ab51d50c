// sweep.h: a labelled contact sheet of one parameter swept across its range, for slides
// (e.g. shininess 1..128 in 8 images), rendered headless on every CPU core.
#pragma once

#include <string>

#include "core/image/image.h"
#include "core/state/scene.h"

namespace gt {

struct SweepRequest {
    Scene base;
    std::string param;   // "material.front.shininess", or one component: "lights[0].position[1]"
    float from = 0, to = 1;
    int steps = 8;       // 1..256 images
    int columns = 4;     // 1..steps
    int cell_width = 256, cell_height = 256;
    bool world = false;  // each cell shows the world-space view instead of the screen view
    int threads = 2;     // one OSMesa context per thread
};

// Checks the request against the parameter table; throws std::invalid_argument with one line
// naming the option and the legal range.
void validate_sweep(const SweepRequest& rq);

// The value of image i.
float sweep_value(const SweepRequest& rq, int i);

// Renders the sheet (needs OSMesa: gltutor-headless and the tests only).
Image render_sweep(const SweepRequest& rq);

}  // namespace gt
