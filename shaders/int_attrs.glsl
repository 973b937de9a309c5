// Four instanced quads in a 2x2 grid, each picking its colour and pattern from INTEGER
// per-instance attributes (an ivec4 and a uint) passed to the fragment stage as FLAT varyings.
@module int_attrs
@ctype mat4 float[16]
@ctype vec4 float[4]

@pipeline int_attrs cull=back front=ccw depth=less depth_write=true
@pipeline int_attrs buffer[1].step=instance attr.cell.buffer=1 attr.flags.buffer=1
@pipeline int_attrs attr.cell=sint32x4 attr.flags=uint32

@vs vs
layout(binding=0) uniform VsParams {
    mat4 mvp;
    float spacing;
};

in vec3 position;
in vec2 uv;
in ivec4 cell;     // per instance: grid x, grid y, palette index, stripe count
in uint flags;     // per instance: bit 0 = stripes, bit 1 = invert
out vec2 v_uv;
flat out int v_palette;
flat out int v_stripes;
flat out uint v_flags;

void main() {
    vec2 offset = vec2(cell.xy) * spacing - vec2(0.5 * spacing);
    v_uv = uv;
    v_palette = cell.z;
    v_stripes = cell.w;
    v_flags = flags;
    gl_Position = mvp * vec4(position.xy * 0.9 + offset, position.z, 1.0);
}
@end

@fs fs
layout(binding=1) uniform FsParams {
    vec4 palette[4];
};

in vec2 v_uv;
flat in int v_palette;
flat in int v_stripes;
flat in uint v_flags;
out vec4 frag_color;

void main() {
    vec4 c = palette[v_palette & 3];
    if ((v_flags & 1u) != 0u) {
        int band = int(floor(v_uv.x * float(v_stripes)));
        if ((band & 1) == 1) {
            c.rgb *= 0.35;
        }
    }
    if ((v_flags & 2u) != 0u) {
        c.rgb = vec3(1.0) - c.rgb;
    }
    frag_color = vec4(c.rgb, 1.0);
}
@end

@program int_attrs vs fs
