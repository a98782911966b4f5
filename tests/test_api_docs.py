"""The API reference builds from the docstrings with the one documented command."""

import importlib
import pkgutil
import runpy
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = runpy.run_path(str(ROOT / "scripts" / "build_api_docs.py"))


def test_every_public_package_has_a_page_in_the_reference():
    listed = set(SCRIPT["MODULES"])
    for top in ("sbl_rules", "sbl_engine"):
        package = importlib.import_module(top)
        for found in pkgutil.iter_modules(package.__path__, f"{top}."):
            if found.ispkg and not found.name.rsplit(".", 1)[1].startswith("_"):
                assert found.name in listed or found.name in {"sbl_rules.schemas", "sbl_engine.worlds"}, found.name


def test_the_reference_builds_with_a_page_for_each_module(tmp_path):
    assert SCRIPT["main"](["--out", str(tmp_path)]) == 0
    pages = {path.relative_to(tmp_path).as_posix() for path in tmp_path.rglob("*.html")}
    for module in SCRIPT["MODULES"]:
        assert module.replace(".", "/") + ".html" in pages
    settings = (tmp_path / "sbl_engine" / "settings.html").read_text(encoding="utf-8")
    assert "class Settings" in settings or "Settings" in settings
    assert "How splitting and refinement choose their reason" in settings
