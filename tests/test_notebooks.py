"""Every notebook in notebooks/ runs top to bottom (quick budgets) in the venv's own kernel."""

from __future__ import annotations

import sys
from pathlib import Path

import nbformat
import pytest
from jupyter_client.kernelspec import KernelSpecManager
from nbclient import NotebookClient

from regrasp_tamp.paths import REPO_ROOT

NOTEBOOKS = sorted((REPO_ROOT / "notebooks").glob("*.ipynb"))
KERNEL = "python3"


@pytest.fixture
def venv_kernel(monkeypatch):
    """Pick the python3 kernelspec installed in this interpreter's prefix, ahead of any user one."""
    monkeypatch.setenv("JUPYTER_PATH", str(Path(sys.prefix) / "share" / "jupyter"))
    monkeypatch.setenv("REGRASP_NOTEBOOK_QUICK", "1")
    monkeypatch.delenv("MPLBACKEND", raising=False)  # ipykernel then picks the inline backend
    spec = KernelSpecManager().get_kernel_spec(KERNEL)
    assert Path(spec.resource_dir).resolve().is_relative_to(Path(sys.prefix).resolve()), (
        f"kernel '{KERNEL}' is {spec.resource_dir}, not this venv's: run `{sys.executable} -m ipykernel "
        "install --sys-prefix`")
    # jupyter_client runs an argv of plain "python" with sys.executable, i.e. this venv's interpreter
    assert spec.argv[0] in ("python", "python3", sys.executable), spec.argv
    return KERNEL


def test_notebooks_are_committed_clean():
    assert {"01_scene_cameras_point_clouds.ipynb", "02_placement_sampler.ipynb"} <= {p.name for p in NOTEBOOKS}
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        nbformat.validate(nb)
        code = [c for c in nb.cells if c.cell_type == "code"]
        assert code and all(not c.outputs and c.execution_count is None for c in code), f"{path.name}: outputs"
        assert sum(c.cell_type == "markdown" for c in nb.cells) >= len(code) // 2, f"{path.name}: explain the steps"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_runs(path, venv_kernel):
    nb = nbformat.read(path, as_version=4)
    nb.cells.append(nbformat.v4.new_code_cell("import sys; print(sys.prefix, end='')"))  # which environment ran it
    NotebookClient(nb, kernel_name=venv_kernel, timeout=600, resources={"metadata": {"path": str(REPO_ROOT)}}).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    errors = [o for o in outputs if o.output_type == "error"]
    assert not errors, errors
    figures = [o for o in outputs if o.output_type == "display_data" and "image/png" in o.get("data", {})]
    assert figures, f"{path.name} drew no figure"
    assert nb.cells[-1].outputs[0].text == sys.prefix, "the kernel did not run in this venv"
