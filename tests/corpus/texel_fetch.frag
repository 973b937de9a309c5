// feature: texel_fetch texture_size
// Lookup table read by integer coordinates (texelFetch), sized with textureSize.
#version 450

layout(set = 0, binding = 0) uniform sampler2D lut;

layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;

void main() {
    ivec2 size = textureSize(lut, 0);
    ivec2 texel = clamp(ivec2(inUV * vec2(size)), ivec2(0), size - 1);
    outColor = texelFetch(lut, texel, 0);
}
