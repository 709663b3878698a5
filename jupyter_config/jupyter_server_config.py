"""The Jupyter server's settings for this repository.

Read when ``JUPYTER_CONFIG_PATH`` names this folder: the README's lab command, ``binder/start``
and the browser tests set it.  ``labconfig/default_setting_overrides.json`` beside this file holds
the JupyterLab settings (no news pop-up, no update check).

Why a contents manager class rather than ``c.ContentsManager.pre_save_hook``: the server applies
its configuration to the contents manager more than once (an extension such as notebook_shim
loads more config files after the manager exists), and each time the ``pre_save_hook`` trait is
set again, jupyter_server warns "Overriding existing pre_save_hook".  A hook registered once,
when the manager is made, is not configuration and is not applied twice.
"""
from jupyter_server.serverapp import ServerApp
from traitlets.utils.importstring import import_item


def _without_python_version(model, **_):
    """Save a notebook without the Python version JupyterLab copies into ``language_info``.

    Everything else JupyterLab writes is what ``tools/normalise_notebooks.py`` commits; the
    version is the one part that depends on the student's machine, so without this a save on
    another Python than the committed one would show up in ``git status``.
    """
    if model.get("type") == "notebook":
        model["content"].get("metadata", {}).get("language_info", {}).pop("version", None)


def _default_contents_manager():
    """The class the server would use without this file (jupyter_server's default)."""
    default = ServerApp.contents_manager_class.default_value
    return import_item(default) if isinstance(default, str) else default


class CommittedFormContentsManager(_default_contents_manager()):
    """The server's default contents manager, saving notebooks without the Python version."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.register_pre_save_hook(_without_python_version)


c = get_config()  # noqa: F821 (defined by the traitlets config loader)
c.ServerApp.contents_manager_class = CommittedFormContentsManager
