#!/usr/bin/python3
"""Load-independent companion of bench_stiffness.py: instructions (valgrind callgrind) of the C++
sweep and of the Python loop of Case.stiffness over the same poses, as differences of three runs
of one driver (load only; load + sweep; load + sweep + loop), so interpreter start-up, imports
and the case load cancel.
Sample run:   PYTHONPATH=build/release/python /usr/bin/python3 bench/python/count_instructions.py
              [N=10] [MODEL...]     (an N x N alpha, beta grid; analytic and beam by default)
Expected result: per model, instructions per pose of each and their ratio (Python / C++).
"""
import os
import re
import subprocess
import sys
import tempfile

DRIVER = r'''
import sys
sys.path.insert(0, {bench!r})
import bench_stiffness as b
import stiffx
stage, model, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
text = b.CASE.read_text()
text = text[: text.find("\nsweep:")]
text += f"\nsweep:\n  - name: bench\n    grid:\n      alpha: [-40, 40, {{n}}]\n      beta: [-40, 40, {{n}}]\n"
case = stiffx.load_case(text)
if stage != "load":
    s = case.sweep("bench", models=[model], mesh="default", threads=1)
    if stage == "loop":
        b.python_loop(case, s["poses"], model, "default")
'''


def instructions(driver, stage, model, n):
    with tempfile.TemporaryDirectory() as d:
        p = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={d}/out",
                            sys.executable, driver, stage, model, str(n)],
                           capture_output=True, text=True, check=True)
    return int(re.search(r"Collected : (\d+)", p.stderr).group(1))


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    models = sys.argv[2:] or ["analytic", "beam"]
    bench = os.path.dirname(os.path.abspath(__file__))
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
        f.write(DRIVER.format(bench=bench))
    print(f"{n * n} poses; instructions per pose (callgrind)")
    print(f"{'model':10} {'C++ sweep':>12} {'Python loop':>12} {'ratio':>7}")
    for model in models:
        base, sweep, loop = (instructions(f.name, s, model, n) for s in ("load", "sweep", "loop"))
        cpp, py = (sweep - base) / n ** 2, (loop - sweep) / n ** 2
        print(f"{model:10} {cpp:12.0f} {py:12.0f} {py / cpp:7.3f}")
    os.unlink(f.name)


if __name__ == "__main__":
    main()
