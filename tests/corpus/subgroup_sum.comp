// feature: subgroup_operations compute_shader
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// cannot: hlsl5 subgroup_operations
// cannot: wgsl subgroup_operations
// Prefix sums with subgroup (wave) operations (GL_KHR_shader_subgroup_arithmetic).
#version 450
#extension GL_KHR_shader_subgroup_arithmetic : require

layout(local_size_x = 64) in;

layout(set = 0, binding = 0) buffer Data {
    float values[];
} data;

void main() {
    uint i = gl_GlobalInvocationID.x;
    data.values[i] = subgroupInclusiveAdd(data.values[i]);
}
