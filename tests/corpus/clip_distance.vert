// feature: clip_distance
// cannot: essl300 clip_distance
// A user clip plane through gl_ClipDistance (water reflections clip what lies below the surface).
#version 450

layout(location = 0) in vec3 inPos;

layout(set = 0, binding = 0) uniform UBO {
    mat4 mvp;
    vec4 clipPlane;
} ubo;

out gl_PerVertex {
    vec4 gl_Position;
    float gl_ClipDistance[1];
};

void main() {
    gl_Position = ubo.mvp * vec4(inPos, 1.0);
    gl_ClipDistance[0] = dot(vec4(inPos, 1.0), ubo.clipPlane);
}
