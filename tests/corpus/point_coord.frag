// feature: point_coord
// cannot: hlsl5 point_coord
// cannot: hlsl6 point_coord
// cannot: wgsl point_coord
// Round particle sprites: gl_PointCoord shapes the point into a disc.
#version 450

layout(location = 0) in vec4 inColor;
layout(location = 0) out vec4 outColor;

void main() {
    vec2 d = gl_PointCoord * 2.0 - 1.0;
    if (dot(d, d) > 1.0) {
        discard;
    }
    outColor = inColor;
}
