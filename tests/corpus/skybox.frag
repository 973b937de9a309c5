// feature: cube_map
// A skybox sampled from a cube map by direction.
#version 450

layout(set = 0, binding = 1) uniform samplerCube samplerCubeMap;

layout(location = 0) in vec3 inUVW;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = texture(samplerCubeMap, inUVW);
}
