// Precision probe family: vector. Each program evaluates up to three builtins/expressions per pixel on a
// 32x32 RGBA32F target (r, g, b = results; a = the pixel's input index, so any row order reads back).
// Inputs: one table of uvec4 rows (float bits, uintBitsToFloat) in the uniform block ProbeInputs,
// S rows per pixel (pixel i reads data[i*S .. i*S+S-1]); the table, ranges, references and spec
// bounds live in toolchain/precision/probes.py.
@module vector
@pipeline geometric cull=none depth=none color_format[0]=rgba32float
@pipeline minmax cull=none depth=none color_format[0]=rgba32float
@pipeline mixfract cull=none depth=none color_format[0]=rgba32float

@include include/probe.glsl

@fs geometric_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    vec3 n = normalize(a.xyz);
    result = vec4(n.x, n.y, length(a.xyz), float(i));
}
@end

@fs minmax_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(min(a.x, a.y), max(a.x, a.y), clamp(a.x, a.z, a.w), float(i));
}
@end

@fs mixfract_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 a = arg(i, 0, 1);
    result = vec4(mix(a.x, a.y, a.z), fract(a.w), floor(a.w), float(i));
}
@end

@program geometric vs geometric_fs
@program minmax vs minmax_fs
@program mixfract vs mixfract_fs
