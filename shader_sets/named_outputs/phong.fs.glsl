#version 330 core
uniform int objectId;
out vec4 colour;  // the only output without a location: the linker puts it at 0
layout(location = 4) out vec4 whichObject;
void helper(out vec4 notAnOutput) {
  notAnOutput = vec4(0.0);
}
void main() {
  vec4 unused;
  helper(unused);
  colour = vec4(0.25, 0.5, 0.75, 1.0);
  whichObject = vec4(float(objectId + 1), 0.0, 0.0, 0.0);
}
