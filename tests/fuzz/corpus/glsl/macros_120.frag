#version 120
/* Macros, a continued #define, and an #ifdef the desktop skips. */
#ifdef GL_ES
precision mediump float;
#endif
#define LIGHTS 2
#define HALF(x) \
    ((x) * 0.5)
varying vec3 eye_normal;
void main() {
    float s = 0.0;
    int i = 0;
    while (i < LIGHTS) { s += HALF(eye_normal.z); ++i; }
    do { s -= 0.1; } while (s > 1.0);
    gl_FragColor = vec4(vec3(s), 1.0);
}
