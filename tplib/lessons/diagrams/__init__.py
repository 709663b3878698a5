"""Pictures that explain, each drawn from the live data of the lab's passes.

One module per picture; each has a function returning the data it shows (checked against numpy
in ``tests/test_diagrams_*.py``), one drawing it as a uint8 picture, and the interactive form
its notebook displays.

================================  ==========================================  ============
module                            picture                                     notebook
================================  ==========================================  ============
:mod:`.triangle_uv`               Q2's triangle in object space and UV space  01
:mod:`.cross_section`             a parallax cross-section along the ray      02
:mod:`.one_cell`                  one marching cube stepped through           03
:mod:`.case_classes`              the 15 classes of the 256 cases             03
:mod:`.host_calls`                the host side of the four passes            03
:mod:`.occlusion`                 occlusion rays and their convergence        06
:mod:`.stretching`                naive vs triplanar on a grid texture        06
================================  ==========================================  ============
"""
