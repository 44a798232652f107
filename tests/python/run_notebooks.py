"""Executes every notebook of a folder with `jupyter nbconvert --execute` (a cell that raises
fails the run), in a copy under the output folder so the files they write stay out of the
source tree. Usage: run_notebooks.py NOTEBOOKS_DIR OUTPUT_DIR"""
import shutil
import subprocess
import sys
from pathlib import Path

source, out = Path(sys.argv[1]), Path(sys.argv[2])
notebooks = sorted(source.glob("*.ipynb"))
if len(notebooks) < 2:
    sys.exit(f"expected at least two notebooks in {source}, found {len(notebooks)}")
shutil.rmtree(out, ignore_errors=True)
out.mkdir(parents=True)
failed = []
for notebook in notebooks:
    copy = out / notebook.name
    shutil.copy(notebook, copy)
    command = [sys.executable, "-m", "jupyter", "nbconvert", "--execute", "--to", "notebook",
               "--ExecutePreprocessor.timeout=600", "--output-dir", str(out / "executed"), str(copy)]
    print(" ".join(command), flush=True)
    if subprocess.run(command, cwd=out).returncode != 0:
        failed.append(notebook.name)
if failed:
    sys.exit("notebooks that failed: " + ", ".join(failed))
print(f"{len(notebooks)} notebooks executed")
