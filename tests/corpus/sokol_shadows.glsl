// feature: function_texture_params shadow_sampler
// The sokol shadows sample's display pass: a PCF helper that takes a texture2D and a comparison sampler.
@module sokol_shadows

@vs vs
layout(binding=0) uniform vs_params {
    mat4 mvp;
    mat4 light_mvp;
};
in vec4 position;
in vec3 normal;
out vec4 light_proj_pos;
out vec3 world_normal;

void main() {
    gl_Position = mvp * position;
    light_proj_pos = light_mvp * position;
    world_normal = normal;
}
@end

@fs fs
layout(binding=1) uniform fs_params {
    vec3 light_dir;
    vec3 eye_pos;
};
layout(binding=0) uniform texture2D shadow_map;
layout(binding=0) uniform sampler shadow_sampler;

in vec4 light_proj_pos;
in vec3 world_normal;
out vec4 frag_color;

float sample_shadow_pcf(texture2D tex, sampler smp, vec3 uv_depth) {
    float s = 0.0;
    vec2 texel = 1.0 / vec2(textureSize(sampler2DShadow(tex, smp), 0));
    for (int i = -1; i <= 1; i++) {
        s += texture(sampler2DShadow(tex, smp), vec3(uv_depth.xy + vec2(float(i), 0.0) * texel, uv_depth.z));
    }
    return s / 3.0;
}

void main() {
    vec3 p = light_proj_pos.xyz / light_proj_pos.w;
    vec3 uv_depth = vec3(p.xy * 0.5 + 0.5, p.z);
    float shadow = sample_shadow_pcf(shadow_map, shadow_sampler, uv_depth);
    float diffuse = max(dot(normalize(world_normal), light_dir), 0.0);
    frag_color = vec4(vec3(0.2 + 0.8 * diffuse * shadow), 1.0);
}
@end

@program display vs fs
