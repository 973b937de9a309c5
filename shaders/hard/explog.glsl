// Precision probe family: explog. Each program evaluates up to three builtins/expressions per pixel on a
// 32x32 RGBA32F target (r, g, b = results; a = the pixel's input index, so any row order reads back).
// Inputs: one table of uvec4 rows (float bits, uintBitsToFloat) in the uniform block ProbeInputs,
// S rows per pixel (pixel i reads data[i*S .. i*S+S-1]); the table, ranges, references and spec
// bounds live in toolchain/precision/probes.py.
@module explog
@pipeline explog cull=none depth=none color_format[0]=rgba32float
@pipeline log2pow cull=none depth=none color_format[0]=rgba32float

@include include/probe.glsl

@fs explog_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(exp(a.x), exp2(a.y), log(a.z), float(i));
}
@end

@fs log2pow_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(log2(a.x), pow(a.y, a.z), tan(a.w), float(i));
}
@end

@program explog vs explog_fs
@program log2pow vs log2pow_fs
