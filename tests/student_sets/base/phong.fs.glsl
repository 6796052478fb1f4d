#version 330 core
// TP2, partie 3: Phong lighting per fragment, in the camera's frame: the sun (cel-shaded) and
// the spotlights (OpenGL-style cone, custom distance attenuation).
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
  SpotLight spotLights[16];
};

uniform int nSpotLights;
uniform vec3 globalAmbient;
uniform mat4 view;
uniform sampler2D diffuseSampler;

in ATTRIBS_VS_OUT {
  vec3 eyePos;
  vec3 eyeNormal;
  vec2 uv;
}
attribsIn;

out vec4 FragColor;

const float N_CEL_BANDS = 4.0;

float celShade(float intensity) {
  return floor(intensity * N_CEL_BANDS) / N_CEL_BANDS;
}

float distanceFade(float dist) {
  return 1.0 - smoothstep(7.0, 10.0, dist);
}

// No reflection when the light is behind the surface.
float specularIntensity(vec3 n, vec3 l, vec3 o) {
  if (dot(n, l) <= 0.0) return 0.0;
  float cosAlpha = max(dot(reflect(-l, n), o), 0.0);
  return pow(cosAlpha, mat.shininess);
}

void main() {
  vec3 n = normalize(attribsIn.eyeNormal);
  vec3 o = normalize(-attribsIn.eyePos);
  vec4 texel = texture(diffuseSampler, attribsIn.uv);

  vec3 ambient = globalAmbient * mat.ambient;
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);

  // The sun: a directional light, cel-shaded.
  vec3 sunL = normalize(-(mat3(view) * dirLight.direction));
  ambient += dirLight.ambient * mat.ambient;
  diffuse += celShade(max(dot(n, sunL), 0.0)) * dirLight.diffuse * mat.diffuse;
  specular += celShade(specularIntensity(n, sunL, o)) * dirLight.specular * mat.specular;

  // The spotlights (annex A.2).
  for (int i = 0; i < nSpotLights; i++) {
    vec3 lightPos = vec3(view * vec4(spotLights[i].position, 1.0));
    vec3 toLight = lightPos - attribsIn.eyePos;
    vec3 l = normalize(toLight);
    vec3 spotDir = normalize(mat3(view) * -spotLights[i].direction);
    float cosGamma = dot(l, spotDir);
    float cosDelta = cos(radians(spotLights[i].openingAngle));
    float spotFactor = 0.0;
    if (cosGamma > cosDelta) spotFactor = pow(cosGamma, spotLights[i].exponent);
    float fade = distanceFade(length(toLight));

    ambient += spotFactor * spotLights[i].ambient * mat.ambient;
    diffuse += spotFactor * fade * max(dot(n, l), 0.0) * spotLights[i].diffuse * mat.diffuse;
    specular +=
        spotFactor * fade * specularIntensity(n, l, o) * spotLights[i].specular * mat.specular;
  }

  vec3 color = mat.emission + (ambient + diffuse) * texel.rgb + specular;
  FragColor = vec4(color, texel.a);
}
