// feature: separate_texture_sampler
// Separate texture and sampler objects, combined at the call (Vulkan GLSL's texture2D + sampler).
#version 450

layout(set = 0, binding = 0) uniform texture2D colorTex;
layout(set = 0, binding = 1) uniform sampler linearSampler;

layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = texture(sampler2D(colorTex, linearSampler), inUV);
}
