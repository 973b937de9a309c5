// feature: storage_buffer compute_shader
// cannot: glsl330 compute_shader
// cannot: essl300 compute_shader
// A prefix-sum step over two storage buffers (what essl310 adds over essl300).
#version 450
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer Src { float src[]; } srcBuf;
layout(std430, set = 0, binding = 1) buffer Dst { float dst[]; } dstBuf;
layout(push_constant) uniform Step { uint offset; uint count; } step_;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= step_.count) { return; }
    float v = srcBuf.src[i];
    if (i >= step_.offset) { v += srcBuf.src[i - step_.offset]; }
    dstBuf.dst[i] = v;
}
