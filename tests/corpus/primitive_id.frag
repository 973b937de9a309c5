// feature: primitive_id
// cannot: essl300 primitive_id
// cannot: msl primitive_id
// Visibility buffer: the fragment writes the id of its triangle.
#version 450

layout(location = 0) out uint outPrimitive;

void main() {
    outPrimitive = uint(gl_PrimitiveID);
}
