"""docs/tutorial.md: every ``bash`` block runs, in order, in a temporary copy of the project.

The first block (clone and install, preceded by ``<!-- tutorial-test: setup -->``) is replaced by
the copy and this interpreter's environment. A block whose first line is ``# needs: <feature>`` is
skipped, with a note in the test report, when the feature is not in this version of vprun; when
it is, the block must run like any other.
"""

from __future__ import annotations

import re
import subprocess
import warnings

import pytest
from helpers.project import BIN, ROOT, copy_project, subprocess_env

TUTORIAL = ROOT / "docs" / "tutorial.md"
FENCE = re.compile(r"(<!-- tutorial-test: setup -->\n)?```bash\n(.*?)```", re.S)


def tutorial_blocks() -> list[tuple[bool, str]]:
    """(is_setup, code) of every bash block of the tutorial, in order."""
    return [(bool(m.group(1)), m.group(2)) for m in FENCE.finditer(TUTORIAL.read_text())]


def _feature_available(feature: str, env: dict, cwd) -> bool:
    if feature == "vprun c3d":
        proc = subprocess.run(
            [str(BIN / "vprun"), "c3d", "--help"],
            env=env,
            cwd=cwd,
            capture_output=True,
            text=True,
            timeout=120,
        )
        return proc.returncode == 0
    if feature == "config/labs":
        return (cwd / "config" / "labs" / "contract.yaml").is_file()
    raise AssertionError(f"the tutorial needs an unknown feature {feature!r}")


def test_the_tutorial_has_one_setup_block_and_commands_for_every_section():
    blocks = tutorial_blocks()
    assert [setup for setup, _ in blocks].count(True) == 1 and blocks[0][0]
    text = "\n".join(code for _, code in blocks)
    for needle in (
        "vprun c3d",
        "local_path: my-lab-data",
        "vprun inspect",
        "xr.open_dataset",
        "--report",
        "config/labs/",
    ):
        assert needle in text, needle


@pytest.mark.integration
def test_every_command_of_the_tutorial_runs(tmp_path):
    work = copy_project(tmp_path / "vprun")
    env = subprocess_env()
    env.pop("VIRTUAL_ENV", None)
    skipped = []
    for k, (setup, code) in enumerate(tutorial_blocks()):
        if setup:
            continue
        first = code.splitlines()[0]
        if first.startswith("# needs:"):
            feature = first.removeprefix("# needs:").strip()
            if not _feature_available(feature, env, work):
                skipped.append((k, feature))
                continue
        proc = subprocess.run(
            ["bash", "-euo", "pipefail", "-c", code],
            cwd=work,
            env=env,
            capture_output=True,
            text=True,
            timeout=1800,
        )
        assert proc.returncode == 0, (
            f"tutorial block {k} failed ({proc.returncode}):\n{code}\n--- stdout\n"
            f"{proc.stdout[-4000:]}\n--- stderr\n{proc.stderr[-6000:]}"
        )
    # what the run must have produced from the local folder
    assert (work / "results" / "report.html").is_file()
    import xarray as xr

    with xr.open_dataset(work / "results" / "exp" / "preprocessed" / "S01.nc") as ds:
        assert ds.attrs["source_data"] == "local"
    for k, feature in skipped:
        warnings.warn(
            f"tutorial block {k} skipped: '{feature}' is not in this version of vprun", stacklevel=1
        )
