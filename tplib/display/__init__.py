"""What the student sees in the notebook: a picture updated in place and the controls bound to
it (:mod:`.image_view`), its widget and the browser's side (:mod:`.picture_widget`,
``static/``), the live preview drawn by WebGL2 (:mod:`.preview`, :mod:`.preview_scene`), the
orbit view (:mod:`.orbit`), 3D views of meshes (:mod:`.view3d`; pyvista's, drawn by vtk.js:
:mod:`.pyvista_view`), captioned panels (:mod:`.panels`), PNG and JPEG bytes (:mod:`.encode`),
and the kernel's memory given back after each cell (:mod:`.kernel_memory`).  It imports the
engines, never the student's side or the lessons."""
