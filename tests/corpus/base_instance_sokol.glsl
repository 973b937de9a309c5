// feature: instance_index
// sokol-style instancing through gl_InstanceIndex (GL targets read gl_InstanceID).
@vs vs
layout(binding=0) uniform vs_params { mat4 mvp; };
in vec3 pos;
out vec4 color;
void main() {
    vec3 offset = vec3(float(gl_InstanceIndex % 10), float(gl_InstanceIndex / 10), 0.0);
    gl_Position = mvp * vec4(pos + offset, 1.0);
    color = vec4(offset * 0.1, 1.0);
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
