// feature: texture_3d
// Volume rendering: a 3D noise texture sampled along the ray.
#version 450

layout(set = 0, binding = 1) uniform sampler3D volume;

layout(location = 0) in vec3 inUVW;
layout(location = 0) out vec4 outColor;

void main() {
    float density = 0.0;
    for (int i = 0; i < 8; i++) {
        density += texture(volume, inUVW + vec3(0.0, 0.0, float(i) * 0.05)).r;
    }
    outColor = vec4(vec3(density / 8.0), 1.0);
}
