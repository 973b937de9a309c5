// feature: compute_shader storage_buffer
// cannot: glsl330 compute_shader
// cannot: essl300 compute_shader
// A histogram pass: each invocation counts one bin over a read-only storage buffer.
#version 450
layout(local_size_x = 256) in;
layout(std430, set = 0, binding = 0) readonly buffer Input { uint values[]; } inputs;
layout(std430, set = 0, binding = 1) buffer Histogram { uint bins[]; } histogram;
void main() {
    uint bin = gl_GlobalInvocationID.x & 255u;
    uint count = 0u;
    for (uint i = 0u; i < uint(inputs.values.length()); ++i) {
        count += (inputs.values[i] & 255u) == bin ? 1u : 0u;
    }
    histogram.bins[gl_GlobalInvocationID.x] = count;
}
