"""Training of the UniMorphGrasp diffusion model: data assembly, the loop, checkpoints."""
