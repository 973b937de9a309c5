#version 450
layout(location = 0) in vec3 v_normal;
layout(location = 0) out vec4 frag_color;

layout(push_constant) uniform PushConsts {
    mat4 mvp;
    mat4 model;
    vec4 color;
    vec4 light_dir;
} pc;

void main() {
    float d = max(dot(normalize(v_normal), normalize(pc.light_dir.xyz)), 0.0);
    frag_color = vec4(pc.color.rgb * (0.25 + 0.75 * d), 1.0);
}
