// feature: buffer_reference compute_shader
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// cannot: glsl450 buffer_reference
// cannot: hlsl5 buffer_reference
// cannot: hlsl6 buffer_reference
// cannot: wgsl buffer_reference
// GPU pointers: a vertex buffer addressed through a 64-bit device address (GL_EXT_buffer_reference).
#version 450
#extension GL_EXT_buffer_reference : require

layout(local_size_x = 64) in;

layout(buffer_reference, std430, buffer_reference_align = 16) buffer Vertices {
    vec4 positions[];
};

layout(set = 0, binding = 0) uniform Params {
    Vertices vertices;
    float scale;
} params;

void main() {
    uint i = gl_GlobalInvocationID.x;
    params.vertices.positions[i] *= params.scale;
}
