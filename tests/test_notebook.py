"""docs/lesson.ipynb runs from top to bottom, and is stored without stale outputs."""

import pathlib

import nbformat
from nbclient import NotebookClient

NOTEBOOK = pathlib.Path(__file__).resolve().parent.parent / "docs" / "lesson.ipynb"


def test_the_stored_notebook_has_no_outputs():
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    for cell in notebook.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None, "clear the outputs before committing"


def test_the_lesson_runs_and_shows_tables_a_plot_and_latex(tmp_path):
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    NotebookClient(notebook, timeout=900, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
                   ).execute()
    outputs = [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    data = [o.get("data", {}) for o in outputs]
    assert sum("text/html" in d for d in data) >= 4  # the drop, the frame, the pendulum, Reich
    assert any("image/png" in d for d in data)  # the sweep's picture
    assert any("text/latex" in d for d in data)  # the derivation
    printed = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert "east 15.5" in printed and "°/h" in printed
    # the headline is the spherical Earth's 10.9 µm, the model to trust, not the uniform model's 4.07 µm
    first = printed.splitlines()[0]
    assert "south 10.86 µm" in first and "spherical Earth" in first
