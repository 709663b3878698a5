"""The Jupyter server's settings for this repository.

Read when ``JUPYTER_CONFIG_PATH`` names this folder: the README's lab command, ``binder/start``
and the browser tests set it.  ``labconfig/default_setting_overrides.json`` beside this file holds
the JupyterLab settings (no news pop-up, no update check).
"""


def _without_python_version(model, **_):
    """Save a notebook without the Python version JupyterLab copies into ``language_info``.

    Everything else JupyterLab writes is what ``tools/normalise_notebooks.py`` commits; the
    version is the one part that depends on the student's machine, so without this a save on
    another Python than the committed one would show up in ``git status``.
    """
    if model.get("type") == "notebook":
        model["content"].get("metadata", {}).get("language_info", {}).pop("version", None)


c = get_config()  # noqa: F821 (defined by the traitlets config loader)
c.ContentsManager.pre_save_hook = _without_python_version
