// Precision probe family: matrix. Each program evaluates up to three builtins/expressions per pixel on a
// 32x32 RGBA32F target (r, g, b = results; a = the pixel's input index, so any row order reads back).
// Inputs: one table of uvec4 rows (float bits, uintBitsToFloat) in the uniform block ProbeInputs,
// S rows per pixel (pixel i reads data[i*S .. i*S+S-1]); the table, ranges, references and spec
// bounds live in toolchain/precision/probes.py.
@module matrix
@pipeline inverse4 cull=none depth=none color_format[0]=rgba32float
@pipeline normalmat cull=none depth=none color_format[0]=rgba32float

@include include/probe.glsl

@fs inverse4_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    mat4 m = mat4(arg(i, 0, 4), arg(i, 1, 4), arg(i, 2, 4), arg(i, 3, 4));
    vec4 r = inverse(m) * vec4(1.0, -2.0, 3.0, -4.0);
    result = vec4(r.xyz, float(i));
}
@end

@fs normalmat_fs
@include_block probe_inputs
void main() {
    int i = probe_index();
    vec4 c0 = arg(i, 0, 3), c1 = arg(i, 1, 3), c2 = arg(i, 2, 3);
    mat3 model = mat3(c0.xyz, c1.xyz, c2.xyz);
    vec3 n = vec3(c0.w, c1.w, c2.w);
    // the cube's normal matrix, as shaders/cube.glsl computes it (then normalized in its fragment stage)
    vec3 r = normalize(transpose(inverse(model)) * n);
    result = vec4(r, float(i));
}
@end

@program inverse4 vs inverse4_fs
@program normalmat vs normalmat_fs
