// feature: uniform_array uniform_block
// sokol-style uniform block with a vec4 array and a matrix: lights for a forward pass.
@module sokol_lights

@block params
layout(binding=0) uniform params {
    mat4 mvp;
    vec4 light_pos[4];
    vec4 light_color[4];
    int num_lights;
};
@end

@vs vs
@include_block params
in vec3 position;
in vec3 normal;
out vec3 v_pos;
out vec3 v_nrm;
void main() {
    v_pos = position;
    v_nrm = normal;
    gl_Position = mvp * vec4(position, 1.0);
}
@end

@fs fs
@include_block params
in vec3 v_pos;
in vec3 v_nrm;
out vec4 frag_color;
void main() {
    vec3 c = vec3(0.05);
    for (int i = 0; i < num_lights; i++) {
        vec3 l = normalize(light_pos[i].xyz - v_pos);
        c += light_color[i].rgb * max(dot(normalize(v_nrm), l), 0.0);
    }
    frag_color = vec4(c, 1.0);
}
@end

@program lights vs fs
