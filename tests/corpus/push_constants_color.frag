// feature: push_constants
// A fragment shader tinted by push constants (several members: vec4, float, int).
#version 450
layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outFragColor;
layout(push_constant) uniform Material {
    vec4 color;
    float roughness;
    float metallic;
    int mode;
} material;
void main() {
    vec3 c = material.color.rgb * (material.mode == 1 ? material.metallic : material.roughness);
    outFragColor = vec4(c * vec3(inUV, 1.0), material.color.a);
}
