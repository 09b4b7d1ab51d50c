// headless.cpp: `gltutor render` through an OSMesa context; no display needed.
#include "headless.h"

#include <iostream>

#include "app/cli.h"
#include "core/image.h"
#include "core/mesh.h"
#include "core/offscreen.h"
#include "core/render.h"

namespace gt {

int headless_render(const RenderRequest& rq) {
    OffscreenContext ctx(rq.width, rq.height);
    Renderer renderer;
    try {
        const Mesh& m = renderer.mesh(rq.scene.model);
        for (const auto& w : m.warnings) std::cerr << "gltutor: " << w << "\n";
    } catch (const ModelError& e) {
        std::cerr << "gltutor: error: " << e.what() << "\n";
        return kExitBadInput;
    }
    const Viewport vp{0, 0, rq.width, rq.height};
    if (rq.world)
        renderer.draw_world_view(rq.scene, vp, WorldCamera{});
    else
        renderer.draw_screen_view(rq.scene, vp);
    const Image img = ctx.read_pixels();
    renderer.clear_cache();
    write_png(rq.out, img);  // atomic: no partial file on failure
    return 0;
}

}  // namespace gt
