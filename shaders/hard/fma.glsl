// Precision probe family: fma. Each program evaluates up to three builtins/expressions per pixel on a
// 32x32 RGBA32F target (r, g, b = results; a = the pixel's input index, so any row order reads back).
// Inputs: one table of uvec4 rows (float bits, uintBitsToFloat) in the uniform block ProbeInputs,
// S rows per pixel (pixel i reads data[i*S .. i*S+S-1]); the table, ranges, references and spec
// bounds live in toolchain/precision/probes.py.
@module fma
@pipeline muladd cull=none depth=none color_format[0]=rgba32float
@pipeline denorm cull=none depth=none color_format[0]=rgba32float

@vs vs
// A fullscreen triangle, no vertex buffer.
void main() {
    vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
@end

@block probe_inputs
layout(binding=0) uniform ProbeInputs {
    uvec4 data[1024];
} inp;
out vec4 result;
int probe_index() { return int(gl_FragCoord.y) * 32 + int(gl_FragCoord.x); }
vec4 arg(int i, int k, int stride) { return uintBitsToFloat(inp.data[min(i * stride + k, 1023)]); }
@end

@fs muladd_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    float contracted = a.x * a.y + a.z;          // the compiler/driver may fuse this
    precise float separate;
    separate = a.x * a.y + a.z;                  // NoContraction: must not be fused
    result = vec4(contracted, fma(a.x, a.y, a.z), separate, float(i));
}
@end

@fs denorm_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(a.x * a.y, a.z * a.w, a.z + a.z, float(i));
}
@end

@program muladd vs muladd_fs
@program denorm vs denorm_fs
