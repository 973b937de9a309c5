// Scene hard case (toolchain/precision/scenes.py): shaders/cube.glsl drawn under extreme transforms.
// The normal matrix is transpose(inverse(model)) in the vertex stage (naga writes its own inverse for WGSL).
@module cube_scale_small
@ctype mat4 float[16]
@ctype vec3 float[3]

@pipeline cube_scale_small cull=back front=ccw depth=less depth_write=true

@block scene_uniforms
layout(binding=0) uniform Scene {
    mat4 model;
    mat4 view;
    mat4 projection;
    vec3 light_pos;
    float time;
    vec3 light_color;
    vec3 object_color;
} scene;
@end

@vs vs
@include_block scene_uniforms
in vec3 position;
in vec3 normal;
out vec3 v_normal;
out vec3 v_world;

void main() {
    // The timer moves the cube up and down by sin(t).
    vec4 world = scene.model * vec4(position, 1.0) + vec4(0.0, sin(scene.time), 0.0, 0.0);
    v_world = world.xyz;
    v_normal = mat3(transpose(inverse(scene.model))) * normal;
    gl_Position = scene.projection * scene.view * world;
}
@end

@fs fs
@include_block scene_uniforms
in vec3 v_normal;
in vec3 v_world;
out vec4 frag_color;

void main() {
    vec3 n = normalize(v_normal);
    vec3 l = normalize(scene.light_pos - v_world);
    float diffuse = max(dot(n, l), 0.0);
    vec3 color = (0.1 + diffuse) * scene.light_color * scene.object_color;
    frag_color = vec4(color, 1.0);
}
@end

@program cube_scale_small vs fs
