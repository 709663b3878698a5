"""The picture widget's files (tplib.display.picture_widget): anywidget is given paths, and the
one module it loads (static/widget.js) is the bundle of its sources (picture.js, preview.js,
messages.json) as tools/bundle_widget.py writes it; the bundler refuses what it cannot bundle."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("bundle_widget", ROOT / "tools" / "bundle_widget.py")
bundle_widget = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bundle_widget)


def test_the_widget_module_is_the_bundle_of_its_sources():
    from tplib.display import picture_widget

    widget_js = picture_widget.STATIC / "widget.js"
    assert widget_js.read_text() == bundle_widget.bundle(), (
        "static/widget.js is not the bundle of picture.js, preview.js and messages.json: "
        "run python tools/bundle_widget.py")
    picture = picture_widget.Picture()
    try:
        assert picture._esm == widget_js.read_text()
        assert picture._css == (picture_widget.STATIC / "picture.css").read_text()
    finally:
        picture.close()


def test_the_bundle_holds_each_module_once_and_no_import(tmp_path):
    text = bundle_widget.bundle()
    assert text.count("// ---- preview.js") == 1 and text.count("// ---- picture.js") == 1
    assert "\nimport " not in text and text.count("\nexport ") == 1  # picture.js's default
    assert "const MESSAGES = {" in text


@pytest.mark.parametrize("sources, match", [
    ({"a.js": 'import { f } from "./b.js";\nexport default {};\n',
      "b.js": "export function g() {}\n"}, "does not export"),
    ({"a.js": 'import { f } from "./b.js";\nfunction f() {}\nexport default {};\n',
      "b.js": "export function f() {}\n"}, "declared at the top of both"),
    ({"a.js": 'import b from "./b.js";\nexport default {};\n', "b.js": "export default 1;\n"},
     "only named imports"),
    ({"a.js": 'import { f } from "./b.js";\nexport function g() {}\nexport default {};\n',
      "b.js": 'import { g } from "./a.js";\nexport function f() {}\n'}, "circular"),
    ({"a.js": 'import { f } from "./b.js";\nexport default {};\n',
      "b.js": "export function f() {}\nexport { f as h };\n"}, "only `export"),
])
def test_the_bundler_refuses_what_it_cannot_bundle(tmp_path, sources, match):
    for name, text in sources.items():
        (tmp_path / name).write_text(text)
    with pytest.raises(ValueError, match=match):
        bundle_widget.bundle(tmp_path, "a.js")
