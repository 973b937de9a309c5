// feature: invariant_position
// Depth pre-pass and main pass must agree bit for bit: gl_Position is invariant.
#version 450

layout(location = 0) in vec3 inPos;

layout(set = 0, binding = 0) uniform UBO {
    mat4 mvp;
} ubo;

invariant gl_Position;

void main() {
    gl_Position = ubo.mvp * vec4(inPos, 1.0);
}
