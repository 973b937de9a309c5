// feature: early_fragment_tests
// cannot: essl300 early_fragment_tests
// cannot: wgsl early_fragment_tests
// Early depth and stencil tests forced before a shader with side effects-free heavy shading.
#version 450

layout(early_fragment_tests) in;

layout(location = 0) in vec3 inColor;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(inColor, 1.0);
}
