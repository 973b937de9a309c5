// feature: push_constants
// Push constants with a nested struct member.
#version 450
struct Light { vec4 position; vec4 color; };
layout(location = 0) in vec3 inNormal;
layout(location = 0) out vec4 outColor;
layout(push_constant) uniform PushBlock {
    Light light;
    vec4 ambient;
} pb;
void main() {
    float d = max(dot(normalize(inNormal), normalize(pb.light.position.xyz)), 0.0);
    outColor = vec4(pb.ambient.rgb + pb.light.color.rgb * d, 1.0);
}
