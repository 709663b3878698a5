"""hub/: the one-server recipe, the Zero to JupyterHub values and bench_class agree (issue 23).

The recipe itself runs in a real hub in tests/test_hub.py; here, fast, what must be the same
in every form: the students' environment, the memory limit, the culling, the lab's folder."""
import importlib.util
import sys
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

import pytest

REPO = Path(__file__).resolve().parents[1]
HUB = REPO / "hub"
yaml = pytest.importorskip("yaml")
traitlets_config = pytest.importorskip("traitlets.config")


def _module(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _recipe(monkeypatch, spawner="systemd"):
    monkeypatch.setenv("TPLIB_HUB_SPAWNER", spawner)
    for name in ("TPLIB_HUB_MEM_LIMIT", "TPLIB_HUB_CULL_TIMEOUT", "TPLIB_KERNEL_IDLE", "TPLIB_LAB_DIR"):
        monkeypatch.delenv(name, raising=False)
    config = traitlets_config.Config()
    exec(compile((HUB / "jupyterhub_config.py").read_text(), "jupyterhub_config.py", "exec"),
         {"get_config": lambda: config})
    return config


@pytest.fixture
def bench():
    sys.path.insert(0, str(REPO / "benchmarks"))
    try:
        yield _module(REPO / "benchmarks" / "bench_class.py", "bench_class_for_test")
    finally:
        sys.path.remove(str(REPO / "benchmarks"))


@pytest.fixture
def values():
    return yaml.safe_load((HUB / "values.yaml").read_text())


def test_students_get_the_environment_bench_class_measured(monkeypatch, bench, values):
    env = _recipe(monkeypatch).Spawner.environment
    for key, value in bench.RECIPE_ENV.items():
        assert env[key] == value, key
    extra = values["singleuser"]["extraEnv"]
    # VTK's variables come from binder/start, the image's entry point (tests/test_binder.py)
    for key in ("LP_NUM_THREADS", *bench.ALLOCATOR):
        assert extra[key] == bench.RECIPE_ENV[key], key


def test_the_students_copy_comes_first(monkeypatch, values, tmp_path):
    env = _recipe(monkeypatch).Spawner.environment
    home = str(tmp_path / "ada")  # a student's home

    class Spawner:
        home_dir = home

    assert env["PYTHONPATH"](Spawner()) == f"{home}/tp-shaders"
    assert env["JUPYTER_CONFIG_PATH"](Spawner()) == f"{home}/tp-shaders/jupyter_config"
    assert values["singleuser"]["extraEnv"]["PYTHONPATH"] == "/home/jovyan/tp-shaders"


def test_memory_limit_and_culling_are_the_same_in_both_forms(monkeypatch, values):
    config = _recipe(monkeypatch)
    assert config.SystemdSpawner.mem_limit == values["singleuser"]["memory"]["limit"]
    assert config.JupyterHub.spawner_class == "systemdspawner.SystemdSpawner"
    local = _recipe(monkeypatch, "local")
    assert local.JupyterHub.spawner_class == "localprocess"
    assert local.Spawner.mem_limit == values["singleuser"]["memory"]["limit"]
    culler = next(s for s in config.JupyterHub.services if "idle-culler" in s["name"])
    assert f"--timeout={values['cull']['timeout']}" in culler["command"]
    assert f"--cull-every={values['cull']['every']}" in culler["command"]
    role = next(r for r in config.JupyterHub.load_roles if culler["name"] in r["services"])
    assert "delete:servers" in role["scopes"]
    kernels = values["singleuser"]["extraFiles"]["kernel-culling"]["data"]["MappingKernelManager"]
    for key, value in kernels.items():
        assert f"--MappingKernelManager.{key}={value}" in config.Spawner.args, key


def test_the_link_opens_the_folder_the_hub_points_at(monkeypatch, values):
    link = _module(HUB / "link.py", "hub_link")
    url = link.link("https://hub.example.edu/", "https://git.example.edu/course/tp-shaders.git")
    parts = urlsplit(url)
    assert parts.path == "/hub/user-redirect/git-pull"
    query = {k: v[0] for k, v in parse_qs(parts.query).items()}
    assert query["repo"] == "https://git.example.edu/course/tp-shaders.git"
    assert query["targetpath"] == link.LAB_DIR
    opened = "/" + query["urlpath"]
    assert opened == _recipe(monkeypatch).Spawner.default_url == values["singleuser"]["defaultUrl"]
    with pytest.raises(ValueError, match="hub must be the hub's URL"):
        link.link("hub.example.edu", "https://git.example.edu/course/tp-shaders.git")
