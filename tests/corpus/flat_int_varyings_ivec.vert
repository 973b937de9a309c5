// feature: flat_int_varyings
// ivec2 and int varyings without `flat`.
#version 450
layout(location = 0) in vec2 inPos;
layout(location = 0) out ivec2 outCell;
layout(location = 1) out int outLayer;
void main() {
    outCell = ivec2(inPos * 16.0);
    outLayer = gl_VertexIndex / 3;
    gl_Position = vec4(inPos, 0.0, 1.0);
}
