#version 330 core
in vec3 eye_normal;
uniform vec3 light_dir;
out vec4 color;
void main() {
    float d = 0.0;
    for (int i = 0;
         i < 4; // a header over three lines
         ++i)
        d += 0.25 * max(dot(normalize(eye_normal), light_dir), 0.0);
    color = vec4(vec3(d), 1.0);
}
