// feature: fp64 compute_shader
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// cannot: msl fp64
// cannot: wgsl fp64
// A Mandelbrot zoom deep enough to need double precision.
#version 450

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba8) uniform writeonly image2D outImage;

layout(set = 0, binding = 1) uniform Params {
    dvec2 center;
    double scale;
} params;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    dvec2 c = params.center + dvec2(p) * params.scale;
    dvec2 z = dvec2(0.0);
    int n = 0;
    for (; n < 256 && dot(z, z) < 4.0; n++) {
        z = dvec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;
    }
    imageStore(outImage, p, vec4(vec3(float(n) / 256.0), 1.0));
}
