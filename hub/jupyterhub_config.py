"""JupyterHub for a class doing the TP Shaders lab, on one server (see hub/README.md).

    jupyterhub -f hub/jupyterhub_config.py

Every number here comes from ``python benchmarks/bench_class.py`` (the table in hub/README.md).
The environment variables below override the defaults without editing this file; a site's own
config can also ``load_subconfig("hub/jupyterhub_config.py")`` and change what it needs
(tests/hub/test_hub.py does so to swap in a test authenticator).

TPLIB_HUB_SPAWNER      ``systemd`` (default: one systemd unit per student, memory enforced by
                       the kernel's cgroup) or ``local`` (LocalProcessSpawner: nothing bounds a
                       student's memory but the culling below; for a small class on a machine
                       without systemd)
TPLIB_HUB_MEM_LIMIT    a student's memory limit (default 1.5G, bench_class: a server, one notebook at
                       its peak and one left open)
TPLIB_HUB_CPU_LIMIT    a student's cores (default 2, as many as llvmpipe's render threads)
TPLIB_HUB_CULL_TIMEOUT seconds of inactivity after which a student's server is stopped (3600)
TPLIB_HUB_CULL_EVERY   how often the culler looks (300 s)
TPLIB_KERNEL_IDLE      seconds after which an idle kernel is shut down, open tab or not (1200):
                       what keeps a student at about two live kernels
TPLIB_LAB_DIR          the lab's folder in each student's home (``tp-shaders``, where the
                       nbgitpuller link of hub/README.md puts it)
"""
import os
import sys

c = get_config()  # noqa: F821  (JupyterHub's config loader defines it)

env = os.environ.get
LAB_DIR = env("TPLIB_LAB_DIR", "tp-shaders")
# llvmpipe starts one render thread per core of the machine unless told: 32 on a 32-core node,
# for every kernel.  Two threads per student (bench_class measures with the same value).
LP_NUM_THREADS = "2"
MEM_LIMIT = env("TPLIB_HUB_MEM_LIMIT", "1.5G")
CPU_LIMIT = float(env("TPLIB_HUB_CPU_LIMIT", "2"))
CULL_TIMEOUT = int(env("TPLIB_HUB_CULL_TIMEOUT", "3600"))
CULL_EVERY = int(env("TPLIB_HUB_CULL_EVERY", "300"))
KERNEL_IDLE = int(env("TPLIB_KERNEL_IDLE", "1200"))

# ---- where the hub listens: behind the university's HTTPS reverse proxy ----------------------
c.JupyterHub.bind_url = env("TPLIB_HUB_URL", "http://127.0.0.1:8000")
c.JupyterHub.cookie_secret_file = env("TPLIB_HUB_COOKIE_SECRET", "jupyterhub_cookie_secret")
c.JupyterHub.db_url = env("TPLIB_HUB_DB", "sqlite:///jupyterhub.sqlite")

# ---- one server per student ------------------------------------------------------------------
if env("TPLIB_HUB_SPAWNER", "systemd") == "systemd":
    # pip install jupyterhub-systemdspawner; each student is a system user (the university's
    # PAM/LDAP accounts), each server a transient unit with MemoryMax= and CPUQuota=
    c.JupyterHub.spawner_class = "systemdspawner.SystemdSpawner"
    c.SystemdSpawner.mem_limit = MEM_LIMIT
    c.SystemdSpawner.cpu_limit = CPU_LIMIT
    c.SystemdSpawner.isolate_tmp = True
    c.SystemdSpawner.isolate_devices = True  # /dev/dri stays out: llvmpipe needs no device
    c.SystemdSpawner.unit_name_template = "jupyter-tplib-{USERNAME}"
else:
    # LocalProcessSpawner: each student a system user, the server started with their uid.  It
    # sets MEM_LIMIT in the server's environment (a display, e.g. jupyter-resource-usage)
    # and enforces nothing: the kernel culler below is all that bounds memory.
    c.JupyterHub.spawner_class = "localprocess"
    c.Spawner.mem_limit = MEM_LIMIT
    c.Spawner.cpu_limit = CPU_LIMIT

c.Spawner.notebook_dir = "~"
c.Spawner.default_url = f"/lab/tree/{LAB_DIR}/notebooks/00_start_here.ipynb"
c.Spawner.environment = {
    "LP_NUM_THREADS": LP_NUM_THREADS,
    # glibc's allocator: big freed blocks go back to the system (a fixed mmap threshold), and
    # few arenas for the kernel's GL, llvmpipe and 3D-view threads (bench_class: what it saves)
    "MALLOC_ARENA_MAX": "2",
    "MALLOC_MMAP_THRESHOLD_": "262144",
    # VTK's offscreen window over EGL, as binder/start sets it (no display on a hub either)
    "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow",
    "PYVISTA_OFF_SCREEN": "true",
}
c.Spawner.args = [
    # a kernel idle for KERNEL_IDLE seconds is shut down even with its tab open: a student
    # working through the lab keeps the current notebook's kernel and the last one's
    f"--MappingKernelManager.cull_idle_timeout={KERNEL_IDLE}",
    "--MappingKernelManager.cull_interval=120",
    "--MappingKernelManager.cull_connected=True",
]
c.Spawner.start_timeout = 120  # a cold node: ipykernel, moderngl and Mesa's first load
c.Spawner.http_timeout = 60


def _lab_copy(spawner):
    """This student's copy of the lab (a callable value of Spawner.environment receives the
    spawner at spawn time; a spawner with its own homes, as in tests, has ``home_dir``)."""
    import pwd

    home = getattr(spawner, "home_dir", None) or pwd.getpwnam(spawner.user.name).pw_dir
    return f"{home}/{LAB_DIR}"


# the student's own copy of tplib and shaders/ comes first, as the README's editable install
# does: an edited shader takes effect (the hub's environment holds tplib's dependencies)
c.Spawner.environment["PYTHONPATH"] = _lab_copy
# the lab's Jupyter settings (no news pop-up, notebooks saved as committed), as binder/start
c.Spawner.environment["JUPYTER_CONFIG_PATH"] = lambda spawner: f"{_lab_copy(spawner)}/jupyter_config"

# ---- authentication: the university's (PAM by default, system users) ------------------------
c.Authenticator.allow_all = env("TPLIB_HUB_ALLOW_ALL", "") == "1"  # or c.Authenticator.allowed_users
c.Authenticator.admin_users = set(filter(None, env("TPLIB_HUB_ADMINS", "").split(",")))

# ---- the idle culler, a hub service ----------------------------------------------------------
c.JupyterHub.load_roles = [{
    "name": "jupyterhub-idle-culler-role",
    "scopes": ["list:users", "read:users:activity", "read:servers", "delete:servers"],
    "services": ["jupyterhub-idle-culler-service"],
}]
c.JupyterHub.services = [{
    "name": "jupyterhub-idle-culler-service",
    "command": [sys.executable, "-m", "jupyterhub_idle_culler",
                f"--timeout={CULL_TIMEOUT}", f"--cull-every={CULL_EVERY}"],
}]
