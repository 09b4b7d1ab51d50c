// Per-pixel lighting, vertex half: the position and normal in eye space.
varying vec3 eye_pos;
varying vec3 eye_normal;
void main() {
    eye_pos = vec3(gl_ModelViewMatrix * gl_Vertex);
    eye_normal = normalize(gl_NormalMatrix * gl_Normal);
    gl_Position = ftransform();
}
