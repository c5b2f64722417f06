"""The README's example runs headless and draws its figure."""
import os
import subprocess
import sys

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "examples", "standoff_sweep.py")


def test_standoff_sweep_writes_its_plot(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path / "mpl"))
    done = subprocess.run(
        [sys.executable, EXAMPLE, "--out", tmp_path / "sweep", "--scale", "0.25", "--seed", "3",
         "--standoffs", "1.5", "2.5"], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert [line.split(" m:")[0] for line in lines] == ["standoff 1.50", "standoff 2.50"]
    png = tmp_path / "sweep" / "standoff_sweep.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
