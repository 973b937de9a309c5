// feature: workgroup_shared_memory compute_shader
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// Parallel reduction: each workgroup sums 256 values in shared memory between barriers.
#version 450

layout(local_size_x = 256) in;

layout(set = 0, binding = 0) readonly buffer Input {
    float values[];
} inBuf;

layout(set = 0, binding = 1) buffer Output {
    float sums[];
} outBuf;

shared float partial[256];

void main() {
    uint lid = gl_LocalInvocationID.x;
    partial[lid] = inBuf.values[gl_GlobalInvocationID.x];
    barrier();
    for (uint stride = 128u; stride > 0u; stride >>= 1u) {
        if (lid < stride) {
            partial[lid] += partial[lid + stride];
        }
        barrier();
    }
    if (lid == 0u) {
        outBuf.sums[gl_WorkGroupID.x] = partial[0];
    }
}
