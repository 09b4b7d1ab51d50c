#version 120
#extension GL_EXT_gpu_shader4 : enable
#define SPIN for (;;) {}
float gltutor_loop_count;
void main() { SPIN gl_FragColor = vec4((((1.0)))); }
