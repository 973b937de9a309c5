// feature: push_constants
// Push constants of other shapes: a mat3 (column stride 16 in std430 and std140) and a vec3 + float pair.
#version 450
layout(location = 0) in vec3 inPos;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec3 outNormal;
layout(location = 1) out float outFade;
layout(push_constant) uniform Push {
    mat4 viewProj;
    mat3 normalMatrix;
    vec3 offset;
    float fade;
} push;
void main() {
    outNormal = push.normalMatrix * inNormal;
    outFade = push.fade;
    gl_Position = push.viewProj * vec4(inPos + push.offset, 1.0);
}
