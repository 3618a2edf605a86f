"""examples/quickstart.py runs headless and writes its picture."""
import os
import subprocess
import sys

from PIL import Image

from conftest import ROOT


def test_quickstart_runs_headless(tmp_path):
    out = tmp_path / "quickstart.png"
    env = {**os.environ, "MPLBACKEND": "Agg"}
    done = subprocess.run([sys.executable, ROOT / "examples" / "quickstart.py", out], env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "exact checker: valid=True" in done.stdout and "Box2D replay:  valid=True" in done.stdout
    assert Image.open(out).size == (880, 400)
