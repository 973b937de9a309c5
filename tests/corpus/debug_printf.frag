// feature: debug_printf
// cannot: essl300 debug_printf
// cannot: glsl330 debug_printf
// cannot: glsl450 debug_printf
// cannot: hlsl5 debug_printf
// cannot: hlsl6 debug_printf
// cannot: msl debug_printf
// cannot: wgsl debug_printf
// Shader debugging with debugPrintfEXT (read by the Vulkan validation layers).
#version 450
#extension GL_EXT_debug_printf : enable

layout(location = 0) in vec3 inColor;
layout(location = 0) out vec4 outColor;

void main() {
    if (gl_FragCoord.x < 1.0 && gl_FragCoord.y < 1.0) {
        debugPrintfEXT("color %f %f %f", inColor.r, inColor.g, inColor.b);
    }
    outColor = vec4(inColor, 1.0);
}
