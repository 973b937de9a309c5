// A 3x3 grid of small cubes from one draw: per-instance offset and colour in vertex buffer 1
// (step rate instance), the cube's position + normal in buffer 0.
@module instanced
@ctype mat4 float[16]

@pipeline instanced cull=back front=ccw depth=less depth_write=true
@pipeline instanced buffer[1].step=instance attr.inst_offset.buffer=1 attr.inst_color.buffer=1

@vs vs
layout(binding=0) uniform VsParams {
    mat4 model;
    mat4 view;
    mat4 projection;
    float cube_scale;
    float time;
};

in vec3 position;
in vec3 normal;
in vec3 inst_offset;   // per instance
in vec4 inst_color;    // per instance
out vec3 v_normal;
out vec4 v_color;

void main() {
    float bob = 0.1 * sin(time * 2.0 + inst_offset.x * 3.0 + inst_offset.z * 5.0);
    vec3 p = position * cube_scale + inst_offset + vec3(0.0, bob, 0.0);
    v_normal = mat3(model) * normal;
    v_color = inst_color;
    gl_Position = projection * view * model * vec4(p, 1.0);
}
@end

@fs fs
in vec3 v_normal;
in vec4 v_color;
out vec4 frag_color;

void main() {
    vec3 n = normalize(v_normal);
    float diffuse = max(dot(n, normalize(vec3(0.4, 0.9, 0.3))), 0.0);
    frag_color = vec4(v_color.rgb * (0.25 + 0.75 * diffuse), v_color.a);
}
@end

@program instanced vs fs
