// feature: spec_constants
// A vertex shader scaled and offset by specialization constants used in expressions.
#version 450
layout(constant_id = 0) const float SCALE = 0.5;
layout(constant_id = 1) const int GRID = 4;
layout(location = 0) in vec3 inPos;
layout(location = 0) out vec3 outColor;
void main() {
    float cell = 1.0 / float(GRID * GRID);
    outColor = vec3(cell, SCALE, float(GRID - 1) * cell);
    gl_Position = vec4(inPos * SCALE * (1.0 + cell), 1.0);
}
