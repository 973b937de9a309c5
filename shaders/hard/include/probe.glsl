// Shared by the precision probe families (shaders/hard/*.glsl): a fullscreen triangle with no vertex
// buffer, and the input table of uvec4 rows (float bits) in the uniform block ProbeInputs.
@vs vs
// A fullscreen triangle, no vertex buffer.
void main() {
    vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
@end

@block probe_inputs
layout(binding=0) uniform ProbeInputs {
    uvec4 data[1024];
} inp;
out vec4 result;
int probe_index() { return int(gl_FragCoord.y) * 32 + int(gl_FragCoord.x); }
vec4 arg(int i, int k, int stride) { return uintBitsToFloat(inp.data[min(i * stride + k, 1023)]); }
@end
