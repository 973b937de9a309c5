// feature: flat_int_varyings
// An integer varying written without `flat` (Vulkan allows it on the vertex side).
#version 450
layout(location = 0) in vec3 inPos;
layout(location = 1) in uint inMaterial;
layout(location = 0) out uint outMaterial;
layout(location = 1) out vec3 outPos;
void main() {
    outMaterial = inMaterial;
    outPos = inPos;
    gl_Position = vec4(inPos, 1.0);
}
