// A normal-coloured cube whose source branches on the per-target defines (SOKOL_WGSL,
// SOKOL_MSL, PRISM_SPIRV, SOKOL_GLSL) harmlessly: every branch computes the same colour, so
// every target renders the same image, but each target's hub SPIR-V goes through a different branch.
@module target_conditionals
@ctype mat4 float[16]

@pipeline target_conditionals cull=back front=ccw depth=less depth_write=true

@vs vs
layout(binding=0) uniform VsParams {
    mat4 mvp;
    mat4 model;
};

in vec3 position;
in vec3 normal;
out vec3 v_normal;

void main() {
    v_normal = mat3(model) * normal;
    gl_Position = mvp * vec4(position, 1.0);
}
@end

@fs fs
layout(binding=1) uniform FsParams {
    float brightness;
};

in vec3 v_normal;
out vec4 frag_color;

#if defined(SOKOL_WGSL)
// WGSL has no implicit int->float conversion; spell the constant as a float everywhere anyway.
const float k_bias = 0.5;
vec3 remap(vec3 n) { return n * k_bias + vec3(k_bias); }
#elif defined(PRISM_SPIRV)
vec3 remap(vec3 n) { return fma(n, vec3(0.5), vec3(0.5)); }
#elif defined(SOKOL_MSL)
vec3 remap(vec3 n) { return 0.5 * (n + 1.0); }
#else
vec3 remap(vec3 n) { return n * 0.5 + 0.5; }
#endif

void main() {
    vec3 c = remap(normalize(v_normal)) * brightness;
#ifdef SOKOL_GLSL
    c = clamp(c, 0.0, 1.0);   // (a no-op for brightness <= 1: same image on GL)
#endif
    frag_color = vec4(c, 1.0);
}
@end

@program target_conditionals vs fs
