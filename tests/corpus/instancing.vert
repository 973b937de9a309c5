// feature: instance_index
// Instanced rocks: per-instance offsets from a uniform array indexed by gl_InstanceIndex.
#version 450

layout(location = 0) in vec3 inPos;
layout(location = 1) in vec3 inNormal;

layout(set = 0, binding = 0) uniform UBO {
    mat4 projection;
    mat4 view;
    vec4 offsets[16];
} ubo;

layout(location = 0) out vec3 outNormal;

void main() {
    outNormal = inNormal;
    vec3 pos = inPos + ubo.offsets[gl_InstanceIndex % 16].xyz;
    gl_Position = ubo.projection * ubo.view * vec4(pos, 1.0);
}
