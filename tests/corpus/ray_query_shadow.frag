// feature: ray_tracing
// cannot: essl300 ray_tracing
// cannot: glsl330 ray_tracing
// cannot: glsl450 ray_tracing
// cannot: hlsl5 ray_tracing
// cannot: hlsl6 ray_tracing
// cannot: msl ray_tracing
// cannot: wgsl ray_tracing
// Ray-traced hard shadows from a fragment shader with ray queries (GL_EXT_ray_query).
#version 460
#extension GL_EXT_ray_query : require

layout(set = 0, binding = 0) uniform accelerationStructureEXT topLevelAS;

layout(set = 0, binding = 1) uniform UBO {
    vec4 lightPos;
} ubo;

layout(location = 0) in vec3 inWorldPos;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 dir = normalize(ubo.lightPos.xyz - inWorldPos);
    rayQueryEXT rq;
    rayQueryInitializeEXT(rq, topLevelAS, gl_RayFlagsTerminateOnFirstHitEXT, 0xFF, inWorldPos, 0.01, dir, 1000.0);
    while (rayQueryProceedEXT(rq)) {
    }
    float lit = rayQueryGetIntersectionTypeEXT(rq, true) == gl_RayQueryCommittedIntersectionNoneEXT ? 1.0 : 0.2;
    outColor = vec4(vec3(lit), 1.0);
}
