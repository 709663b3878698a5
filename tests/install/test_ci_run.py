"""``.ci/run`` installs into a virtual environment of its own, not into whatever Python comes
first on PATH, and runs the README's test command with that environment's tools."""
import os
import shutil
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

# python3 stands in for the real one: `python3 -m venv DIR` makes DIR/bin/{python,pip,pytest},
# each logging which program ran; pytest fails, so .ci/run stops after the README's command
_PYTHON3 = """#!/bin/bash
if [ "$1 $2" = "-m venv" ]; then
  mkdir -p "$3/bin"
  for tool in python pip pytest; do
    printf '#!/bin/bash\\necho "%s/bin/%s $*" >> "$CI_LOG"\\n' "$3" "$tool" > "$3/bin/$tool"
    chmod +x "$3/bin/$tool"
  done
  echo 'exit 1' >> "$3/bin/pytest"
  exit 0
fi
echo "system python3 $*" >> "$CI_LOG"
"""


def test_ci_installs_and_tests_inside_its_own_venv(tmp_path):
    repo = tmp_path / "repo"
    (repo / ".ci").mkdir(parents=True)
    shutil.copy(REPO / ".ci" / "run", repo / ".ci" / "run")
    (repo / "binder").mkdir()
    (repo / "binder" / "apt.txt").write_text("")
    stubs = tmp_path / "stubs"
    stubs.mkdir()
    for name, text in (("python3", _PYTHON3), ("apt-get", "#!/bin/bash\nexit 0\n"),
                       ("pip", '#!/bin/bash\necho "system pip $*" >> "$CI_LOG"\n'),
                       ("pytest", '#!/bin/bash\necho "system pytest $*" >> "$CI_LOG"\n')):
        (stubs / name).write_text(text)
        (stubs / name).chmod(0o755)
    log, venv = tmp_path / "log", tmp_path / "venv"
    env = {**os.environ, "PATH": f"{stubs}:/usr/bin:/bin", "CI_LOG": str(log),
           "TPLIB_CI_VENV": str(venv)}
    env.pop("CI", None)
    proc = subprocess.run(["bash", str(repo / ".ci" / "run")], env=env, capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode != 0  # the stand-in pytest failed, and .ci/run says so
    ran = log.read_text().splitlines()
    assert ran[0] == f'{venv}/bin/pip install -e .[test]', ran
    assert ran[1].startswith(f"{venv}/bin/pytest"), ran
    assert not any(line.startswith("system") for line in ran), ran
