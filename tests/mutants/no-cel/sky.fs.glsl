#version 330 core
// The sky's texel along the world direction; nothing drawn for the auxiliary targets (id 0 is
// "nothing": object.id -1 once read back).
uniform samplerCube skySampler;

in vec3 direction;

layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 positionOut;
layout(location = 2) out vec4 normalOut;
layout(location = 3) out vec4 uvOut;
layout(location = 4) out vec4 objectOut;
layout(location = 5) out vec4 lightingOut;

void main() {
  fragColor = texture(skySampler, direction);
  positionOut = vec4(0.0f);
  normalOut = vec4(0.0f);
  uvOut = vec4(0.0f);
  objectOut = vec4(0.0f);
  lightingOut = vec4(0.0f);
}
