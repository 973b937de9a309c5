// feature: matrix_functions
// The normal matrix computed in the shader: inverse, transpose, determinant.
#version 450

layout(location = 0) in vec3 inPos;
layout(location = 1) in vec3 inNormal;

layout(set = 0, binding = 0) uniform UBO {
    mat4 projection;
    mat4 model;
    mat4 view;
} ubo;

layout(location = 0) out vec3 outNormal;
layout(location = 1) out float outHandedness;

void main() {
    mat3 normalMatrix = transpose(inverse(mat3(ubo.model)));
    outNormal = normalMatrix * inNormal;
    outHandedness = sign(determinant(mat3(ubo.model)));
    gl_Position = ubo.projection * ubo.view * ubo.model * vec4(inPos, 1.0);
}
