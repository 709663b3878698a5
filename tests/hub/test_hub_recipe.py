"""hub/: the one-server recipe, the Zero to JupyterHub values and bench_class agree.

The recipe itself runs in a real hub in tests/hub/test_hub.py; here, fast, what must be the same
in every form: the students' environment, the memory limit, the culling, the lab's folder."""
import importlib.util
import re
import sys
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

import pytest

REPO = Path(__file__).resolve().parents[2]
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
    # VTK's variables come from binder/start, the image's entry point (tests/install/test_binder.py)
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


def _numbers(text: str) -> list[float]:
    return [float(n) for n in re.findall(r"\d+(?:\.\d+)?", text)]


def _sizing_table(readme: str):
    """hub/README's bench_class table: {notebook: (peak, final, final private)} for the recipe
    (the bold numbers), and the server's (final, private)."""
    rows, server = {}, None
    for line in readme.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and re.match(r"\d\d_", cells[0]):
            peak, final = (float(re.search(r"\*\*(\d+)\*\*", c).group(1)) for c in cells[1:3])
            rows[cells[0]] = (peak, final, float(cells[3]))
        elif len(cells) == 5 and cells[0].startswith("the single-user server"):
            server = (float(cells[2]), float(cells[3]))
    return rows, server


def test_the_class_size_in_the_readmes_is_bench_class_of_their_table(bench):
    """hub/README's class size is bench_class's class_size of the table it prints, and the
    README's 'Teaching with tplib' quotes the same numbers."""
    hub_readme = (HUB / "README.md").read_text()
    rows, server = _sizing_table(hub_readme)
    assert len(rows) >= 8 and server, "the table of bench_class's rows is in hub/README.md"
    measured = [{"notebook": name, "peak MiB": p, "final MiB": f, "final anon MiB": a,
                 "CPU s": 1.0, "wall s": 1.0} for name, (p, f, a) in rows.items()]
    size = bench.class_size(measured, {"final MiB": server[0], "final anon MiB": server[1]})
    whole = next(line for line in hub_readme.splitlines() if line.startswith("| whole RSS"))
    s, p, f, per_student, students = _numbers(whole.split("|", 2)[1]) + _numbers(whole.split("|", 2)[2])
    assert (s, p, f) == (server[0], max(r[0] for r in rows.values()), max(r[1] for r in rows.values()))
    assert per_student == round(size["per student MiB"])
    assert students == size["by memory"]
    shared = next(line for line in hub_readme.splitlines() if line.startswith("| libraries' pages"))
    private, students_private = _numbers(shared.split("|", 2)[2])
    assert private == round(size["private MiB"])
    assert students_private == size["by private memory"]
    readme = (REPO / "README.md").read_text()
    section = readme[readme.index("## Teaching with tplib"):]
    head = next(line for line in section.splitlines() if line.startswith("| notebook |"))
    peaks = next(line for line in section.splitlines() if line.startswith("| kernel peak MiB"))
    finals = next(line for line in section.splitlines() if line.startswith("| after the last cell"))
    names = [c.strip() for c in head.strip("|").split("|")][1:]
    notebooks = [name for name in names if name != "server"]
    assert len(_numbers(peaks)) == len(notebooks) >= 8
    for name, peak, final in zip(notebooks, _numbers(peaks), _numbers(finals)):
        row = next(v for k, v in rows.items() if k.startswith(name))
        assert (peak, final) == row[:2], name
    assert _numbers(finals)[names.index("server")] == server[0]  # no peak: the server's RSS
    assert f"({int(students)} by the numbers, {int(students_private)} counting" in " ".join(section.split())
