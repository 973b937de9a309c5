// feature: compute_shader storage_buffer
// cannot: glsl330 compute_shader
// cannot: essl300 compute_shader
// A particle update (the Vulkan compute-particles sample's shape): storage buffer of structs + a UBO.
#version 450
struct Particle { vec4 pos; vec4 vel; };
layout(std430, set = 0, binding = 0) buffer Particles { Particle particles[]; } ps;
layout(std140, set = 0, binding = 1) uniform UBO { float deltaT; float damping; } ubo;
layout(local_size_x = 128) in;
void main() {
    uint i = gl_GlobalInvocationID.x;
    vec4 v = ps.particles[i].vel * ubo.damping;
    ps.particles[i].vel = v;
    ps.particles[i].pos += v * ubo.deltaT;
}
