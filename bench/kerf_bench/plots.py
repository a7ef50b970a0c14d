"""PNG plots (matplotlib, Agg backend). Every function returns the file name it wrote, or None
when there was nothing to plot."""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def _save(fig, outdir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, name), dpi=90)
    plt.close(fig)
    return name


def pareto(outdir, name, title, series, xlabel="wall time of the run (s)", ylabel="|relative error|"):
    """series: list of (label, [(wall, err), ...]); log-log error against run time."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    drawn = False
    for label, pts in series:
        pts = sorted((w, abs(e)) for w, e in pts if w and e == e and e != 0)
        if not pts:
            continue
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=label)
        drawn = True
    if not drawn:
        plt.close(fig)
        return None
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    return _save(fig, outdir, name)


def loglog_fit(outdir, name, title, series, xlabel, ylabel):
    """series: list of (label, xs, ys, slope); points with the fitted power law drawn through them."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    drawn = False
    for label, xs, ys, slope in series:
        pts = [(x, y) for x, y in zip(xs, ys) if x and y and x > 0 and y > 0]
        if len(pts) < 2:
            continue
        lx = [math.log(x) for x, _ in pts]
        ly = [math.log(y) for _, y in pts]
        mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
        line = ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o", label="%s (slope %.2f)" % (label, slope))
        fx = [min(x for x, _ in pts), max(x for x, _ in pts)]
        ax.loglog(fx, [math.exp(my + slope * (math.log(x) - mx)) for x in fx], "-", color=line[0].get_color(),
                  alpha=0.6)
        drawn = True
    if not drawn:
        plt.close(fig)
        return None
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    return _save(fig, outdir, name)


def energy_series(outdir, name, title, t, e, ke, se):
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    e0 = e[0] if e and e[0] else 1.0
    ax.plot(t, [x / e0 for x in e], "-", lw=0.8, label="(KE + SE) / E(0)")
    ax.plot(t, [x / e0 for x in ke], "-", lw=0.5, alpha=0.6, label="KE / E(0)")
    ax.plot(t, [x / e0 for x in se], "-", lw=0.5, alpha=0.6, label="SE / E(0)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("energy / initial total")
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    return _save(fig, outdir, name)


def bars(outdir, name, title, labels, values, ylabel, ref=None, ref_label=None):
    fig, ax = plt.subplots(figsize=(7.0, 4.0))
    ax.bar(range(len(values)), values)
    ax.set_xticks(range(len(values)))
    ax.set_xticklabels(labels, rotation=30, ha="right", fontsize=7)
    if ref:
        ax.axhline(ref, color="r", lw=1, label=ref_label)
        ax.legend(fontsize=7)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, axis="y", alpha=0.3)
    return _save(fig, outdir, name)
