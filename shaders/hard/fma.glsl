// Precision probe family: fma. Each program evaluates up to three builtins/expressions per pixel on a
// 32x32 RGBA32F target (r, g, b = results; a = the pixel's input index, so any row order reads back).
// Inputs: one table of uvec4 rows (float bits, uintBitsToFloat) in the uniform block ProbeInputs,
// S rows per pixel (pixel i reads data[i*S .. i*S+S-1]); the table, ranges, references and spec
// bounds live in toolchain/precision/probes.py.
@module fma
@pipeline muladd cull=none depth=none color_format[0]=rgba32float
@pipeline denorm cull=none depth=none color_format[0]=rgba32float

@include include/probe.glsl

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
