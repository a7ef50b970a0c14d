"""f. Throughput: bond updates per second per core for PMB and LPS, with and without Critical
Stretch, at ~1e4, ~1e5 and (full mode) ~1e6 points; memory per point and per bond; neighbor-search
time; strong scaling 1 -> np ranks; the machine's memory bandwidth (STREAM-like triad) and a
measured flop ceiling, and the fractions of both that the force kernel reaches."""
import os
import re
import subprocess
import sys

from . import core

MATERIALS = (("LPS", "Elastic"), ("PMB", "Elastic Bond Based"), ("PALS", "Pals"), ("CORR", "Elastic Correspondence"))

# Bytes moved per directed bond update (see bench/README.md, "f"): lower bound = the per-bond
# arrays streamed once (neighbor id 4 B, bond damage 4 B read, + 4 B written by the damage pass);
# upper bound = also the neighbor's x (24 B), y (24 B) and volume (8 B) gathered from memory for
# every bond (no cache reuse at all), once per pass that reads them.
BYTES = {
    False: (4.0, 4.0 + 24 + 24 + 8),  # force kernel: neighbor id; + x_j, y_j, V_j
    # + damage: the force kernel reads bond damage (4 B); the damage pass reads id and damage and
    # writes damage (12 B), and gathers x_j, y_j again (48 B) in the upper bound
    True: (4.0 + 4.0 + 12.0, (4.0 + 4.0 + 24 + 24 + 8) + (12.0 + 24 + 24)),
}
# Flops per directed bond update (sqrt and division counted as one flop each), counted from the
# kernels' arithmetic: LPS ~40 (two bond vectors and lengths, extension, the dilatation sum, the
# scalar force state, the force vector); PMB ~30.
# CORR (Elastic Correspondence with its default Wu Ren stabilization) ~130: the kinematics pass
# (K, N and Ndot sums, 54 multiply-adds) and the force pass (A xi, F xi, z and both scatters).
FLOPS = {"LPS": 40.0, "PMB": 30.0, "PALS": 60.0, "CORR": 130.0}


def sizes(quick):
    return (22, 46) if quick else (22, 46, 100)


def stream(tmp):
    """Compile bench/stream_triad.c with cc into tmp and run it; returns a dict (empty on failure)."""
    src = os.path.join(core.BENCH_DIR, "stream_triad.c")
    exe = os.path.join(tmp, "stream_triad")
    cc = os.environ.get("CC", "cc")
    flags = ["-O3", "-march=native", "-mprefer-vector-width=512"]
    out = {"compiler": cc, "flags": " ".join(flags)}
    try:
        subprocess.run([cc] + flags + ["-o", exe, src], check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    except (OSError, subprocess.CalledProcessError):
        try:
            flags = ["-O3", "-march=native"]
            out["flags"] = " ".join(flags)
            subprocess.run([cc] + flags + ["-o", exe, src], check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        except (OSError, subprocess.CalledProcessError) as ex:
            out["error"] = "could not compile stream_triad.c: %s" % ex
            return out
    core.wait_for_quiet(30.0)
    p = subprocess.run([exe, "40000000", "10"], stdout=subprocess.PIPE, universal_newlines=True)
    for line in p.stdout.splitlines():
        k, _, v = line.partition(" ")
        try:
            out[k] = float(v)
        except ValueError:
            pass
    sys.stderr.write("  [f] stream triad %.1f GB/s, fma ceiling %.1f GFlop/s (%s %s)\n" % (
        out.get("triad_GBps", float("nan")), out.get("fma_GFlops", float("nan")), cc, out["flags"]))
    return out


def run(runner, cfg):
    rows = []
    for rep in range(1, cfg.repeat + 1):
        for n in sizes(cfg.quick):
            if n >= 100 and rep > 2:
                continue  # two repeats of the million-point boxes are enough for the fastest-of
            steps = 5 if n >= 100 else 10
            for label, model in MATERIALS:
                for damage in (False, True):
                    deck = core.make_deck(n, 3.015, material=model, damage=damage, steps=steps, dt=5.0e-8,
                                          output=False)
                    case = "%s%s_n%d" % (label, "_cs" if damage else "", n)
                    rows.extend(runner.runs("f", case, deck, ranks=1, repeat=rep,
                                            extra={"horizon_over_dx": 3.015}))
                    if n == 46 and damage:
                        rows.extend(runner.runs("f", case, deck, ranks=cfg.np, repeat=rep,
                                                extra={"horizon_over_dx": 3.015}))
    for r in rows:
        m = re.match(r"(LPS|PMB|PALS|CORR)(_cs)?_n(\d+)", r["case"])
        r["material"], r["damage"], r["box"] = m.group(1), bool(m.group(2)), int(m.group(3))
    return {"rows": rows, "stream": stream(runner.tmp)}
