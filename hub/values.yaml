# Zero to JupyterHub (the jupyterhub Helm chart, 4.x) for a class doing the TP Shaders lab.
#
#   repo2docker --no-run --target-repo-dir /srv/tplib --user-name jovyan --user-id 1000 \
#       --image-name registry.example.edu/tp-shaders/lab:0.1.0 --push .
#   helm upgrade --install tp-shaders jupyterhub/jupyterhub --version "4.*" --values hub/values.yaml
#
# The image is the one Binder builds, from binder/ (tplib with JupyterLab, Mesa's EGL for
# llvmpipe, binder/start as its entry point).  --target-repo-dir keeps the repository and its
# editable install outside /home/jovyan, which the student's volume covers.  The numbers come
# from benchmarks/bench_class.py (hub/README.md); hub/jupyterhub_config.py sets the same for one
# server (tests/hub/test_hub_recipe.py checks that they agree).
singleuser:
  image:
    name: registry.example.edu/tp-shaders/lab
    tag: "0.1.0"
  defaultUrl: /lab/tree/tp-shaders/notebooks/00_start_here.ipynb
  extraEnv:
    # llvmpipe starts one render thread per core of the node unless told
    LP_NUM_THREADS: "2"
    # glibc's allocator: big freed blocks go back to the node, few arenas
    MALLOC_ARENA_MAX: "2"
    MALLOC_MMAP_THRESHOLD_: "262144"
    # the student's copy of the lab (the nbgitpuller link) before the image's
    PYTHONPATH: /home/jovyan/tp-shaders
  memory:
    guarantee: 800M
    limit: 1.5G
  cpu:
    guarantee: 0.25
    limit: 2
  storage:
    capacity: 1Gi
  extraFiles:
    # a kernel idle for 20 minutes is shut down, open tab or not: about two live kernels a student
    kernel-culling:
      mountPath: /etc/jupyter/jupyter_server_config.d/tp-shaders-kernel-culling.json
      data:
        MappingKernelManager:
          cull_idle_timeout: 1200
          cull_interval: 120
          cull_connected: true
  startTimeout: 300

# the chart's idle culler (jupyterhub-idle-culler) stops a server idle for an hour
cull:
  enabled: true
  timeout: 3600
  every: 300

prePuller:
  # the image is large (VTK, Mesa): pull it on every node before the class, not at first login
  hook:
    enabled: true
  continuous:
    enabled: true
