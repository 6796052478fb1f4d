#version 330 core
// TP2, partie 2: outlines are black.
out vec4 FragColor;

void main() {
  FragColor = vec4(0.0, 0.0, 0.0, 1.0);
}
