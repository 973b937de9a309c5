// feature: push_constants
// Push constants holding an array of vec4 (std430 = std140 for vec4 elements) and a matrix.
#version 450
layout(location = 0) in vec3 inPos;
layout(location = 0) out vec4 outColor;
layout(push_constant) uniform Push {
    mat4 model;
    vec4 palette[4];
} push;
void main() {
    outColor = push.palette[gl_VertexIndex % 4];
    gl_Position = push.model * vec4(inPos, 1.0);
}
