"""The examples of examples/python/ run (on small samples) and draw their figures."""
import os
import subprocess
import sys

import pytest

import demcrete
from conftest import SOURCE

# the module's folder, for scripts run elsewhere
MODULE = os.path.dirname(os.path.dirname(os.path.abspath(demcrete.__file__)))


@pytest.mark.parametrize("script, args, said", [
    ("oedometric.py", ["300", "0.001"], "K0 = "),
    ("constant_p.py", ["300", "0.001"], "(p0 20)"),
    ("link_rose.py", ["300"], "broken links of"),
])
def test_example(tmp_path, script, args, said):
    figure = tmp_path / (script[:-3] + ".png")
    r = subprocess.run([sys.executable, SOURCE / "examples" / "python" / script, *args, figure],
                       capture_output=True, text=True, cwd=tmp_path,
                       env={**os.environ, "MPLBACKEND": "Agg", "PYTHONPATH": MODULE})
    assert r.returncode == 0, r.stderr
    assert said in r.stdout and figure.stat().st_size > 10_000
