// feature: function_texture_params combined_image_sampler
// A helper that takes a texture (combined image sampler) and samples it with a blur kernel.
#version 450

layout(set = 0, binding = 0) uniform sampler2D colorMap;

layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;

vec4 blur5(sampler2D tex, vec2 uv, vec2 dir) {
    vec2 off = dir / vec2(textureSize(tex, 0));
    return texture(tex, uv) * 0.29411764 + (texture(tex, uv + off * 1.3333) + texture(tex, uv - off * 1.3333)) * 0.35294117;
}

void main() {
    outColor = blur5(colorMap, inUV, vec2(1.0, 0.0));
}
