// feature: shadow_sampler function_texture_params
// Shadow mapping with percentage-closer filtering in a helper that takes the shadow sampler.
#version 450

layout(set = 0, binding = 1) uniform sampler2DShadow shadowMap;

layout(location = 0) in vec4 inShadowCoord;
layout(location = 1) in vec3 inColor;

layout(location = 0) out vec4 outColor;

float filterPCF(sampler2DShadow smap, vec4 sc) {
    vec2 texel = 1.0 / vec2(textureSize(smap, 0));
    float shadow = 0.0;
    for (int x = -1; x <= 1; x++) {
        for (int y = -1; y <= 1; y++) {
            shadow += texture(smap, vec3(sc.xy + vec2(x, y) * texel, sc.z));
        }
    }
    return shadow / 9.0;
}

void main() {
    vec4 sc = inShadowCoord / inShadowCoord.w;
    float shadow = filterPCF(shadowMap, sc);
    outColor = vec4(inColor * (0.25 + 0.75 * shadow), 1.0);
}
