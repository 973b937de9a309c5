#version 450
// A lit cube whose transform and colours come from push constants (the Vulkan samples' style).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 v_normal;

layout(push_constant) uniform PushConsts {
    mat4 mvp;
    mat4 model;
    vec4 color;
    vec4 light_dir;
} pc;

void main() {
    v_normal = mat3(pc.model) * normal;
    gl_Position = pc.mvp * vec4(position, 1.0);
}
