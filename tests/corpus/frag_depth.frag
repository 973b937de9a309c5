// feature: frag_depth
// Ray-marched impostor spheres write their own depth.
#version 450

layout(set = 0, binding = 0) uniform UBO {
    mat4 projection;
} ubo;

layout(location = 0) in vec3 inViewPos;
layout(location = 1) in vec2 inUV;
layout(location = 0) out vec4 outColor;

void main() {
    float r2 = dot(inUV, inUV);
    if (r2 > 1.0) {
        discard;
    }
    vec3 pos = inViewPos + vec3(0.0, 0.0, sqrt(1.0 - r2));
    vec4 clip = ubo.projection * vec4(pos, 1.0);
    gl_FragDepth = clip.z / clip.w;
    outColor = vec4(vec3(sqrt(1.0 - r2)), 1.0);
}
