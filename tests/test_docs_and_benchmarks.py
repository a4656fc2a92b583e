"""What the docs and the benchmark scripts promise still runs: every python
block of README.md, in order, in one namespace; every benchmark script in its
quick mode (no timing is asserted: speed belongs to the scripts' output)."""
import re
import subprocess
import sys
from pathlib import Path

import matplotlib
import pytest

ROOT = Path(__file__).resolve().parents[1]
BENCHMARKS = sorted((ROOT / "benchmarks").glob("bench_*.py"))


def readme_python_blocks() -> list[str]:
    """The ```python fenced blocks of README.md, in order."""
    return re.findall(r"^```python\n(.*?)^```", (ROOT / "README.md").read_text(), flags=re.S | re.M)


def test_every_python_fence_of_the_readme_is_a_block_that_runs():
    """The block parser finds every ```python fence (counted line by line,
    independently of its regex), so no snippet escapes the test below."""
    text = (ROOT / "README.md").read_text()
    fences = [line for line in text.splitlines() if line.startswith("```python")]
    assert fences == ["```python"] * len(fences), "a python fence with extra words is not parsed as a block"
    assert len(readme_python_blocks()) == len(fences) > 0


def test_readme_python_blocks_run_in_order(tmp_path, monkeypatch):
    """Executed as written, in a scratch directory (files they write land
    there), headless (matplotlib's Agg backend)."""
    matplotlib.use("Agg")
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "readme"}
    for k, block in enumerate(readme_python_blocks()):
        try:
            exec(compile(block, f"README.md python block {k + 1}", "exec"), namespace)
        except Exception as e:             # name the block, not only the line inside it
            raise AssertionError(f"README.md python block {k + 1} fails: {type(e).__name__}: {e}\n{block}") from e


@pytest.mark.parametrize("script", BENCHMARKS, ids=[p.stem for p in BENCHMARKS])
def test_benchmark_runs_in_quick_mode(script):
    r = subprocess.run([sys.executable, str(script), "--quick"], cwd=ROOT, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, f"{script.name} --quick failed:\n{r.stdout[-2000:]}\n{r.stderr[-4000:]}"
    assert len(r.stdout.strip().splitlines()) >= 2, f"{script.name} printed nothing useful:\n{r.stdout}"
