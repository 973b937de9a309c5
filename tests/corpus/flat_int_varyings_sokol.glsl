// feature: flat_int_varyings
// sokol-style integer varying without `flat` on either side.
@vs vs
in vec2 pos;
out uint tile;
void main() {
    tile = uint(gl_VertexIndex / 6);
    gl_Position = vec4(pos, 0.0, 1.0);
}
@end

@fs fs
flat in uint tile;
out vec4 frag_color;
void main() {
    frag_color = vec4(float(tile & 1u), float((tile >> 1) & 1u), 0.5, 1.0);
}
@end

@program tiles vs fs
