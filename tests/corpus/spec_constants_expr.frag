// feature: spec_constants
// Specialization constants used in expressions (OpSpecConstantOp): naga cannot read them, so WGSL
// gets them frozen to their defaults.
#version 450
layout(constant_id = 0) const int SAMPLES = 8;
layout(constant_id = 1) const float EXPOSURE = 1.5;
layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;
void main() {
    float acc = 0.0;
    for (int i = 0; i < SAMPLES * 2; ++i) {
        acc += float(i) / float(SAMPLES * 2 - 1);
    }
    outColor = vec4(vec3(acc / float(SAMPLES * 2) * EXPOSURE * 2.0), 1.0) * vec4(inUV, 1.0, 1.0);
}
