// feature: storage_buffer compute_shader
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// Particle system update: positions and velocities in a storage buffer, integrated per frame.
#version 450

struct Particle {
    vec4 pos;
    vec4 vel;
};

layout(std140, set = 0, binding = 0) buffer ParticleBuffer {
    Particle particles[];
};

layout(set = 0, binding = 1) uniform UBO {
    float deltaT;
    int particleCount;
} ubo;

layout(local_size_x = 256) in;

void main() {
    uint index = gl_GlobalInvocationID.x;
    if (index >= uint(ubo.particleCount)) {
        return;
    }
    vec4 vel = particles[index].vel + vec4(0.0, -9.81, 0.0, 0.0) * ubo.deltaT;
    particles[index].vel = vel;
    particles[index].pos += vel * ubo.deltaT;
}
