// A cube lit by an array of point lights: a struct array and a mat3 in uniform blocks,
// a loop bounded by a uniform count, Blinn-Phong from the shared lighting include.
@module lights_array
@ctype mat4 float[16]
@ctype vec4 float[4]

@pipeline lights_array cull=back front=ccw depth=less depth_write=true

@include include/lighting.glsl

@vs vs
layout(binding=0) uniform VsParams {
    mat4 model;
    mat4 view;
    mat4 projection;
    mat3 normal_matrix;
} vs_params;

in vec3 position;
in vec3 normal;
out vec3 v_world;
out vec3 v_normal;

void main() {
    vec4 world = vs_params.model * vec4(position, 1.0);
    v_world = world.xyz;
    v_normal = vs_params.normal_matrix * normal;
    gl_Position = vs_params.projection * vs_params.view * world;
}
@end

@fs fs
@include_block lighting

#define MAX_LIGHTS 4
struct Light {
    vec4 pos;     // xyz position, w = radius
    vec4 color;   // rgb colour, a = intensity
};

layout(binding=1) uniform Lights {
    Light lights[MAX_LIGHTS];
    vec4 ambient;
    vec3 eye_pos;
    int num_lights;
    float shininess;
    vec2 rim;      // x = rim strength, y = rim power
} lt;

in vec3 v_world;
in vec3 v_normal;
out vec4 frag_color;

void main() {
    vec3 n = normalize(v_normal);
    vec3 v = normalize(lt.eye_pos - v_world);
    vec3 color = lt.ambient.rgb;
    for (int i = 0; i < MAX_LIGHTS; i++) {
        if (i >= lt.num_lights) {
            break;
        }
        Light light = lt.lights[i];
        vec3 d = light.pos.xyz - v_world;
        float dist = length(d);
        vec3 l = d / dist;
        float atten = clamp(1.0 - dist / light.pos.w, 0.0, 1.0);
        float diffuse = max(dot(n, l), 0.0);
        float spec = specular_blinn(n, l, v, lt.shininess);
        color += atten * light.color.a * light.color.rgb * (diffuse + spec);
    }
    color += lt.rim.x * pow(1.0 - max(dot(n, v), 0.0), lt.rim.y);
    frag_color = vec4(color, 1.0);
}
@end

@program lights_array vs fs
