#!/usr/bin/python3
"""Compares LCM sweeps (folders written by lcm.py, each with sweep.csv and p<P>/lcm.yaml): mean
normal force against penetration (with the CSM band), or against the rolling speed; or, with
--speed-change, pairs the runs of sweeps at two speeds phase by phase and prints how much the
forces change from the faster speed to the slower. A sweep's draws (lcm.py --draws) and several
sweeps at one speed are replicates (the same scene drawn again, e.g. with lcm.py --safety-factor
0.69): their scatter gives the change's error where a run is one draw of a chaotic spread.

  /usr/bin/python3 compare.py --out FIGURE.png [--x penetration|speed] [--title TEXT] DIR[=LABEL] ...
  /usr/bin/python3 compare.py --speed-change [--within PERCENT] DIR DIR [DIR ...]

The plots need Debian's python3-matplotlib (scripts/setup.sh --bench-tools); --speed-change does not.
"""
import argparse, os, sys

from lcm import CSM, read_sweep, speed_change, speed_of


def report_speed_change(sweeps, within):
    """Groups the sweeps by their speed (two speeds; several sweeps at one speed, and each one's
    draws, are replicates), prints lcm.speed_change's pairing from the faster to the slower;
    False when `within` (percent) is given and a lattice mean normal force changes by more."""
    by_speed = {}
    for folder in sweeps:
        by_speed.setdefault(speed_of(folder), []).append(folder)
    if len(by_speed) != 2:
        raise ValueError("--speed-change needs sweeps at two speeds, not %s m/s"
                         % ", ".join("%g" % v for v in sorted(by_speed)))
    slow, fast = (by_speed[v] for v in sorted(by_speed))
    ok = True
    for r in speed_change(fast, slow):
        f, s = r["fast"], r["slow"]
        print("p = %g mm, %g -> %g m/s, window 0.25-%.2f lx, %d and %d replicates:"
              % (r["penetration_mm"], f["speed"], s["speed"], r["end"], f["replicates"], s["replicates"]))
        for j, k in enumerate(r["phases"]):
            a, b = f["phase_normals"][j], s["phase_normals"][j]
            draws = lambda side: "" if side["replicates"] == 1 else " (%s)" % ", ".join(
                "%.1f" % m[j] for m in side["replicate_normals"])
            print("  phase %d: normal %.1f%s -> %.1f%s kN (%+.1f %%)" % (k, a, draws(f), b, draws(s), 100.0 * (b / a - 1.0)))
        label = "mean of %d phases" % len(r["phases"]) if len(r["phases"]) > 1 else "one phase"
        print("  %s: normal %.1f +- %.1f -> %.1f +- %.1f kN: %+.1f +- %.1f %%; rolling %.2f -> %.2f kN: %+.1f %%"
              % (label, f["normal"], f["se"], s["normal"], s["se"], 100.0 * r["normal_change"],
                 100.0 * r["normal_change_se"], f["rolling"], s["rolling"], 100.0 * r["rolling_change"]))
        print("  (errors by batch means: the scatter within runs)")
        if f["replicates"] > 1 and s["replicates"] > 1:
            print("  replicates' scatter: normal %.1f +- %.1f -> %.1f +- %.1f kN: %+.1f +- %.1f %%"
                  % (f["normal"], f["replicate_se"], s["normal"], s["replicate_se"], 100.0 * r["normal_change"],
                     100.0 * r["normal_change_replicate_se"]))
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
                   help="pair the runs of sweeps at two speeds (several at one speed: replicates) over the window "
                        "all cover and print the forces' change from the faster to the slower")
    a.add_argument("--within", type=float, metavar="PERCENT",
                   help="--speed-change: exit 1 unless every lattice mean normal force changes by at most this")
    a.add_argument("sweeps", nargs="+", help="DIR or DIR=LABEL")
    args = a.parse_args()
    if args.speed_change:
        if len(args.sweeps) < 2:
            a.error("--speed-change compares sweeps at two speeds: DIR DIR [DIR ...]")
        try:
            sys.exit(0 if report_speed_change(args.sweeps, args.within) else 1)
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
