"""What notebooks 03-07 and 11-13 show of Part 2: what each pass writes (:mod:`.pass_outputs`)
and costs (:mod:`.pass_timings`), the GPU state (:mod:`.gpu_state`), the accuracy of normals
and vertices (:mod:`.accuracy`), the density builder and studies (:mod:`.density_builder`,
:mod:`.density_study`), panels, views and figures."""
