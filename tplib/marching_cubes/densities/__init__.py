"""Densities of Part 2 (Q11): the composite shape's terms (GLSL + numpy twin), the noise
volumes and the shapes the notebooks draw."""
