// feature: texture_gather
// cannot: essl300 texture_gather
// Four depth texels in one fetch with textureGather (a 2x2 box for SSAO).
#version 450

layout(set = 0, binding = 0) uniform sampler2D depthMap;

layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;

void main() {
    vec4 d = textureGather(depthMap, inUV, 0);
    float occlusion = dot(step(d, vec4(0.5)), vec4(0.25));
    outColor = vec4(vec3(1.0 - occlusion), 1.0);
}
