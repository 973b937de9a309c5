// feature: texture_multisample
// cannot: essl300 texture_multisample
// Custom MSAA resolve: every sample of a multisampled texture read with texelFetch.
#version 450

layout(set = 0, binding = 0) uniform sampler2DMS samplerColor;

layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;

void main() {
    ivec2 size = textureSize(samplerColor);
    ivec2 uv = ivec2(inUV * vec2(size));
    vec4 sum = vec4(0.0);
    for (int i = 0; i < 4; i++) {
        sum += texelFetch(samplerColor, uv, i);
    }
    outColor = sum / 4.0;
}
