#version 330 core
struct Material {
  vec3 emission;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  float shininess;
};
struct DirectionalLight {
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  vec3 direction;
};
struct SpotLight {
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  vec3 position;
  vec3 direction;
  float exponent;
  float openingAngle;
};
layout(std140) uniform MaterialBlock {
  Material mat;
};
layout(std140) uniform LightingBlock {
  DirectionalLight dirLight;
  SpotLight spotLights[9];
};
uniform int nSpotLights;
out vec4 FragColor;
void main() {
  FragColor = vec4(spotLights[2].diffuse + mat.emission, spotLights[1].openingAngle);
}
