"""UniMorphGrasp network: morphology encoder, object encoder, denoiser, noise schedule, losses."""
