"""sokol-shdc's binding spaces and how the hub lays them out (docs/reflection.md): uniform blocks
0-7, textures/storage 0-31, samplers 0-11; in SPIR-V uniform block N -> set 0 binding N, texture /
storage N -> set 1 binding N, sampler N -> set 1 binding 32+N."""

SPACE = {"uniform_block": "uniform", "storage_buffer": "texture", "texture": "texture",
         "storage_image": "texture", "combined": "texture", "sampler": "sampler"}
SPACE_LIMIT = {"uniform": 8, "texture": 32, "sampler": 12}
SAMPLER_BINDING_BASE = 32
KIND_KEY = {"uniform_block": "uniform_blocks", "storage_buffer": "storage_buffers", "texture": "textures",
            "storage_image": "storage_images", "sampler": "samplers"}
