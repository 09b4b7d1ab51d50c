// touch_input.cpp: touches as mouse events (see touch_input.h).
#include "app/web/touch_input.h"

#include <emscripten.h>
#include <imgui.h>

// Listens on the window, ahead of the canvas's own listeners (emscripten's GLFW listens for
// touches on the canvas, and would press the left button where the mouse last was): a touch on
// the canvas goes no further, and the mouse events it stands for are given to the canvas.
EM_JS(void, js_install_touch_input, (), {
    const canvas = Module.canvas;
    if (!canvas || Module.touchInput) return;
    const slop = 8;           // CSS pixels a finger may wander and still tap or long-press
    const long_press_ms = 500;
    let t = null;             // the finger: {id, x0, y0, x, y, pressed, timer, long}
    let pinch = null;         // two fingers: {d, x, y}
    const state = Module.touchInput = {taps : 0, drags : 0, long_presses : 0, pinches : 0};
    const mouse = (type, x, y, button, buttons) => {
        canvas.dispatchEvent(new MouseEvent(type, {clientX : x, clientY : y, button : button, buttons : buttons,
                                                   bubbles : true, cancelable : true, view : window}));
    };
    const finger = (e, id) => {
        for (const f of e.touches)
            if (f.identifier === id) return f;
        for (const f of e.changedTouches)
            if (f.identifier === id) return f;
        return null;
    };
    const spread = (e) => {
        const a = e.touches[0], b = e.touches[1];
        return {d : Math.hypot(a.clientX - b.clientX, a.clientY - b.clientY), x : (a.clientX + b.clientX) / 2,
                y : (a.clientY + b.clientY) / 2};
    };
    const end_finger = () => {
        if (!t) return;
        clearTimeout(t.timer);
        if (t.pressed) mouse('mouseup', t.x, t.y, 0, 0);
        t = null;
    };
    const on = (type, handler) => window.addEventListener(type, (e) => {
        if (e.target !== canvas) return;
        e.preventDefault();
        e.stopPropagation();
        handler(e);
    }, {capture : true, passive : false});
    on('touchstart', (e) => {
        Module.ccall('gltutor_touch_started', null, [], []);
        if (e.touches.length >= 2) {
            end_finger();  // a second finger: the drag so far ends, and the pinch begins
            pinch = spread(e);
            mouse('mousemove', pinch.x, pinch.y, 0, 0);
            ++state.pinches;
            return;
        }
        const f = e.changedTouches[0];
        t = {id : f.identifier, x0 : f.clientX, y0 : f.clientY, x : f.clientX, y : f.clientY, pressed : false, long : false};
        mouse('mousemove', t.x, t.y, 0, 0);  // first over it, as a mouse would be
        t.timer = setTimeout(() => {
            if (!t || t.pressed) return;
            t.long = true;
            ++state.long_presses;
            mouse('mousedown', t.x0, t.y0, 2, 2);
            mouse('mouseup', t.x0, t.y0, 2, 0);
        }, long_press_ms);
    });
    on('touchmove', (e) => {
        if (pinch && e.touches.length >= 2) {
            const now = spread(e);
            if (now.d > 0 && pinch.d > 0) {
                // The world view's distance goes by 0.9 per unit of wheel: the fingers' spread
                // changes it by as much as they moved apart (or together).
                const wheel = Math.log(pinch.d / now.d) / Math.log(0.9);
                canvas.dispatchEvent(new WheelEvent('wheel', {clientX : now.x, clientY : now.y, deltaY : wheel, deltaMode : 0,
                                                              bubbles : true, cancelable : true, view : window}));
            }
            pinch = now;
            return;
        }
        if (!t || t.long) return;
        const f = finger(e, t.id);
        if (!f) return;
        t.x = f.clientX;
        t.y = f.clientY;
        if (!t.pressed) {
            if (Math.hypot(t.x - t.x0, t.y - t.y0) < slop) return;
            clearTimeout(t.timer);
            t.pressed = true;
            ++state.drags;
            mouse('mousedown', t.x0, t.y0, 0, 1);  // pressed where it landed, then moved
        }
        mouse('mousemove', t.x, t.y, 0, 1);
    });
    const lift = (e) => {
        if (pinch) {
            if (e.touches.length < 2) pinch = null;
            return;  // the finger left after a pinch does nothing until it is lifted too
        }
        if (!t || finger(e, t.id) === null) return;
        clearTimeout(t.timer);
        if (!t.pressed && !t.long) {
            ++state.taps;
            mouse('mousedown', t.x0, t.y0, 0, 1);
            mouse('mouseup', t.x0, t.y0, 0, 0);
        }
        end_finger();
    };
    on('touchend', lift);
    on('touchcancel', lift);
});

namespace gt::web {

void install_touch_input() { js_install_touch_input(); }

}  // namespace gt::web

// A finger is less precise than a mouse: every widget (a number, a step mark, a button) takes a
// press a few pixels around it too (ImGui's own allowance for touch). Set on each touch, as a
// theme change (lecture mode) sets the style afresh.
extern "C" EMSCRIPTEN_KEEPALIVE void gltutor_touch_started() { ImGui::GetStyle().TouchExtraPadding = ImVec2(3, 3); }
