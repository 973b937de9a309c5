// feature: mrt_outputs
// Deferred shading, G-buffer pass: position, normal and albedo into three render targets.
#version 450

layout(set = 0, binding = 1) uniform sampler2D samplerColor;

layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec2 inUV;
layout(location = 2) in vec3 inWorldPos;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outAlbedo;

void main() {
    outPosition = vec4(inWorldPos, 1.0);
    outNormal = vec4(normalize(inNormal) * 0.5 + 0.5, 1.0);
    outAlbedo = texture(samplerColor, inUV);
}
