// A fullscreen pass with no vertex buffer: the triangle comes from gl_VertexIndex. The
// fragment stage iterates a small Julia set (a loop with an early break) and colours by a palette.
@module fullscreen_plasma

@pipeline fullscreen_plasma cull=none depth=none

@vs vs
out vec2 v_pos;

void main() {
    // 0 -> (-1,-1), 1 -> (3,-1), 2 -> (-1,3): one triangle covering the viewport.
    vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
    v_pos = p * 2.0 - 1.0;
    gl_Position = vec4(v_pos, 0.0, 1.0);
}
@end

@fs fs
layout(binding=0) uniform FsParams {
    vec4 palette[3];
    vec2 c;            // Julia constant
    float time;
    float zoom;
    int max_iter;
} params;

in vec2 v_pos;
out vec4 frag_color;

void main() {
    vec2 z = v_pos * params.zoom;
    vec2 k = params.c + 0.05 * vec2(cos(params.time), sin(params.time));
    int n = 0;
    for (int i = 0; i < 64; i++) {
        if (i >= params.max_iter || dot(z, z) > 4.0) {
            break;
        }
        z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + k;
        n++;
    }
    float t = float(n) / float(max(params.max_iter, 1));
    vec3 col = t < 0.5 ? mix(params.palette[0].rgb, params.palette[1].rgb, t * 2.0)
                       : mix(params.palette[1].rgb, params.palette[2].rgb, t * 2.0 - 1.0);
    frag_color = vec4(col, 1.0);
}
@end

@program fullscreen_plasma vs fs
