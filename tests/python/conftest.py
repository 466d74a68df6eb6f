"""Shared fixtures of the Python module's tests (tests/python/CMakeLists.txt runs them under ctest
with PYTHONPATH at the module's build folder, STIFFX_BIN the CLI and STIFFX_SOURCE_DIR the tree)."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("STIFFX_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
CASES = sorted((SOURCE_DIR / "cases").glob("*.yaml"))
BAD_INPUTS = SOURCE_DIR / "tests" / "bad_inputs"


def stiffx_bin():
    return os.environ.get("STIFFX_BIN", str(SOURCE_DIR / "build/release/crossval/stiffx"))


@pytest.fixture(scope="session")
def cli_results(tmp_path_factory):
    """results.json of every case in cases/ from one `stiffx run` of the CLI, by case file name:
    the analytic and beam models at the quick mesh, without the convergence study or modes
    (neither changes K; both only cost time)."""
    out = tmp_path_factory.mktemp("cli")
    cmd = [stiffx_bin(), "run", *map(str, CASES), "--models", "analytic,beam", "--mesh", "quick",
           "--convergence", "0", "--modes", "0", "--out", str(out)]
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    results = {}
    for f in out.glob("*/results.json"):
        with open(f) as fh:
            r = json.load(fh)  # Python's json reads the shortest round-trip form exactly
        results[pathlib.Path(r["file"]).name] = r
    assert len(results) == len(CASES)
    return results
