// Precision probe family: mediump. Each program evaluates up to three builtins/expressions per pixel on a
// 32x32 RGBA32F target (r, g, b = results; a = the pixel's input index, so any row order reads back).
// Inputs: one table of uvec4 rows (float bits, uintBitsToFloat) in the uniform block ProbeInputs,
// S rows per pixel (pixel i reads data[i*S .. i*S+S-1]); the table, ranges, references and spec
// bounds live in toolchain/precision/probes.py.
@module mediump
@pipeline mediump cull=none depth=none color_format[0]=rgba32float
@pipeline highp_twin cull=none depth=none color_format[0]=rgba32float

@include include/probe.glsl

@fs mediump_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    mediump float x = a.x;
    mediump float y = a.y;
    mediump float z = a.z;
    mediump float w = a.w;
    mediump float s = sin(x);
    mediump float e = exp(y);
    mediump float q = z * z - w;                 // overflows fp16 (65504) for |z| > 256
    result = vec4(s, e, q, float(i));
}
@end

@fs highp_twin_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(sin(a.x), exp(a.y), a.z * a.z - a.w, float(i));
}
@end

@program mediump vs mediump_fs
@program highp_twin vs highp_twin_fs
