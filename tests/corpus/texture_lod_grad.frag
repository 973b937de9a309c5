// feature: texture_lod
// Explicit level of detail (prefiltered environment) and explicit gradients (parallax mapping).
#version 450

layout(set = 0, binding = 0) uniform samplerCube prefilteredMap;
layout(set = 0, binding = 1) uniform sampler2D heightMap;

layout(set = 0, binding = 2) uniform UBO {
    float roughness;
    float mipCount;
} ubo;

layout(location = 0) in vec3 inR;
layout(location = 1) in vec2 inUV;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 env = textureLod(prefilteredMap, inR, ubo.roughness * ubo.mipCount).rgb;
    vec2 dx = dFdx(inUV);
    vec2 dy = dFdy(inUV);
    float h = textureGrad(heightMap, inUV + vec2(0.01), dx, dy).r;
    outColor = vec4(env * h, 1.0);
}
