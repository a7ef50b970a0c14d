#!/usr/bin/python3
"""Compares LCM sweeps (folders written by lcm.py, each with sweep.csv and p<P>/lcm.yaml): mean
normal force against penetration (with the CSM band), or against the rolling speed; or, with
--speed-change, pairs two sweeps' runs phase by phase and prints how much the forces change from
the first sweep's speed to the second's.

  /usr/bin/python3 compare.py --out FIGURE.png [--x penetration|speed] [--title TEXT] DIR[=LABEL] ...
  /usr/bin/python3 compare.py --speed-change [--within PERCENT] FAST_DIR SLOW_DIR

The plots need Debian's python3-matplotlib (scripts/setup.sh --bench-tools); --speed-change does not.
"""
import argparse, os, sys

from lcm import CSM, read_sweep, speed_change, speed_of


def report_speed_change(fast, slow, within):
    """Prints lcm.speed_change's pairing; False when `within` (percent) is given and a lattice
    mean normal force changes by more."""
    ok = True
    for r in speed_change(fast, slow):
        f, s = r["fast"], r["slow"]
        print("p = %g mm, %g -> %g m/s, window 0.25-%.2f lx:" % (r["penetration_mm"], f["speed"], s["speed"], r["end"]))
        for k, a, b in zip(r["phases"], f["phase_normals"], s["phase_normals"]):
            print("  phase %d: normal %.1f -> %.1f kN (%+.1f %%)" % (k, a, b, 100.0 * (b / a - 1.0)))
        label = "mean of %d phases" % len(r["phases"]) if len(r["phases"]) > 1 else "one phase"
        print("  %s: normal %.1f +- %.1f -> %.1f +- %.1f kN: %+.1f +- %.1f %%; rolling %.2f -> %.2f kN: %+.1f %%"
              % (label, f["normal"], f["se"], s["normal"], s["se"], 100.0 * r["normal_change"],
                 100.0 * r["normal_change_se"], f["rolling"], s["rolling"], 100.0 * r["rolling_change"]))
        if within is not None:
            passed = abs(100.0 * r["normal_change"]) <= within
            print("check p = %g mm: |normal change| %.1f %% <= %g %%: %s"
                  % (r["penetration_mm"], abs(100.0 * r["normal_change"]), within, "PASS" if passed else "FAIL"))
            ok = ok and passed
    return ok


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--out")
    a.add_argument("--x", default="penetration", choices=["penetration", "speed"])
    a.add_argument("--title", default="")
    a.add_argument("--speed-change", action="store_true",
                   help="pair the runs of two sweeps (FAST_DIR SLOW_DIR) over the window both cover and print the "
                        "forces' change")
    a.add_argument("--within", type=float, metavar="PERCENT",
                   help="--speed-change: exit 1 unless every lattice mean normal force changes by at most this")
    a.add_argument("sweeps", nargs="+", help="DIR or DIR=LABEL")
    args = a.parse_args()
    if args.speed_change:
        if len(args.sweeps) != 2:
            a.error("--speed-change compares two sweeps: FAST_DIR SLOW_DIR")
        try:
            sys.exit(0 if report_speed_change(*args.sweeps, args.within) else 1)
        except ValueError as e:
            sys.exit("compare.py: %s" % e)
    if not args.out:
        a.error("the figure needs --out FIGURE.png")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    if args.x == "penetration":
        ps = sorted(CSM)
        ax.fill_between(ps, [CSM[p][0] for p in ps], [CSM[p][1] for p in ps], color="0.85",
                        label="CSM model, tip 12.7-19 mm")
    points = []
    for item in args.sweeps:
        folder, _, label = item.partition("=")
        rows = read_sweep(folder)
        rows.sort(key=lambda r: r["penetration_mm"])
        if args.x == "penetration":
            ax.errorbar([r["penetration_mm"] for r in rows], [r["normal_kN"] for r in rows],
                        yerr=[r["normal_std_kN"] for r in rows], fmt="o-", capsize=3,
                        label=label or os.path.basename(folder))
        else:
            points += [(speed_of(folder, r["penetration_mm"]), r["normal_kN"], r["normal_std_kN"], r["rolling_kN"])
                       for r in rows]
    if args.x == "speed":
        points.sort()
        ax.errorbar([p[0] for p in points], [p[1] for p in points], yerr=[p[2] for p in points], fmt="o-",
                    capsize=3, label="normal (mean, std)")
        ax.plot([p[0] for p in points], [p[3] for p in points], "s-", label="rolling (mean)")
        ax.set_xscale("log", base=2)
        ax.set_xlabel("rolling speed (m/s)")
    else:
        ax.set_xlabel("penetration (mm)")
    ax.set_ylabel("mean force (kN)")
    ax.set_title(args.title, fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
