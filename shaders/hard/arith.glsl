// Precision probe family: arith. Each program evaluates up to three builtins/expressions per pixel on a
// 32x32 RGBA32F target (r, g, b = results; a = the pixel's input index, so any row order reads back).
// Inputs: one table of uvec4 rows (float bits, uintBitsToFloat) in the uniform block ProbeInputs,
// S rows per pixel (pixel i reads data[i*S .. i*S+S-1]); the table, ranges, references and spec
// bounds live in toolchain/precision/probes.py.
@module arith
@pipeline arith cull=none depth=none color_format[0]=rgba32float
@pipeline roots cull=none depth=none color_format[0]=rgba32float

@include include/probe.glsl

@fs arith_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(a.x + a.y, a.x * a.y, a.z / a.w, float(i));
}
@end

@fs roots_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(sqrt(a.x), inversesqrt(a.y), 1.0 / a.z, float(i));
}
@end

@program arith vs arith_fs
@program roots vs roots_fs
