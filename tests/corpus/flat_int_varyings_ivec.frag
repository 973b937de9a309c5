// feature: flat_int_varyings
// Integer fragment inputs declared `flat` (as Vulkan requires) beside a smooth one.
#version 450
layout(location = 0) flat in ivec2 inCell;
layout(location = 1) flat in int inLayer;
layout(location = 2) in vec2 inUV;
layout(location = 0) out vec4 outColor;
void main() {
    bool odd = ((inCell.x + inCell.y + inLayer) & 1) == 1;
    outColor = vec4(odd ? inUV : vec2(1.0) - inUV, float(inLayer) * 0.1, 1.0);
}
