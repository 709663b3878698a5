"""What the Part 2 notebooks read: the exercises and their checks, the density builder, the
figures, the GPU state (texture units, tables read back) and the accuracy measurements.
Nothing outside this subpackage imports it, except the figure registry (by name)."""
