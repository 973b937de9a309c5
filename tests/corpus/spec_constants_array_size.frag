// feature: spec_constants
// A specialization constant sizes an array (frozen for WGSL and MSL: neither can size an array with one).
#version 450
layout(constant_id = 0) const int KERNEL = 5;
layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;
void main() {
    float weights[KERNEL];
    for (int i = 0; i < KERNEL; ++i) {
        weights[i] = 1.0 / float(KERNEL);
    }
    float s = 0.0;
    for (int i = 0; i < KERNEL; ++i) {
        s += weights[i] * inUV.x;
    }
    outColor = vec4(s, inUV.y, 0.0, 1.0);
}
