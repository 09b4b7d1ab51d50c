void main() {
    for (;;) {}
    while (true) {}
    gl_FragColor = vec4(1.0);
}
