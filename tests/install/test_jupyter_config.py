"""The shipped server config (jupyter_config/) is applied once, without a warning, and saves
notebooks without the Python version."""
import asyncio
import copy
import inspect
import json
import warnings
from pathlib import Path

import nbformat
from jupyter_server.serverapp import ServerApp
from traitlets.config.loader import PyFileConfigLoader
from traitlets.utils.importstring import import_item

REPO = Path(__file__).resolve().parents[2]


def _config():
    return PyFileConfigLoader("jupyter_server_config.py",
                              path=str(REPO / "jupyter_config")).load_config()


def _manager(root):
    """The contents manager the server makes with this config (its default class unless the
    config names one)."""
    config = _config()
    cls = (config.ServerApp.contents_manager_class
           if "contents_manager_class" in config.ServerApp else ServerApp.contents_manager_class.default_value)
    cls = import_item(cls) if isinstance(cls, str) else cls
    return cls(config=config, root_dir=str(root)), config


def test_applying_the_config_again_warns_nothing(tmp_path):
    # what the server does when an extension (notebook_shim) loads more config files after
    # the contents manager exists: the manager's config is set again
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        manager, config = _manager(tmp_path)
        again = copy.deepcopy(config)
        again.ServerApp.port_retries = 1  # a change, so that traitlets re-applies it
        manager.config = again


def test_a_saved_notebook_has_no_python_version(tmp_path):
    manager, _ = _manager(tmp_path)
    nb = nbformat.v4.new_notebook()
    nb.metadata["language_info"] = {"name": "python", "version": "3.99.1"}
    saved = manager.save({"type": "notebook", "format": "json", "content": nb}, "a.ipynb")
    if inspect.isawaitable(saved):
        asyncio.run(saved)
    written = json.loads((tmp_path / "a.ipynb").read_text())
    assert written["metadata"]["language_info"] == {"name": "python"}
