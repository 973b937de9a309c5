// feature: interpolation_qualifiers
// Screen-space wireframe distances are interpolated without perspective.
#version 450

layout(location = 0) in vec3 inPos;
layout(location = 1) in vec3 inBary;

layout(set = 0, binding = 0) uniform UBO {
    mat4 mvp;
} ubo;

layout(location = 0) noperspective out vec3 outBary;
layout(location = 1) out vec3 outPos;

void main() {
    outBary = inBary;
    outPos = inPos;
    gl_Position = ubo.mvp * vec4(inPos, 1.0);
}
