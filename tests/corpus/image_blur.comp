// feature: storage_image compute_shader
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// Compute-shader image filter: reads a sampled image, writes a storage image (imageStore).
#version 450

layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 0, binding = 0) uniform sampler2D inputImage;
layout(set = 0, binding = 1, rgba8) uniform writeonly image2D resultImage;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(resultImage);
    if (p.x >= size.x || p.y >= size.y) {
        return;
    }
    vec4 sum = vec4(0.0);
    for (int i = -2; i <= 2; i++) {
        sum += texelFetch(inputImage, clamp(p + ivec2(i, 0), ivec2(0), size - 1), 0);
    }
    imageStore(resultImage, p, sum / 5.0);
}
