// feature: discard
// Alpha-tested foliage: fragments below the cutoff are discarded.
#version 450

layout(set = 0, binding = 0) uniform sampler2D samplerColorMap;

layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outFragColor;

void main() {
    vec4 color = texture(samplerColorMap, inUV);
    if (color.a < 0.5) {
        discard;
    }
    outFragColor = color;
}
