// feature: subpass_input
// Deferred shading, composition subpass: the G-buffer is read as input attachments (Vulkan subpasses).
#version 450

layout(input_attachment_index = 0, set = 0, binding = 0) uniform subpassInput samplerPosition;
layout(input_attachment_index = 1, set = 0, binding = 1) uniform subpassInput samplerNormal;
layout(input_attachment_index = 2, set = 0, binding = 2) uniform subpassInput samplerAlbedo;

layout(set = 0, binding = 3) uniform UBO {
    vec4 lightPos;
    vec4 lightColor;
} ubo;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 fragPos = subpassLoad(samplerPosition).rgb;
    vec3 normal = subpassLoad(samplerNormal).rgb;
    vec4 albedo = subpassLoad(samplerAlbedo);
    vec3 L = normalize(ubo.lightPos.xyz - fragPos);
    float NdotL = max(0.0, dot(normalize(normal), L));
    outColor = vec4(albedo.rgb * ubo.lightColor.rgb * NdotL, 1.0);
}
