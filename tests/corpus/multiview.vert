// feature: multiview
// cannot: essl300 multiview
// cannot: glsl330 multiview
// cannot: glsl450 multiview
// cannot: hlsl5 multiview
// cannot: hlsl6 multiview
// cannot: wgsl multiview
// Stereo rendering in one pass: gl_ViewIndex picks the eye's matrix (VK_KHR_multiview).
#version 450
#extension GL_EXT_multiview : enable

layout(location = 0) in vec3 inPos;

layout(set = 0, binding = 0) uniform UBO {
    mat4 projection[2];
    mat4 view[2];
} ubo;

void main() {
    gl_Position = ubo.projection[gl_ViewIndex] * ubo.view[gl_ViewIndex] * vec4(inPos, 1.0);
}
