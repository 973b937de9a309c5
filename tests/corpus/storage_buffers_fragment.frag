// feature: storage_buffer
// cannot: glsl330 storage_buffer
// cannot: essl300 storage_buffer
// A read-only storage buffer of lights in a fragment shader.
#version 450
struct Light { vec4 position; vec4 color; };
layout(std430, set = 0, binding = 0) readonly buffer Lights { Light lights[]; } lightBuffer;
layout(location = 0) in vec3 inPos;
layout(location = 0) out vec4 outColor;
void main() {
    vec3 c = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        float d = length(lightBuffer.lights[i].position.xyz - inPos);
        c += lightBuffer.lights[i].color.rgb / (1.0 + d * d);
    }
    outColor = vec4(c, 1.0);
}
