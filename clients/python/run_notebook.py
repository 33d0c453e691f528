"""Executes a notebook headless (nbclient, the python3 kernel of this interpreter) and fails on
the first cell that raises: `python run_notebook.py examples/design_comparison.ipynb`. The suite
runs the example against a live server (DPCAP_URL, DPCAP_TOKEN in the environment)."""

import sys

import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError


def main(path: str) -> int:
    notebook = nbformat.read(path, as_version=4)
    try:
        NotebookClient(notebook, timeout=900, kernel_name="python3").execute()
    except CellExecutionError as error:
        print(f"{path}: a cell failed\n{error}", file=sys.stderr)
        return 1
    cells = sum(1 for cell in notebook.cells if cell.cell_type == "code")
    print(f"{path}: {cells} code cells ran")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
