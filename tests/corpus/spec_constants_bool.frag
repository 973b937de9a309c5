// feature: spec_constants
// A bool and a uint specialization constant choosing a code path.
#version 450
layout(constant_id = 3) const bool USE_FOG = true;
layout(constant_id = 4) const uint LEVELS = 3u;
layout(location = 0) in vec3 inColor;
layout(location = 0) out vec4 outColor;
void main() {
    vec3 c = floor(inColor * float(LEVELS)) / float(LEVELS);
    if (USE_FOG) {
        c = mix(c, vec3(0.7), 0.25);
    }
    outColor = vec4(c, 1.0);
}
