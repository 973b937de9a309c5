// feature: derivatives frag_coord
// Antialiased grid lines from screen-space derivatives; a checker on gl_FragCoord.
#version 450

layout(location = 0) in vec2 inGrid;
layout(location = 0) out vec4 outColor;

void main() {
    vec2 w = fwidth(inGrid);
    vec2 g = abs(fract(inGrid - 0.5) - 0.5) / w;
    float line = 1.0 - min(min(g.x, g.y), 1.0);
    float slope = length(vec2(dFdx(inGrid.x), dFdy(inGrid.y)));
    float checker = mod(floor(gl_FragCoord.x / 8.0) + floor(gl_FragCoord.y / 8.0), 2.0);
    outColor = vec4(vec3(line) + checker * 0.05 + slope * 0.0, 1.0);
}
