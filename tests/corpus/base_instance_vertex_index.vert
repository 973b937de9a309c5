// feature: instance_index
// gl_InstanceIndex and gl_VertexIndex together (a procedural instanced grid without vertex buffers).
#version 450
layout(location = 0) out vec2 outUV;
void main() {
    vec2 corner = vec2(float(gl_VertexIndex & 1), float((gl_VertexIndex >> 1) & 1));
    vec2 cell = vec2(float(gl_InstanceIndex % 8), float(gl_InstanceIndex / 8));
    outUV = corner;
    gl_Position = vec4((cell + corner) / 4.0 - 1.0, 0.0, 1.0);
}
