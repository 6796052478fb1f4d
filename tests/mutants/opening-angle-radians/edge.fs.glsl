#version 330 core
// Outlines are black. The auxiliary targets get the outlined object's id and no surface values.
uniform int objectId;

layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 positionOut;
layout(location = 2) out vec4 normalOut;
layout(location = 3) out vec4 uvOut;
layout(location = 4) out vec4 objectOut;
layout(location = 5) out vec4 lightingOut;

void main() {
  fragColor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
  positionOut = vec4(0.0f);
  normalOut = vec4(0.0f);
  uvOut = vec4(0.0f);
  objectOut = vec4(float(objectId + 1), 0.0f, 0.0f, 0.0f);
  lightingOut = vec4(0.0f);
}
