// feature: texture_array
// PBR material from one texture array: albedo, normal and metallic-roughness layers.
#version 450

layout(set = 0, binding = 0) uniform sampler2DArray materialMaps;

layout(set = 0, binding = 1) uniform UBO {
    vec3 camPos;
    float exposure;
    vec3 lightDir;
    float layerBase;
} ubo;

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUV;

layout(location = 0) out vec4 outColor;

const float PI = 3.14159265359;

float D_GGX(float dotNH, float roughness) {
    float alpha = roughness * roughness;
    float alpha2 = alpha * alpha;
    float denom = dotNH * dotNH * (alpha2 - 1.0) + 1.0;
    return alpha2 / (PI * denom * denom);
}

void main() {
    vec3 albedo = texture(materialMaps, vec3(inUV, ubo.layerBase)).rgb;
    vec3 tangentNormal = texture(materialMaps, vec3(inUV, ubo.layerBase + 1.0)).xyz * 2.0 - 1.0;
    vec2 mr = texture(materialMaps, vec3(inUV, ubo.layerBase + 2.0)).bg;
    vec3 N = normalize(inNormal + tangentNormal * 0.1);
    vec3 V = normalize(ubo.camPos - inWorldPos);
    vec3 L = normalize(-ubo.lightDir);
    vec3 H = normalize(V + L);
    float spec = D_GGX(max(dot(N, H), 0.0), mr.y) * mix(0.04, 1.0, mr.x);
    vec3 color = albedo * max(dot(N, L), 0.0) + vec3(spec);
    outColor = vec4(vec3(1.0) - exp(-color * ubo.exposure), 1.0);
}
