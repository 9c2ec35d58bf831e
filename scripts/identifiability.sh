#!/usr/bin/env bash
# The identifiability example, all four stages (about 10 minutes on 2 cores): targets made
# by the model from the paper's Table 1 (examples/calibration/truth.toml), then a
# calibration that starts elsewhere (examples/calibration/identifiability.toml); prints
# how far each achieved value is from its target. Results in out/identifiability/.
# (tests/regression/calibrate_cli.sh is the same check without the lambda stage, in CI.)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/release/demcrete
[ -x "$bin" ] || { cmake --preset release > /dev/null && cmake --build --preset release; }
export OMP_WAIT_POLICY=passive
"$bin" targets examples/calibration/truth.toml --out out/identifiability/targets
"$bin" calibrate examples/calibration/identifiability.toml --out out/identifiability/calibration
/usr/bin/python3 - out/identifiability/calibration/calibration.json <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k, e in j["errors"].items():
    status = {True: "met", False: "MISSED", None: "(read)"}[j["met"].get(k)]
    print(f"identifiability: {k:16s} {100 * e:+7.2f} %  {status}")
truth = {"alpha": 1, "beta": 0.25, "tensile_strength": 9e6, "cohesion": 4e6, "eps_max": 0.002,
         "zeta1": 0.2, "zeta2": 16, "zeta3": 0.275, "lambda": 5}
for k, v in truth.items():
    print(f"identifiability: {k:16s} truth {v:<10g} calibrated {j['calibrated_material'][k]:.4g}")
PY
