// feature: dual_source_blending
// cannot: essl300 dual_source_blending
// Subpixel text rendering: a second colour output per fragment for dual-source blending.
#version 450

layout(set = 0, binding = 0) uniform sampler2D glyphs;

layout(location = 0) in vec2 inUV;
layout(location = 1) in vec4 inColor;

layout(location = 0, index = 0) out vec4 outColor;
layout(location = 0, index = 1) out vec4 outCoverage;

void main() {
    vec3 coverage = texture(glyphs, inUV).rgb;
    outColor = inColor;
    outCoverage = vec4(coverage * inColor.a, 1.0);
}
