"""The lab's four passes, one module each: :mod:`.build_density`, :mod:`.list_triangles`,
:mod:`.gen_vertices`, :mod:`.render`.

Their functions are :mod:`tplib.marching_cubes`'s (``mc.build_density`` ...); this package
imports nothing, so that each module keeps its own name (``import
tplib.marching_cubes.passes.render`` is the module, ``mc.render`` the pass).
"""
