#!/usr/bin/python3
"""Compares LCM sweeps (folders written by lcm.py, each with sweep.csv and p<P>/lcm.yaml): mean
normal force against penetration (with the CSM band), or against the rolling speed.

  /usr/bin/python3 compare.py --out FIGURE.png [--x penetration|speed] [--title TEXT] DIR[=LABEL] ...

Needs Debian's python3-matplotlib (scripts/setup.sh --bench-tools).
"""
import argparse, os

from lcm import CSM, read_sweep, speed_of


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--out", required=True)
    a.add_argument("--x", default="penetration", choices=["penetration", "speed"])
    a.add_argument("--title", default="")
    a.add_argument("sweeps", nargs="+", help="DIR or DIR=LABEL")
    args = a.parse_args()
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
