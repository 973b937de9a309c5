// A breathing cube with three uniform blocks: the vertex stage reads two (Transform and
// Animation), the fragment stage reads Animation too plus its own Material block.
@module multi_block
@ctype mat4 float[16]
@ctype vec4 float[4]
@ctype vec3 float[3]

@pipeline multi_block cull=back front=ccw depth=less depth_write=true

@block transform
layout(binding=0) uniform Transform {
    mat4 model;
    mat4 view;
    mat4 projection;
} xf;
@end

@block animation
layout(binding=1) uniform Animation {
    float time;
    float amplitude;
    float frequency;
} anim;
@end

@vs vs
@include_block transform
@include_block animation

in vec3 position;
in vec3 normal;
out vec3 v_normal;
out float v_wave;

void main() {
    // Radial "breathing" (uniform per vertex position, so the faces stay closed).
    float wave = sin(anim.frequency * 6.2831853 * position.y + anim.time * 3.0);
    vec3 p = position * (1.0 + anim.amplitude * wave);
    v_wave = wave;
    v_normal = mat3(xf.model) * normal;
    gl_Position = xf.projection * xf.view * xf.model * vec4(p, 1.0);
}
@end

@fs fs
@include_block animation
layout(binding=2) uniform Material {
    vec4 base_color;
    vec4 wave_color;
    vec3 light_dir;
    float ambient;
} material;

in vec3 v_normal;
in float v_wave;
out vec4 frag_color;

void main() {
    vec3 n = normalize(v_normal);
    float diffuse = max(dot(n, normalize(material.light_dir)), 0.0);
    float k = 0.5 + 0.5 * v_wave * cos(anim.time);
    vec4 albedo = mix(material.base_color, material.wave_color, k);
    frag_color = vec4(albedo.rgb * (material.ambient + (1.0 - material.ambient) * diffuse), 1.0);
}
@end

@program multi_block vs fs
