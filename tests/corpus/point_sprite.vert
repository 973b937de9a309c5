// feature: point_size
// warn: hlsl5 gl_PointSize
// warn: hlsl6 gl_PointSize
// warn: wgsl gl_PointSize
// Particle sprites: the vertex shader sets the point size from the distance to the camera.
#version 450

layout(location = 0) in vec4 inPos;
layout(location = 1) in vec4 inColor;

layout(set = 0, binding = 0) uniform UBO {
    mat4 projection;
    mat4 modelview;
    vec2 screendim;
} ubo;

layout(location = 0) out vec4 outColor;

void main() {
    outColor = inColor;
    vec4 eyePos = ubo.modelview * vec4(inPos.xyz, 1.0);
    gl_Position = ubo.projection * eyePos;
    gl_PointSize = clamp(8.0 * ubo.screendim.x / -eyePos.z, 1.0, 64.0);
}
