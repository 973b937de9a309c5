// feature: push_constants_std430
// cannot: glsl330 push_constants_std430
// cannot: glsl450 push_constants_std430
// cannot: essl300 push_constants_std430
// cannot: wgsl push_constants_std430
// cannot: msl push_constants_std430
// cannot: hlsl5 push_constants_std430
// cannot: hlsl6 push_constants_std430
// (essl310 and wgsl-wgpu, which are not default targets, refuse it too:
// tests/test_lowering.py)
// Push constants with a float array: std430 strides it by 4 bytes, a std140 uniform buffer by 16.
#version 450
layout(location = 0) out vec4 outColor;
layout(push_constant) uniform Weights { float w[4]; } weights;
void main() {
    outColor = vec4(weights.w[0], weights.w[1], weights.w[2], weights.w[3]);
}
