// feature: spec_constants compute_shader storage_buffer
// cannot: glsl330 compute_shader
// cannot: essl300 compute_shader
// The workgroup size is a specialization constant (local_size_x_id).
#version 450
layout(local_size_x_id = 0, local_size_y = 1) in;
layout(constant_id = 1) const float GAIN = 2.0;
layout(std430, set = 0, binding = 0) buffer Data { float v[]; } data;
void main() {
    data.v[gl_GlobalInvocationID.x] = data.v[gl_GlobalInvocationID.x] * GAIN;
}
