// feature: storage_buffer
// cannot: glsl330 storage_buffer
// cannot: essl300 storage_buffer
// sokol-style vertex pulling from a storage buffer (sokol's vertexpull sample).
@vs vs
struct sb_vertex { vec4 pos; vec4 color; };
layout(binding=0) readonly buffer ssbo { sb_vertex vtx[]; };
out vec4 color;
void main() {
    gl_Position = vtx[gl_VertexIndex].pos;
    color = vtx[gl_VertexIndex].color;
}
@end

@fs fs
in vec4 color;
out vec4 frag_color;
void main() {
    frag_color = color;
}
@end

@program vertexpull vs fs
