// feature: helper_invocation demote_to_helper
// cannot: essl300 demote_to_helper
// cannot: glsl330 demote_to_helper
// cannot: glsl450 demote_to_helper
// cannot: hlsl5 helper_invocation
// cannot: hlsl6 helper_invocation
// cannot: msl demote_to_helper
// cannot: wgsl helper_invocation
// Alpha test with demote, then a query whether this invocation became a helper (skips the expensive part).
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
    if (!helperInvocationEXT()) {
        color.rgb *= 1.0 + fwidth(inUV.x);
    }
    outColor = color;
}
