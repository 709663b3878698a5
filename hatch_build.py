"""Hatch build hook: pack the teacher's key (``teacher/key/``) into ``tplib/student/_key.bin`` inside the
wheel, so that an installed tplib has its key without a file that shows it when opened.

The packed file is written in a temporary folder and force-included into the wheel only: the
source tree never holds it.  An editable install reads ``teacher/key/`` itself (see
:mod:`tplib.student.key`) and gets nothing packed.
"""
from __future__ import annotations

import importlib.util
import tempfile
from pathlib import Path

from hatchling.builders.hooks.plugin.interface import BuildHookInterface


def _key_module(root: Path):
    """tplib/student/key.py of the tree being built, loaded on its own (it needs only the standard
    library; tplib itself is not importable while it is being built)."""
    spec = importlib.util.spec_from_file_location("_tplib_key", root / "tplib" / "student" / "key.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def pack_key(root: Path, out: Path) -> Path:
    """Write the packed key of the tree at ``root`` to the folder ``out``; its path.

    Raises
    ------
    FileNotFoundError
        The tree has no ``teacher/key/`` folder, or it holds no key file.
    """
    key = _key_module(root)
    folder = root / "teacher" / "key"
    files = key.read_folder(folder) if folder.is_dir() else {}
    if not files:
        raise FileNotFoundError(f"no teacher's key to pack: {folder} holds no qNN.glsl, .py or "
                                ".json file")
    target = out / key.PACKED.name
    target.write_bytes(key.pack(files))
    return target


class KeyBuildHook(BuildHookInterface):
    PLUGIN_NAME = "custom"

    def initialize(self, version, build_data):
        if self.target_name != "wheel" or version == "editable":
            return
        self._folder = tempfile.TemporaryDirectory(prefix="tplib-key-")
        packed = pack_key(Path(self.root), Path(self._folder.name))
        build_data["force_include"][str(packed)] = "tplib/student/_key.bin"

    def finalize(self, version, build_data, artifact_path):
        folder = getattr(self, "_folder", None)
        if folder is not None:
            folder.cleanup()
