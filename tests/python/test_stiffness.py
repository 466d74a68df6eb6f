"""Case.stiffness, the per-pose path (a sweep point's stages, crossval/stages/sweep.hpp), gives
at the home pose the K of Case.run bit for bit; its array and dict forms agree."""
import numpy as np
import pytest

import stiffx
from conftest import CASES

MODELS = ["analytic", "beam"]


@pytest.fixture(scope="module")
def cases():
    return {f.name: stiffx.load_case(str(f)) for f in CASES}


@pytest.mark.parametrize("case", [f.name for f in CASES])
@pytest.mark.parametrize("model", MODELS)
def test_stiffness_at_the_home_pose_equals_run_bit_for_bit(case, model, cases):
    c = cases[case]
    K_run = c.run(models=[model], mesh="quick", convergence=0, modes=0).K[model]
    # Twice: the second call reuses the kept workspace (the beam's symbolic analysis).
    for _ in range(2):
        assert np.array_equal(c.stiffness(c.home_pose, model=model, mesh="quick"), K_run)


@pytest.mark.parametrize("case", [f.name for f in CASES])
def test_array_pose_is_the_home_pose_coordinates_in_order(case, cases):
    c = cases[case]
    x = np.array([c.home_pose[k] for k in c.pose_coordinates])
    assert np.array_equal(c.stiffness(x, model="analytic"), c.stiffness(c.home_pose, model="analytic"))


def test_stiffness_changes_with_the_pose_and_returns_to_home():
    c = stiffx.load_case(str(next(f for f in CASES if "2rpu2spr" in f.name)))
    home = c.stiffness({}, model="beam", mesh="quick")
    tilted = c.stiffness({"alpha": 0.2}, model="beam", mesh="quick")
    assert not np.array_equal(home, tilted)
    assert np.array_equal(c.stiffness({}, model="beam", mesh="quick"), home)


def test_bad_pose_arguments_raise_value_error(cases):
    c = cases[CASES[0].name]
    with pytest.raises(ValueError):
        c.stiffness({"alfa": 0.1})
    with pytest.raises(ValueError):
        c.stiffness(np.zeros(len(c.pose_coordinates) + 1))
    with pytest.raises(ValueError):
        c.stiffness({"x": float("nan")})
    with pytest.raises(ValueError):
        c.stiffness({}, model="nonsense")


def zhang_with_grid(n_alpha, n_beta):
    """The Zhang 2RPU-2SPR case with a small alpha, beta grid as its only sweep (YAML text)."""
    text = next(f for f in CASES if "2rpu2spr" in f.name).read_text()
    text = text[: text.find("\nsweep:")]
    text += (f"\nsweep:\n  - name: small\n    grid:\n      alpha: [-30, 30, {n_alpha}]\n"
             f"      beta: [-20, 20, {n_beta}]\n")
    return stiffx.load_case(text)


@pytest.mark.parametrize("model", MODELS)
def test_stiffness_over_a_sweeps_poses_equals_the_sweep_bit_for_bit(model):
    c = zhang_with_grid(4, 3)
    s = c.sweep("small", models=[model], mesh="quick", threads=1)
    K = s[model]["K"]
    assert K.shape == (12, 6, 6)
    assert s[model]["ok"].all() and s["placed"].all()
    assert len(s["poses"]) == 12
    for i, pose in enumerate(s["poses"]):  # each point's given coordinates, as the sweep has them
        assert np.array_equal(c.stiffness(pose, model=model, mesh="quick"), K[i])


def test_sweep_returns_indices_by_name_and_one_row_per_point():
    c = zhang_with_grid(2, 2)
    s = c.sweep("small", models=["analytic"], threads=2)
    a = s["analytic"]
    assert a["K"].shape == (4, 6, 6) and s["coordinates"].shape == (4, 6)
    dofs = ["1", "2", "3", "4", "5", "6"]
    for i in range(4):
        for d, name in enumerate(dofs):  # the sweep outputs' columns (sweep_columns), exactly
            assert a[f"K{name}{name}"][i] == a["K"][i, d, d]
            assert a[f"invC{name}{name}"][i] == 1 / a["C"][i, d, d]
        # The largest eigenvalue is perfectly conditioned: Eigen's and LAPACK's agree to a few
        # ulps of it (6 eps relative bounds the round-off of a 6×6 symmetric solver); 1e-12.
        assert a["eig_max"][i] == pytest.approx(np.linalg.eigvalsh(a["K"][i]).max(), rel=1e-12)
    with pytest.raises(ValueError):
        c.sweep("nonsense")
