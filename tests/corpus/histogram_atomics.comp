// feature: atomics compute_shader
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// Luminance histogram with atomic adds into a storage buffer and a shared-memory histogram.
#version 450

layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 0, binding = 0) uniform sampler2D hdrImage;

layout(set = 0, binding = 1) buffer Histogram {
    uint bins[256];
} histogram;

shared uint localBins[256];

void main() {
    uint idx = gl_LocalInvocationIndex;
    localBins[idx] = 0u;
    barrier();
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    float lum = dot(texelFetch(hdrImage, p, 0).rgb, vec3(0.2126, 0.7152, 0.0722));
    uint bin = uint(clamp(log2(lum + 1.0) * 32.0, 0.0, 255.0));
    atomicAdd(localBins[bin], 1u);
    barrier();
    atomicAdd(histogram.bins[idx], localBins[idx]);
}
