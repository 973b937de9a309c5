// feature: descriptor_indexing
// cannot: essl300 descriptor_indexing
// cannot: glsl330 descriptor_indexing
// cannot: glsl450 descriptor_indexing
// cannot: hlsl5 descriptor_indexing
// cannot: hlsl6 descriptor_indexing
// cannot: msl descriptor_indexing
// cannot: wgsl descriptor_indexing
// Bindless materials: a runtime-sized texture array indexed non-uniformly (GL_EXT_nonuniform_qualifier).
#version 450
#extension GL_EXT_nonuniform_qualifier : require

layout(set = 0, binding = 0) uniform sampler2D textures[];

layout(location = 0) in vec2 inUV;
layout(location = 1) flat in int inTexIndex;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = texture(textures[nonuniformEXT(inTexIndex)], inUV);
}
