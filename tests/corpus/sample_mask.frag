// feature: sample_mask
// cannot: essl300 sample_mask
// cannot: glsl330 sample_mask
// Alpha to coverage by hand: the output sample mask keeps the covered samples that pass a dither.
#version 450

layout(location = 0) in vec4 inColor;
layout(location = 0) out vec4 outColor;

void main() {
    int keep = int(clamp(inColor.a, 0.0, 1.0) * 4.0 + 0.5);
    gl_SampleMask[0] = gl_SampleMaskIn[0] & ((1 << keep) - 1);
    outColor = vec4(inColor.rgb, 1.0);
}
