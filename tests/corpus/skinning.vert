// feature: uniform_array integer_attribute
// Skeletal skinning: a uniform array of joint matrices indexed by integer joint attributes.
#version 450

layout(location = 0) in vec3 inPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in ivec4 inJoints;
layout(location = 3) in vec4 inWeights;

layout(set = 0, binding = 0) uniform UBOScene {
    mat4 projection;
    mat4 view;
} ubo;

layout(set = 1, binding = 0) uniform UBOSkin {
    mat4 joints[64];
} skin;

layout(location = 0) out vec3 outNormal;

void main() {
    mat4 skinMat = inWeights.x * skin.joints[inJoints.x] + inWeights.y * skin.joints[inJoints.y]
                 + inWeights.z * skin.joints[inJoints.z] + inWeights.w * skin.joints[inJoints.w];
    outNormal = normalize(mat3(skinMat) * inNormal);
    gl_Position = ubo.projection * ubo.view * skinMat * vec4(inPos, 1.0);
}
