// A cube with round holes punched through every face: `discard` in the fragment stage.
// Culling is off, so the inside faces show through the holes.
@module discard_cutout
@ctype mat4 float[16]

@pipeline discard_cutout cull=none depth=less depth_write=true

@vs vs
layout(binding=0) uniform VsParams {
    mat4 mvp;
    mat4 model;
};

in vec3 position;
in vec3 normal;
in vec2 uv;
out vec3 v_normal;
out vec2 v_uv;

void main() {
    v_normal = mat3(model) * normal;
    v_uv = uv;
    gl_Position = mvp * vec4(position, 1.0);
}
@end

@fs fs
layout(binding=1) uniform FsParams {
    vec4 outside_color;
    vec4 inside_color;
    float hole_radius;
    float holes_per_side;
};

in vec3 v_normal;
in vec2 v_uv;
out vec4 frag_color;

void main() {
    vec2 cell = fract(v_uv * holes_per_side) - 0.5;
    if (length(cell) < hole_radius) {
        discard;
    }
    vec3 n = normalize(v_normal);
    float diffuse = abs(dot(n, normalize(vec3(0.3, 0.8, 0.5))));
    vec4 base = gl_FrontFacing ? outside_color : inside_color;
    frag_color = vec4(base.rgb * (0.3 + 0.7 * diffuse), 1.0);
}
@end

@program discard_cutout vs fs
