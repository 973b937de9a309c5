// feature: instance_index vertex_index
// sokol-style instancing: per-instance colour from gl_InstanceIndex, a corner from gl_VertexIndex.
@module sokol_instancing

@vs vs
layout(binding=0) uniform vs_params {
    mat4 mvp;
};
in vec3 pos;
in vec3 inst_pos;
out vec4 color;

void main() {
    vec4 p = vec4(pos + inst_pos, 1.0);
    gl_Position = mvp * p;
    float k = float(gl_InstanceIndex % 8) / 8.0;
    color = vec4(k, 1.0 - k, float(gl_VertexIndex % 3) / 3.0, 1.0);
}
@end

@fs fs
in vec4 color;
out vec4 frag_color;
void main() {
    frag_color = color;
}
@end

@program instancing vs fs
