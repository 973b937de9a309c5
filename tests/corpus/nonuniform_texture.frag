// feature: nonuniform_sample
// Texture sampled only where a varying says so: implicit derivatives in non-uniform control flow.
#version 450

layout(set = 0, binding = 0) uniform sampler2D detailMap;

layout(location = 0) in vec2 inUV;
layout(location = 1) in float inDetail;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(0.5, 0.5, 0.5, 1.0);
    if (inDetail > 0.5) {
        outColor *= texture(detailMap, inUV * 8.0) * 2.0;
    }
}
