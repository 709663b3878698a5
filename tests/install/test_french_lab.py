"""The README's « En français » commands: the first opens JupyterLab in French on the French
edition's 00 (jupyter_config_fr/ selects fr_FR over jupyter_config/'s settings, the lab extra's
language pack translates it), the English command stays English; Binder's image has the pack
and the README says how Binder opens the French edition.  As test_first_contact runs the
English command: the README's own line, in a copy of the repository."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

import browser_harness as bh
from test_first_contact import LabCommand, readme_commands, tracked_copy

REPO = Path(__file__).resolve().parents[2]
TRANSLATION = "@jupyterlab/translation-extension:plugin"


def french_commands() -> list[str]:
    """The two indented commands under the README's « En français » heading."""
    lines = (REPO / "README.md").read_text(encoding="utf-8").splitlines()
    start = lines.index("## En français")
    block = [line.strip() for line in lines[start + 1:start + 6] if line.startswith("    ")]
    assert len(block) == 2, block
    return block


def test_the_french_commands_are_the_english_ones_with_the_french_settings_and_00():
    english, french = readme_commands()[0], french_commands()[0]
    assert french == english.replace("JUPYTER_CONFIG_PATH=jupyter_config ",
                                     "JUPYTER_CONFIG_PATH=jupyter_config_fr:jupyter_config ") \
        .replace("notebooks/00_start_here.ipynb", "notebooks/fr/00_start_here.ipynb")
    assert (REPO / "notebooks" / "fr" / "00_start_here.ipynb").is_file()
    tests = french_commands()[1].split(" && pytest ", 1)[1].split()
    assert tests and all((REPO / t).is_file() for t in tests)


def test_only_the_french_settings_choose_french_and_the_lab_extra_has_the_pack():
    french = json.loads((REPO / "jupyter_config_fr" / "labconfig" /
                         "default_setting_overrides.json").read_text())
    assert french == {TRANSLATION: {"locale": "fr_FR"}}
    english = json.loads((REPO / "jupyter_config" / "labconfig" /
                          "default_setting_overrides.json").read_text())
    assert TRANSLATION not in english
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11
    extras = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    assert any(d.startswith("jupyterlab-language-pack-fr-FR") for d in extras["lab"])


def test_binder_installs_the_pack_and_the_readme_opens_the_french_edition_there():
    assert "-e .[lab]" in (REPO / "binder" / "requirements.txt").read_text().splitlines()
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## En français"):readme.index("## What this is")]
    assert "urlpath=lab/tree/notebooks/fr/00_start_here.ipynb" in section


@pytest.fixture(scope="module")
def french_lab(tmp_path_factory):
    pytest.importorskip("jupyterlab")
    root = tracked_copy(tmp_path_factory.mktemp("french-lab") / "repo")
    server = LabCommand(root, french_commands()[0])
    yield server
    server.close()


def test_the_french_command_opens_the_french_00_with_fr_fr_as_the_language(french_lab):
    opened = french_lab.opened_url()
    assert opened.startswith(f"{french_lab.url}/lab/tree/notebooks/fr/00_start_here.ipynb"), opened
    schema = french_lab.get(f"/lab/api/settings/{TRANSLATION}")["schema"]["properties"]
    assert schema["locale"]["default"] == "fr_FR"
    # jupyter_config/'s own settings still apply beneath
    notification = french_lab.get("/lab/api/settings/@jupyterlab/apputils-extension:notification")
    assert notification["schema"]["properties"]["checkForUpdates"]["default"] is False
    packs = french_lab.get("/lab/api/translations/")["data"]
    assert "fr_FR" in packs, packs  # the language pack is installed
    french = french_lab.get("/lab/api/translations/fr_FR")["data"]
    assert french["jupyterlab"][""]["language"].startswith("fr")


needs_browser = pytest.mark.skipif(bh.skip_reason() is not None, reason=bh.skip_reason() or "")


@needs_browser
def test_the_page_is_in_french_and_shows_the_french_00(french_lab):
    browser = bh.Browser()
    page = browser.context.new_page()
    try:
        page.goto(french_lab.opened_url())
        page.wait_for_selector(".jp-Notebook", timeout=60_000)
        menus = page.locator(".lm-MenuBar-itemLabel").all_inner_texts()
        assert "Fichier" in menus and "File" not in menus, menus
        page.wait_for_selector(".jp-Notebook-cell", timeout=30_000)
        text = page.locator(".jp-Notebook").inner_text()
        # the notebook's title, and JupyterLab's own words under the last cell
        assert "00 — Pour commencer" in text and "Cliquer pour ajouter une cellule" in text
    finally:
        page.close()
        browser.close()
