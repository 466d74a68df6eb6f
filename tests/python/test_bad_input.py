"""Bad input through Python gives the CLI's error: the same file:line:field message as
`stiffx run` prints (its stderr line "error: ..."), and CaseError's .file, .line and .field as
the bad-input corpus states them (tests/bad_inputs/*.expect)."""
import subprocess

import pytest

import stiffx
from conftest import BAD_INPUTS, stiffx_bin

FILES = ["083_unknown_top_level_key",  # an unknown key
         "022_E_above_ceiling",        # a value out of its bounds
         "143_yaml_unclosed_flow"]     # a YAML syntax error


def expected(stem):
    fields = dict(l.split(": ", 1) for l in (BAD_INPUTS / f"{stem}.expect").read_text().splitlines())
    return int(fields["line"]), ("" if fields["field"] == "-" else fields["field"]), fields["phrase"]


def cli_error(path, tmp_path):
    p = subprocess.run([stiffx_bin(), "run", str(path), "--models", "analytic", "--out",
                        str(tmp_path / "out")], capture_output=True, text=True)
    assert p.returncode == 1
    return [l[len("error: "):] for l in p.stderr.splitlines() if l.startswith("error: ")][0]


@pytest.mark.parametrize("stem", FILES)
def test_bad_case_file_raises_case_error_with_the_cli_message(stem, tmp_path):
    path = BAD_INPUTS / f"{stem}.yaml"
    line, field, phrase = expected(stem)
    with pytest.raises(stiffx.CaseError) as e:
        stiffx.load_case(str(path))
    assert str(e.value) == cli_error(path, tmp_path)
    assert (e.value.file, e.value.line, e.value.field) == (str(path), line, field)
    assert phrase in str(e.value)


@pytest.mark.parametrize("stem", FILES)
def test_bad_yaml_text_names_the_same_line_and_field(stem):
    path = BAD_INPUTS / f"{stem}.yaml"
    line, field, _ = expected(stem)
    with pytest.raises(stiffx.CaseError) as e:
        stiffx.load_case(path.read_text())
    assert (e.value.file, e.value.line, e.value.field) == ("<string>", line, field)


def test_case_error_is_a_stiffx_error_and_a_runtime_error():
    assert issubclass(stiffx.CaseError, stiffx.Error)
    assert issubclass(stiffx.Error, RuntimeError)


def test_missing_file_raises_case_error(tmp_path):
    with pytest.raises(stiffx.CaseError):
        stiffx.load_case(str(tmp_path / "none.yaml"))


@pytest.mark.parametrize("options", [dict(models=["analytic", "bem"]), dict(models=[]),
                                     dict(models=["beam", "beam"]), dict(mesh="coarse"),
                                     dict(convergence=2), dict(modes=101)])
def test_bad_run_options_are_refused_before_any_model_runs(options):
    # The command line's refusals (apps/cli_checks.cpp) as ValueError: none reaches the library.
    case = stiffx.load_case(str(BAD_INPUTS.parent.parent / "cases" / "stewart_6sps.yaml"))
    with pytest.raises(ValueError):
        case.run(**options)
