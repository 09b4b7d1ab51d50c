// Every light, summed per pixel.
varying vec3 eye_pos;
varying vec3 eye_normal;
void main() {
    vec3 n = normalize(eye_normal);
    vec4 sum = gl_FrontLightModelProduct.sceneColor;
    for (int i = 0; i < 2; ++i) {
        vec3 l = normalize(gl_LightSource[i].position.xyz - eye_pos);
        float d = max(dot(n, l), 0.0);
        float s = pow(max(dot(reflect(-l, n), normalize(-eye_pos)), 0.0),
                      gl_FrontMaterial.shininess);
        sum += gl_FrontLightProduct[i].ambient + d * gl_FrontLightProduct[i].diffuse
             + s * gl_FrontLightProduct[i].specular;
    }
    gl_FragColor = sum;
}
