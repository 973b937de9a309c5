// feature: push_constants compute_shader storage_buffer
// cannot: glsl330 compute_shader
// cannot: essl300 compute_shader
// A compute shader whose element count and scale are push constants.
#version 450
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) buffer Values { float values[]; } data;
layout(push_constant) uniform Params { uint count; float scale; } params;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < params.count) {
        data.values[i] *= params.scale;
    }
}
