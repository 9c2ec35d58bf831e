#!/usr/bin/python3
"""The ballistic limit of a campaign of impact shots (docs/IMPACT.md, "The Hanchak
benchmark"): each shot's striking and residual velocity from its summary.json, a
Recht-Ipson curve fitted to them, Vr = a (Vs^p - Vbl^p)^(1/p) above the ballistic limit Vbl
and 0 below it, beside Hanchak et al.'s 48 MPa shots and the same fit to those. Writes
DIR/ballistic.json and DIR/plots/ballistic.png, and prints the table; report.py shows both.

The fit is least squares in Vr over every shot, those that stopped included (a shot below
Vbl is predicted 0). For given Vbl and p the best a is linear: a = sum(g Vr) / sum(g g), with
g = (Vs^p - Vbl^p)^(1/p). Vbl and p are searched on a grid (0.5 m/s, 0.01) and then on a grid
a hundred times finer around the best: deterministic, with no starting point to choose.
Each shot through is one equation (a shot that stopped only says Vbl lies above it), so a, p
and Vbl are all fitted from three shots through; with two, p is held at 2; with one, the
classic a = 1, p = 2. A shot whose run ended before its projectile was through or had
stopped (its duration or max_steps) is "unfinished" and left out. The bracket (the fastest
shot that stopped, the slowest through) is given beside the fit.

Usage: /usr/bin/python3 scripts/ballistic.py DIR  (a `demcrete campaign` folder)"""
import json
import os
import sys

import numpy as np

# Hanchak, Forrestal, Young, Ehrgott 1992, IJIE 12(1) 1-7: the 48 MPa slab (issue 23, as
# others read it from the paper; ../shared/design/impact.md says where from)
HANCHAK_48 = [(301, 0), (360, 67), (381, 136), (434, 214), (606, 449), (746, 605), (749, 615),
              (1058, 947)]
P_RANGE = (1.0, 4.0)  # the exponent's search range
MAX_STEPS = 3  # the exit status of a run that ended at max_steps (results written)
# what the fit held, by what was free (the table's and the report's words)
HELD = {"all": "", "a": "p held at 2: two shots through", "none": "a = 1, p = 2: one shot through"}


def recht_ipson(vs, vbl, a, p):
    """Vr of the Recht-Ipson curve; 0 at and below the ballistic limit"""
    vs = np.asarray(vs, dtype=float)
    return a * np.maximum(vs**p - vbl**p, 0.0) ** (1.0 / p)


def _best(vs, vr, vbls, ps, a_fixed):
    """the (sse, vbl, a, p) of the grid's best point"""
    g = np.maximum(vs[None, None, :] ** ps[None, :, None] - vbls[:, None, None] ** ps[None, :, None],
                   0.0) ** (1.0 / ps[None, :, None])
    if a_fixed is None:
        gg = (g * g).sum(axis=2)
        a = np.where(gg > 0, (g * vr).sum(axis=2) / np.where(gg > 0, gg, 1.0), 0.0)
    else:
        a = np.full(g.shape[:2], float(a_fixed))
    sse = ((a[:, :, None] * g - vr) ** 2).sum(axis=2)
    i, j = np.unravel_index(np.argmin(sse), sse.shape)
    return sse[i, j], vbls[i], a[i, j], ps[j]


def fit(vs, vr, p=None, a=None):
    """the Recht-Ipson fit to the shots: {"vbl", "a", "p", "rms"}; p or a fixed when given"""
    vs, vr = np.asarray(vs, dtype=float), np.asarray(vr, dtype=float)
    if not (vr > 0).any():
        raise ValueError("a Recht-Ipson fit needs a shot through the target")
    top = float(vs.max())
    ps = np.array([float(p)]) if p is not None else np.arange(P_RANGE[0], P_RANGE[1] + 1e-9, 0.01)
    _, vbl, _, pb = _best(vs, vr, np.arange(0.0, top, 0.5), ps, a)
    fine_v = np.clip(np.arange(vbl - 0.5, vbl + 0.5 + 1e-9, 0.005), 0.0, top)
    fine_p = (ps if p is not None else
              np.clip(np.arange(pb - 0.01, pb + 0.01 + 1e-12, 0.0001), *P_RANGE))
    sse, vbl, ab, pb = _best(vs, vr, fine_v, fine_p, a)
    return {"vbl": float(vbl), "a": float(ab), "p": float(pb), "rms": float(np.sqrt(sse / len(vs)))}


def outcome(impact):
    """"through" (perforated), "stopped" (its speed fell under stopped_fraction and stayed) or
    "unfinished" (the run's duration or max_steps came first: the shot says nothing)"""
    if impact["perforated"]:
        return "through"
    return "stopped" if impact.get("stopped_by") == "projectile stopped" else "unfinished"


def shots(root):
    """(name, Vs, Vr, outcome) of each impact test of a campaign folder with results (exit
    status 0, or 3 at max_steps), by Vs; Vr is 0 unless the shot went through"""
    campaign = json.load(open(os.path.join(root, "campaign.json")))
    out = []
    for t in campaign["tests"]:
        path = os.path.join(root, t["folder"], "summary.json")
        if t["status"] not in (0, MAX_STEPS) or not os.path.exists(path):
            continue
        impact = json.load(open(path)).get("impact")
        if impact:
            how = outcome(impact)
            vr = max(impact["residual_velocity"], 0.0) if how == "through" else 0.0
            out.append((t["name"], impact["striking_velocity"], vr, how))
    return sorted(out, key=lambda s: s[1])


def nearest_data(vs):
    """Hanchak's residual velocity at the same striking velocity (within 1 m/s), or None"""
    for v, r in HANCHAK_48:
        if abs(v - vs) <= 1.0:
            return r
    return None


def agreement(vs, vr):
    """the issue's measure at a shot of Vs >= 434 m/s: |ours - data| within 10 % of the data
    or 40 m/s, whichever is larger (None below 434 m/s or where no shot of the data is)"""
    data = nearest_data(vs)
    if data is None or vs < 434.0:
        return None
    return abs(vr - data) <= max(0.1 * data, 40.0)


def analyse(root):
    ours = shots(root)
    data_fit = fit(*zip(*HANCHAK_48))
    result = {"data": [{"striking_velocity": v, "residual_velocity": r} for v, r in HANCHAK_48],
              "data_fit": data_fit, "shots": [], "fit": None}
    for name, vs, vr, how in ours:
        done = how != "unfinished"
        result["shots"].append({"name": name, "striking_velocity": vs, "residual_velocity": vr,
                                "perforated": how == "through", "outcome": how,
                                "data_residual_velocity": nearest_data(vs),
                                "within_tolerance": agreement(vs, vr) if done else None})
    # an unfinished shot is in neither the fit nor the bracket; a perforation with nothing
    # left in the residual window counts as one that stopped
    through = [s for s in ours if s[3] == "through" and s[2] > 0]
    held = [s for s in ours if s[3] != "unfinished" and s not in through]
    # the limit lies between the fastest shot that stopped and the slowest through
    result["bracket"] = [max((s[1] for s in held), default=None),
                         min((s[1] for s in through), default=None)]
    lo, hi = result["bracket"]
    result["bracket_ordered"] = lo is None or hi is None or lo < hi
    if through:
        used = through + held
        vs, vr = [s[1] for s in used], [s[2] for s in used]
        # each shot through is one equation (a stopped one only bounds Vbl from below): a, p
        # and Vbl free take three; two fix p = 2; one fixes a = 1 and p = 2
        free = "all" if len(through) >= 3 else "a" if len(through) == 2 else "none"
        f = fit(vs, vr) if free == "all" else fit(vs, vr, p=2.0) if free == "a" else fit(vs, vr, p=2.0, a=1.0)
        f["free"] = free
        f["held"] = HELD[free]
        f["vbl_error"] = f["vbl"] / data_fit["vbl"] - 1.0
        result["fit"] = f
    return result


def draw(ax, result):
    v = np.linspace(0.0, 1150.0, 400)
    data = np.array([(d["striking_velocity"], d["residual_velocity"]) for d in result["data"]])
    df = result["data_fit"]
    ax.plot(data[:, 0], data[:, 1], "ks", label="Hanchak et al. 1992, 48 MPa")
    ax.plot(v, recht_ipson(v, df["vbl"], df["a"], df["p"]), "k--", lw=1,
            label=f"their fit: Vbl {df['vbl']:.0f} m/s, p {df['p']:.2f}, a {df['a']:.2f}")
    for done, face, label in ((True, "tab:red", "demcrete"), (False, "white", "demcrete, unfinished")):
        pts = [(s["striking_velocity"], s["residual_velocity"]) for s in result["shots"]
               if (s["outcome"] != "unfinished") == done]
        if pts:
            pts = np.array(pts)
            ax.plot(pts[:, 0], pts[:, 1], "o", color="tab:red", mfc=face, label=label)
    f = result["fit"]
    if f:
        ax.plot(v, recht_ipson(v, f["vbl"], f["a"], f["p"]), "-", color="tab:red", lw=1,
                label=f"our fit: Vbl {f['vbl']:.0f} m/s, p {f['p']:.2f}, a {f['a']:.2f}")
    ax.plot(v, v, ":", color="0.6", lw=1, label="Vr = Vs")
    ax.set_xlabel("striking velocity Vs [m/s]")
    ax.set_ylabel("residual velocity Vr [m/s]")
    ax.set_xlim(0, 1150)
    ax.set_ylim(0, 1150)
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)


def table(result):
    lines = ["shot                  Vs [m/s]  Vr [m/s]  data Vr  within  outcome"]
    for s in result["shots"]:
        d = s["data_residual_velocity"]
        ok = {None: "-", True: "yes", False: "no"}[s["within_tolerance"]]
        lines.append(f"{s['name']:<20} {s['striking_velocity']:9.1f} {s['residual_velocity']:9.1f} "
                     f"{'-' if d is None else d:>8} {ok:>7}  {s['outcome']}")
    df, f = result["data_fit"], result["fit"]
    lines.append(f"data's fit: Vbl {df['vbl']:.1f} m/s, p {df['p']:.3f}, a {df['a']:.3f}, "
                 f"rms {df['rms']:.1f} m/s")
    if f:
        held = f" ({f['held']})" if f["held"] else ""
        lines.append(f"our fit: Vbl {f['vbl']:.1f} m/s ({100 * f['vbl_error']:+.1f} %), p {f['p']:.3f}, "
                     f"a {f['a']:.3f}, rms {f['rms']:.1f} m/s{held}")
    lo, hi = result["bracket"]
    lines.append(f"our limit lies above {lo if lo is not None else '-'} m/s (the fastest shot that "
                 f"stopped) and below {hi if hi is not None else '-'} m/s (the slowest through)"
                 f"{'' if result['bracket_ordered'] else ': out of order, a faster shot stopped'}")
    return "\n".join(lines)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    result = analyse(root)
    os.makedirs(os.path.join(root, "plots"), exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 5))
    draw(ax, result)
    fig.tight_layout()
    fig.savefig(os.path.join(root, "plots", "ballistic.png"), dpi=100)
    plt.close(fig)
    with open(os.path.join(root, "ballistic.json.tmp"), "w") as f:
        json.dump(result, f, indent=1)
    os.replace(os.path.join(root, "ballistic.json.tmp"), os.path.join(root, "ballistic.json"))
    print(table(result))


if __name__ == "__main__":
    main()
