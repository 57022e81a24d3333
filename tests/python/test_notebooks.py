"""The notebooks of examples/notebooks run top to bottom without an error (nbclient)."""

import os

import nbformat
import pytest
from nbclient import NotebookClient

from conftest import SOURCE_DIR

NOTEBOOKS = ["quickstart", "uav_paper"]


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_runs(name, binary_dir):
    path = SOURCE_DIR / "examples" / "notebooks" / f"{name}.ipynb"
    nb = nbformat.read(path, as_version=4)
    assert any(cell.cell_type == "code" for cell in nb.cells)
    os.environ.setdefault("MPLBACKEND", "Agg")
    client = NotebookClient(nb, timeout=600, kernel_name="python3", allow_errors=False,
                            resources={"metadata": {"path": str(binary_dir)}})
    client.execute()  # raises CellExecutionError on the first failing cell
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    assert any(o.get("output_type") in ("display_data", "execute_result") for o in outputs)
    nbformat.write(nb, binary_dir / f"{name}.executed.ipynb")
