"""The errata page (book/errata.md) is an executable MyST notebook: its numbers are computed at
build time and pasted with myst-nb's glue. Checked here without building the book."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest
from jupyter_client.manager import KernelManager
from myst_nb.core.read import read_myst_markdown_notebook
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "book" / "errata.md"


def _notebook():
    return read_myst_markdown_notebook(PAGE.read_text(encoding="utf-8"), path=PAGE)


def _pasted(nb) -> set:
    text = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    return set(re.findall(r"\{glue:md\}`([^`:]+)`", text))


def _glued_in_source(nb) -> set:
    code = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
    return set(re.findall(r"""put\("([^"]+)",""", code))


def test_errata_page_is_a_notebook_with_a_kernel():
    nb = _notebook()
    assert nb.metadata["kernelspec"]["name"] == "python3"
    assert sum(c.cell_type == "code" for c in nb.cells) >= 5
    assert nb.cells[0].source.startswith("# Errata")


def test_every_pasted_number_is_glued_and_every_glued_number_is_pasted():
    nb = _notebook()
    pasted, glued = _pasted(nb), _glued_in_source(nb)
    assert pasted and pasted == glued, (pasted - glued, glued - pasted)


def test_new_errata_items_are_listed():
    text = PAGE.read_text(encoding="utf-8")
    for needle in ("(4.22) divides by $U_L$", "(4.38): the damping term is quadratic",
                   "(4.8) writes $\\delta_{rL}$ for $\\delta_{rF}$"):  # fmt: skip
        assert needle in text, needle


@pytest.mark.notebook
def test_errata_page_executes_and_glues_every_number(monkeypatch, tmp_path):
    monkeypatch.setenv("AUVLIB_FAST", "1")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    nb = _notebook()
    km = KernelManager(kernel_name="python3", transport="ipc", ip=str(tmp_path / "kernel"))
    client = NotebookClient(
        nb,
        km=km,
        timeout=600,
        kernel_name="python3",
        resources={"metadata": {"path": str(PAGE.parent)}},
        env={**os.environ},
    )
    client.execute()
    glued, streams = set(), []
    for c in nb.cells:
        if c.cell_type != "code":
            continue
        for o in c.outputs:
            if o.output_type == "error":
                pytest.fail(f"{o.ename}: {o.evalue}")
            if o.output_type == "stream":
                streams.append(o.text)
            name = o.get("metadata", {}).get("scrapbook", {}).get("name")
            if name:
                glued.add(name)
                md = o["data"]["application/papermill.record/text/markdown"]
                assert md and "nan" not in md.lower(), (name, md)
    assert glued == _pasted(nb)
    assert streams == [], "the page prints (or warns): " + "".join(streams)[:500]
