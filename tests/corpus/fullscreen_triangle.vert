// feature: vertex_index
// A fullscreen triangle from gl_VertexIndex alone (no vertex buffer), as post-processing passes draw it.
#version 450

layout(location = 0) out vec2 outUV;

void main() {
    outUV = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(outUV * 2.0 - 1.0, 0.0, 1.0);
}
