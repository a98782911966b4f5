"""The Python examples of the settings and worlds pages run as written, from any folder."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = ("docs/settings.md", "docs/worlds.md")
BLOCKS = [
    (page, index, block)
    for page in PAGES
    for index, block in enumerate(re.findall(r"```python\n(.*?)```", (ROOT / page).read_text(encoding="utf-8"), re.S))
]


def test_each_page_has_an_example():
    assert {page for page, _, _ in BLOCKS} == set(PAGES)


@pytest.mark.parametrize(("page", "index", "block"), BLOCKS, ids=lambda value: str(value)[:20])
def test_each_example_runs_from_another_folder(page, index, block, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    exec(compile(block, f"{page} python block {index + 1}", "exec"), {})
    assert capsys.readouterr().out.strip()
