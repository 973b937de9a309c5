// feature: demote_to_helper
// cannot: essl300 demote_to_helper
// cannot: glsl330 demote_to_helper
// cannot: glsl450 demote_to_helper
// cannot: msl demote_to_helper
// Alpha testing with demote: the invocation stays as a helper so later derivatives stay defined.
#version 450
#extension GL_EXT_demote_to_helper_invocation : require

layout(set = 0, binding = 0) uniform sampler2D colorMap;

layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;

void main() {
    vec4 color = texture(colorMap, inUV);
    if (color.a < 0.5) {
        demote;
    }
    outColor = color * (1.0 + fwidth(inUV.x));
}
