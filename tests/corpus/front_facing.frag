// feature: front_facing
// Two-sided lighting: the normal is flipped on back faces.
#version 450

layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec3 inLightDir;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 n = normalize(gl_FrontFacing ? inNormal : -inNormal);
    float d = max(dot(n, normalize(inLightDir)), 0.0);
    outColor = vec4(vec3(0.1 + d), 1.0);
}
