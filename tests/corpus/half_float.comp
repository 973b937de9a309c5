// feature: float16 compute_shader
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// Half-precision arithmetic (GL_EXT_shader_explicit_arithmetic_types_float16) for a tone-mapping kernel.
#version 450
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require

layout(local_size_x = 64) in;

layout(set = 0, binding = 0) buffer Pixels {
    vec4 pixels[];
} buf;

void main() {
    uint i = gl_GlobalInvocationID.x;
    f16vec3 c = f16vec3(buf.pixels[i].rgb);
    c = c / (c + float16_t(1.0));
    buf.pixels[i].rgb = vec3(c);
}
