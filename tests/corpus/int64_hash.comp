// feature: int64 compute_shader
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// cannot: hlsl5 int64
// cannot: hlsl6 int64
// cannot: msl int64
// cannot: wgsl int64
// A 64-bit FNV-1a hash per element (GL_EXT_shader_explicit_arithmetic_types_int64).
#version 450
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

layout(local_size_x = 64) in;

layout(set = 0, binding = 0) buffer Keys {
    uint keys[];
} keys;

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint64_t h = 14695981039346656037ul;
    h = (h ^ uint64_t(keys.keys[i])) * 1099511628211ul;
    keys.keys[i] = uint(h >> 32);
}
