"""Case.run gives the numbers of `stiffx run` bit for bit (the CLI's results.json as the
reference: the same crossval::run_case through another front end)."""
import numpy as np
import pytest

import stiffx
from conftest import CASES

MODELS = ["analytic", "beam"]


@pytest.fixture(scope="module")
def python_runs():
    return {f.name: stiffx.load_case(str(f)).run(models=MODELS, mesh="quick", convergence=0, modes=0)
            for f in CASES}


@pytest.mark.parametrize("case", [f.name for f in CASES])
@pytest.mark.parametrize("model", MODELS)
def test_k_and_c_from_python_equal_results_json_bit_for_bit(case, model, cli_results, python_runs):
    ref = cli_results[case]["models"][model]
    r = python_runs[case]
    assert r.status[model] == ref["status"]
    for name, mine in (("K", r.K[model]), ("C", r.C[model])):
        assert mine.dtype == np.float64 and mine.shape == (6, 6)
        # Exact equality: no tolerance, the same doubles.
        assert np.array_equal(mine, np.array(ref[name], dtype=np.float64)), (case, model, name)


@pytest.mark.parametrize("case", [f.name for f in CASES])
def test_checks_are_the_checks_of_results_json(case, cli_results, python_runs):
    assert python_runs[case].checks == cli_results[case]["checks"]


def test_result_arrays_are_owned_copies(python_runs):
    r = python_runs[CASES[0].name]
    K = r.K["beam"]
    assert K.flags.owndata and K.flags.writeable
    before = K.copy()
    K[0, 0] = -1.0  # changes this array only
    assert r.K["beam"] is K  # the dict holds the one copy handed out ...
    r2 = stiffx.load_case(str(CASES[0])).run(models=["beam"], mesh="quick", convergence=0, modes=0)
    assert np.array_equal(r2.K["beam"], before)  # ... and no C++ memory was written through it


def test_models_not_requested_have_no_matrix_and_say_so(python_runs):
    r = python_runs[CASES[0].name]
    assert "solid" not in r.K
    assert r.status["solid"] == r.json["models"]["solid"]["status"]


@pytest.mark.parametrize("case", [f.name for f in CASES])
def test_result_json_is_results_json(case, cli_results, python_runs):
    # results.json holds no wall time, so two runs of one case write the same document.
    assert python_runs[case].json == cli_results[case]


def test_modes_are_the_frequencies_of_results_json(tmp_path):
    import json
    import subprocess
    from conftest import stiffx_bin
    f = next(f for f in CASES if "2rpu2spr" in f.name)  # a case with a modal: block
    subprocess.run([stiffx_bin(), "run", str(f), "--models", "analytic,beam", "--mesh", "quick",
                    "--convergence", "0", "--modes", "3", "--out", str(tmp_path)], check=True,
                   capture_output=True)
    ref = json.loads(next(tmp_path.glob("*/results.json")).read_text())
    r = stiffx.load_case(str(f)).run(models=MODELS, mesh="quick", convergence=0, modes=3)
    for model in MODELS:
        modes = ref["models"][model]["modes"]
        assert len(r.modes[model]) == len(modes) and len(modes) >= 3
        assert np.array_equal(r.modes[model], [m["frequency_hz"] for m in modes])
        assert np.array_equal(r.mode_twists[model], [m["platform_twist"] for m in modes])
