// feature: shading_rate
// cannot: essl300 shading_rate
// cannot: glsl330 shading_rate
// cannot: glsl450 shading_rate
// cannot: hlsl5 shading_rate
// cannot: hlsl6 shading_rate
// cannot: msl shading_rate
// cannot: wgsl shading_rate
// Variable-rate shading: the fragment shader reads the rate it runs at (VK_KHR_fragment_shading_rate).
#version 450
#extension GL_EXT_fragment_shading_rate : require

layout(location = 0) in vec3 inColor;
layout(location = 0) out vec4 outColor;

void main() {
    float coarse = (gl_ShadingRateEXT & gl_ShadingRateFlag2HorizontalPixelsEXT) != 0 ? 0.5 : 1.0;
    outColor = vec4(inColor * coarse, 1.0);
}
