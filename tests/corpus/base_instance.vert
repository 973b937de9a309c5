// feature: instance_index
// gl_InstanceIndex picks a per-instance offset (GL targets: gl_InstanceID, base instance 0).
#version 450
layout(location = 0) in vec3 inPos;
layout(location = 0) out vec3 outColor;
void main() {
    float k = float(gl_InstanceIndex);
    outColor = vec3(fract(k * 0.37), fract(k * 0.61), 0.5);
    gl_Position = vec4(inPos * 0.2 + vec3(k * 0.25 - 1.0, 0.0, 0.0), 1.0);
}
