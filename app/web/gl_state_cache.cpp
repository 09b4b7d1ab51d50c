// gl_state_cache.cpp: see gl_state_cache.h.
//
// ImGui's OpenGL 3 backend saves the GL state it changes and puts it back after drawing: 13
// glGetIntegerv a frame. On WebGL most of them (the scissor box, the blend functions and
// equations) are not known to the page's side of the context: each is a round trip to the
// GPU process that first runs everything queued before it (1.6 ms of a drag move's 28 here,
// the page waiting). The context's setters of those values are wrapped to remember what was
// set, and getParameter answers from that when it can. A value set with arguments the
// wrapper does not know to be valid is forgotten (GL might have refused it), and a lost
// context forgets everything: the next query asks the GPU process again.
#include "app/web/gl_state_cache.h"

#include <emscripten.h>

namespace {

EM_JS(void, js_cache_gl_state_queries, (), {
    const gl = typeof GLctx != 'undefined' ? GLctx : null;
    if (!gl || gl.gltutorStateCache) return;
    const known = new Map();  // parameter -> value, as getParameter returns it
    gl.gltutorStateCache = known;
    const rect = (p, x, y, w, h) => {
        const ok = [x, y, w, h].every(Number.isInteger) && w >= 0 && h >= 0 && w <= 4096 && h <= 4096;
        if (ok) known.set(p, Int32Array.of(x, y, w, h)); else known.delete(p);
    };
    const factors = new Set([gl.ZERO, gl.ONE, gl.SRC_COLOR, gl.ONE_MINUS_SRC_COLOR, gl.DST_COLOR,
                             gl.ONE_MINUS_DST_COLOR, gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.DST_ALPHA,
                             gl.ONE_MINUS_DST_ALPHA]);
    const equations = new Set([gl.FUNC_ADD, gl.FUNC_SUBTRACT, gl.FUNC_REVERSE_SUBTRACT, gl.MIN, gl.MAX]);
    const blend = (srgb, drgb, salpha, dalpha) => {
        const ps = [gl.BLEND_SRC_RGB, gl.BLEND_DST_RGB, gl.BLEND_SRC_ALPHA, gl.BLEND_DST_ALPHA];
        const vs = [srgb, drgb, salpha, dalpha];
        const ok = vs.every((v) => factors.has(v));
        ps.forEach((p, i) => (ok ? known.set(p, vs[i]) : known.delete(p)));
    };
    const equation = (rgb, alpha) => {
        const ok = equations.has(rgb) && equations.has(alpha);
        [[gl.BLEND_EQUATION_RGB, rgb], [gl.BLEND_EQUATION_ALPHA, alpha]].forEach(
            ([p, v]) => (ok ? known.set(p, v) : known.delete(p)));
    };
    const after = (name, remember) => {
        const set = gl[name].bind(gl);
        gl[name] = (...a) => {
            set(...a);
            remember(...a);
        };
    };
    after('viewport', (x, y, w, h) => rect(gl.VIEWPORT, x, y, w, h));
    after('scissor', (x, y, w, h) => rect(gl.SCISSOR_BOX, x, y, w, h));
    after('blendFunc', (s, d) => blend(s, d, s, d));
    after('blendFuncSeparate', blend);
    after('blendEquation', (e) => equation(e, e));
    after('blendEquationSeparate', equation);
    const cached = new Set([gl.VIEWPORT, gl.SCISSOR_BOX, gl.BLEND_SRC_RGB, gl.BLEND_DST_RGB, gl.BLEND_SRC_ALPHA,
                            gl.BLEND_DST_ALPHA, gl.BLEND_EQUATION_RGB, gl.BLEND_EQUATION_ALPHA]);
    const get = gl.getParameter.bind(gl);
    const copy = (v) => (v instanceof Int32Array ? Int32Array.from(v) : v);
    gl.getParameter = (p) => {
        if (known.has(p)) return copy(known.get(p));
        const v = get(p);
        if (cached.has(p) && v !== null) known.set(p, copy(v));
        return v;
    };
    gl.canvas.addEventListener('webglcontextlost', () => known.clear());
});

}  // namespace

namespace gt {

void cache_gl_state_queries() { js_cache_gl_state_queries(); }

}  // namespace gt
