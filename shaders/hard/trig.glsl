// Precision probe family: trig. Each program evaluates up to three builtins/expressions per pixel on a
// 32x32 RGBA32F target (r, g, b = results; a = the pixel's input index, so any row order reads back).
// Inputs: one table of uvec4 rows (float bits, uintBitsToFloat) in the uniform block ProbeInputs,
// S rows per pixel (pixel i reads data[i*S .. i*S+S-1]); the table, ranges, references and spec
// bounds live in toolchain/precision/probes.py.
@module trig
@pipeline trig cull=none depth=none color_format[0]=rgba32float
@pipeline atrig cull=none depth=none color_format[0]=rgba32float

@include include/probe.glsl

@fs trig_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(sin(a.x), cos(a.x), atan(a.y), float(i));
}
@end

@fs atrig_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(atan(a.x, a.y), asin(a.z), acos(a.w), float(i));
}
@end

@program trig vs trig_fs
@program atrig vs atrig_fs
