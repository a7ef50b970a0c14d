#!/usr/bin/python3
"""The LCM penetration sweep: writes decks from lcm_template.yaml, runs kerf, reduces the disc's
force history (Kerf's lcm_Disc.csv) to mean normal and rolling forces over the steady part of the
cut, and plots them against penetration beside the CSM-model band of ../../../shared/REFERENCE.md.

  /usr/bin/python3 lcm.py [--variant tiny|coarse|medium|full|narrow-coarse|narrow-medium|narrow-full|narrow-fine] [--pen 3 4 6 7] [--speed 5]
                 [--kerf build/kerf] [--np 1] [--jobs 1] [--phases 1] [--reuse] [--out results/coarse]
                 [--damage tension|tension-compression|none] [--draws 1] [--no-plot | --plot-only]

--jobs runs that many penetrations at once; --phases K runs each penetration K times with the disc's
line of cut moved across the lattice by dx/K and averages them (a lattice-independent mean at a
coarse spacing); --draws N runs each of those N times, draw d at a Safety Factor smaller by
d * DRAW_STEP (another draw of a chaotic run), and averages them too; --reuse takes back a run whose
folder already holds the same deck and a finished force history, and goes on from its checkpoint
with a run that was stopped by a signal (`pkill -TERM -f "kerf lcm.yaml"` stops a sweep's runs,
each writing a checkpoint), so a sweep that was stopped goes on where it stopped.

The plots need Debian's python3-matplotlib (scripts/setup.sh --bench-tools installs it), hence
/usr/bin/python3 rather than another python3 on the PATH.

Writes OUT/sweep.csv (penetration, mean normal, mean rolling, their standard deviations, the mean
normal force's standard error by batch means and, where a lattice position has two runs (draws,
mirror phases), from their scatter, run time),
OUT/lcm_forces.png and OUT/lcm_force_time.png; each run's files stay in OUT/p<P>/ (OUT/p<P>-y<k>/ for
phase k > 0, with -d<d> after it for draw d > 0), and it prints the normal force's least-squares
slope against penetration.
"""
import argparse, concurrent.futures, csv, math, os, re, statistics, subprocess, sys, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_tools import kerf_command  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
R = 0.2159  # disc radius (m)

VARIANTS = {
    # dx, block (lx, ly, lz), output every
    "tiny": dict(dx=0.020, lx=0.20, ly=0.12, lz=0.08, outfreq=50),
    "coarse": dict(dx=0.010, lx=0.20, ly=0.20, lz=0.08, outfreq=200),
    "medium": dict(dx=0.0075, lx=0.30, ly=0.24, lz=0.09, outfreq=300),
    "full": dict(dx=0.005, lx=0.40, ly=0.40, lz=0.15, outfreq=500),
    # A narrower, shallower, shorter block (0.20 x 0.12 x 0.06 m) for the convergence study at
    # fixed delta/dx: the paper's spacing at 1/16 of its points (README, "Convergence").
    "narrow-coarse": dict(dx=0.010, lx=0.20, ly=0.12, lz=0.06, outfreq=200),
    "narrow-medium": dict(dx=0.0075, lx=0.21, ly=0.12, lz=0.06, outfreq=300),
    "narrow-full": dict(dx=0.005, lx=0.20, ly=0.12, lz=0.06, outfreq=500),
    # Finer than the paper at fixed delta/dx (delta 12 mm): the tip 3.4 dx wide and the second
    # layer of points within reach at 6-7 mm (README, "four lattice phases"); outfreq keeps
    # narrow-full's output interval in time.
    "narrow-fine": dict(dx=0.00375, lx=0.21, ly=0.12, lz=0.06, outfreq=667),
}
# CSM model (Rostami), REFERENCE.md: mean normal force (kN) for tip widths 12.7 and 19 mm.
CSM = {3: (121, 170), 4: (133, 187), 6: (152, 213), 7: (160, 224)}

DAMAGE = {
    "none": None,  # elastic rock, for checking the set-up
    # The paper's model: one critical stretch (calibrated, about UCS/E).
    "tension": '    Rock Failure:\n      Damage Model: "Critical Stretch"\n      Critical Stretch: 0.0022\n',
    # Kerf's: crushing under the tip as well (not calibrated: 4.5 times the tensile value).
    "tension-compression": '    Rock Failure:\n      Damage Model: "Tension Compression Stretch"\n'
                           '      Critical Stretch: 0.0022\n      Critical Compressive Stretch: 0.01\n',
}


# kg m^2: --disc-spin free's moment of inertia of the disc about its axle, about that of a 17-inch
# cutter's steel ring and hub (some 90 kg within its 0.216 m radius). Its value sets how fast the
# spin settles (within a millisecond at the scene's forces), not the mean forces.
DISC_INERTIA = 2.0
PAPER_HORIZON = 0.016  # m: the paper's delta, at which its critical stretch 0.0022 was calibrated


def energy_scaled_stretch(s_c, horizon):
    """The critical stretch that keeps the paper's fracture energy at another horizon: for a
    critical-stretch solid G_0 is proportional to s_c^2 delta (Silling & Askari 2005), so
    s_c(delta) = s_c sqrt(delta_paper / delta)."""
    return s_c * math.sqrt(PAPER_HORIZON / horizon)


# --material: the deck's Material Model line (pals-keep: Peridigm's Pals, which the paper ran: the
# intact Lagrange multipliers kept after damage instead of Kerf's recomputation).
MATERIALS = {"lps": 'Material Model: "Elastic"', "pals": 'Material Model: "Pals"',
             "pals-keep": 'Material Model: "Pals"\n      Damaged Multipliers: "Keep"'}


def deck(variant, pen_mm, speed, damage, scaling="fixed", compressive=None, material="lps", contact_radius=0.6,
         disc_y=0.0, stop_at=None, damping=0.0, disc_friction="Velocity",
         disc_spin="prescribed", elastic_slip=0.0, safety_factor=0.7, dwell=0.0, contact_damping=0.0,
         fragment_friction=0.5, fragment_friction_model="Velocity"):
    """The deck's text, the disc centre's start x and its travel. disc_y (m) moves the disc's line of
    cut across the block: 0 is midway between two rows of points (an even number of rows). stop_at
    (a fraction of the block's length) ends the run when the disc centre gets there, instead of
    after the disc has left the block. damping > 0 writes the Verlet solver's Numerical Damping
    (the fraction of every point's velocity removed per step). disc_friction is the disc's Friction
    Model (contact/rigid_bodies.hpp); disc_spin "free" lets it turn on its bearing (Free Spin) instead
    of prescribing the no-slip rate. elastic_slip > 0 (a fraction of dx) writes Stick Slip's Elastic
    Slip on the disc. safety_factor is the Verlet solver's (the template's 0.7 by default): a
    slightly different step gives another draw of a chaotic run (README, "one draw of a spread").
    dwell > 0 (s, with stop_at) stops the disc where stop_at would end the run and holds it there
    for that long (Position X: "X0 + SPEED*min(t, T_STOP)"), so the run ends dwell later: up to
    the stop it is the run without it, step for step. contact_damping > 0 writes the fragments'
    Short Range Force Damping Ratio (a dashpot beside each pair's spring, that fraction of critical).
    fragment_friction is that model's Friction Coefficient (the template's 0.5 by default), and
    fragment_friction_model its Friction Model (Velocity, Peridigm's, by default; Stick Slip: a
    tangential spring per pair bounded by mu N)."""
    v = VARIANTS[variant]
    dx = v["dx"]
    horizon = 3.2 * dx  # the paper's delta / dx (16 mm / 5 mm), kept at every spacing
    p = pen_mm / 1000.0
    chord = math.sqrt(2 * R * p)  # half length of the contact along the cut
    x0 = -chord - dx              # the disc starts just clear of the block
    travel = v["lx"] + 2 * chord + dx if stop_at is None else stop_at * v["lx"] - x0
    with open(os.path.join(HERE, "lcm_template.yaml")) as f:
        text = f.read()
    text = text.replace('Material Model: "Elastic"', MATERIALS[material])
    nx, ny, nz = (round(v[k] / dx) for k in ("lx", "ly", "lz"))
    subs = {
        "DAMAGE\n": DAMAGE[damage] or "", "HALFLY": repr(v["ly"] / 2), "HALFDX": repr(dx / 2),
        "LX": repr(v["lx"]), "LY": repr(v["ly"]), "LZ": repr(v["lz"]),
        "NX": str(nx), "NY": str(ny), "NZ": str(nz), "HORIZON": repr(horizon),
        "SEARCH": repr(max(0.9, 1.5 * contact_radius) * dx), "CONTACT": repr(contact_radius * dx),
        "DISCY": repr(disc_y), "PEN": repr(p), "SPEED": repr(speed), "X0": repr(x0), "FINAL": repr(travel / speed),
        "KPEN": "%.3e" % (10 * 29.8e9 / dx ** 2), "OUTFREQ": str(v["outfreq"]),
    }
    if compressive is not None and damage == "tension-compression":
        subs["DAMAGE\n"] = subs["DAMAGE\n"].replace("Compressive Stretch: 0.01\n", "Compressive Stretch: %.6g\n" % compressive)
    if scaling == "energy" and DAMAGE[damage]:
        lines = subs["DAMAGE\n"].split("\n")
        for k, line in enumerate(lines):
            if "Stretch: " in line:
                name, value = line.split(": ")
                lines[k] = "%s: %.6g" % (name, energy_scaled_stretch(float(value), horizon))
        subs["DAMAGE\n"] = "\n".join(lines)
    if disc_y == 0.0:  # the default Position Y (0): decks written before --phases stay byte-identical
        text = text.replace('      Position Y: "DISCY"\n', "")
    # Options off by default add nothing, so decks written before them stay byte-identical.
    def replace_line(text, line, by):  # the template's one `line`
        assert text.count(line) == 1, line
        return text.replace(line, by)
    def insert_after(text, line, addition):
        return replace_line(text, line, line + addition)
    if disc_friction != "Velocity":
        text = insert_after(text, "      Friction Coefficient: 0.2\n", '      Friction Model: "%s"\n' % disc_friction)
    if elastic_slip > 0.0:  # after the disc's Stick Slip line (there is none without it)
        text = insert_after(text, '      Friction Model: "Stick Slip"\n', "      Elastic Slip: %.6g\n" % (elastic_slip * dx))
    if disc_spin == "free":
        text = insert_after(text, "      Rolling: true\n", "      Free Spin: true\n      Moment of Inertia: %g\n" % DISC_INERTIA)
    if contact_damping > 0.0:  # the fragments' list indents its parameters by 8 (the tools' by 6)
        text = insert_after(text, "        Friction Coefficient: 0.5\n", "        Damping Ratio: %.6g\n" % contact_damping)
    fragments_friction_line = "        Friction Coefficient: %.6g\n" % fragment_friction  # "0.5" by default, as the template
    if fragment_friction != 0.5:
        text = replace_line(text, "        Friction Coefficient: 0.5\n", fragments_friction_line)
    if fragment_friction_model != "Velocity":
        text = insert_after(text, fragments_friction_line, '        Friction Model: "%s"\n' % fragment_friction_model)
    if damping > 0.0:
        text = insert_after(text, "      Safety Factor: 0.7\n", "      Numerical Damping: %.6g\n" % damping)
    if safety_factor != 0.7:
        text = replace_line(text, "      Safety Factor: 0.7\n", "      Safety Factor: %.6g\n" % safety_factor)
    if dwell > 0.0:
        assert stop_at is not None, "a dwell needs stop_at: where the disc stops"
        text = replace_line(text, '      Position X: "X0 + SPEED*t"\n', '      Position X: "X0 + SPEED*min(t, TSTOP)"\n')
        subs["TSTOP"], subs["FINAL"] = repr(travel / speed), repr(travel / speed + dwell)
    if DAMAGE[damage] is None:
        text = text.replace("  Damage Models:\nDAMAGE", "").replace('      Damage Model: "Rock Failure"\n', "")
        del subs["DAMAGE\n"]
    for k in sorted(subs, key=len, reverse=True):  # longer names first (HALFLY before LY)
        text = text.replace(k, subs[k])
    return text, x0, travel


def steady(rows, x0, travel, speed, lx, end=0.75):
    """Rows while the whole contact is over the block: the disc centre in the middle half (from a
    quarter of the block's length to `end` of it)."""
    out = []
    for r in rows:
        xc = x0 + speed * float(r["time"])
        if 0.25 * lx <= xc <= end * lx:
            out.append(r)
    return out


def stats(values):
    m = sum(values) / len(values)
    s = math.sqrt(sum((x - m) ** 2 for x in values) / max(1, len(values) - 1))
    return m, s


BATCHES = 8  # the steady window's samples in this many consecutive batches for the standard error


def batch_means(values, batches=BATCHES):
    """The means of `batches` consecutive, equally long batches of a time series (the remainder
    of len(values) / batches at the end is left out)."""
    n = len(values) // batches
    return [sum(values[k * n:(k + 1) * n]) / n for k in range(batches)] if n >= 1 else []


def standard_error(means):
    """The standard error of a correlated time series' mean from its batch means: their standard
    deviation over sqrt(number of batches). Successive force samples are correlated (a chip forms
    over several), so the samples' std / sqrt(n) would understate it."""
    return stats(means)[1] / math.sqrt(len(means)) if len(means) > 1 else float("nan")


def mean_error(row):
    """A sweep row's standard error of the mean normal force: the batch means' or, where the row
    has runs at the same lattice position whose scatter says more, theirs (a run's mean scatters
    beyond its own batch means' error: README, "one draw of a spread")."""
    replicate_se = float(row.get("replicate_se_kN", "nan"))
    return max(row["normal_se_kN"], replicate_se) if math.isfinite(replicate_se) else row["normal_se_kN"]


def trend(results):
    """Least-squares slope (kN/mm) of the mean normal force against penetration, weighted by the
    means' standard errors (1 / se^2, mean_error's), the slope's standard error, and the weighted
    means of penetration and force that the fitted line passes through."""
    nan = float("nan")
    pts = [(r["penetration_mm"], r["normal_kN"], mean_error(r)) for r in results]
    if len(pts) < 2 or not all(se > 0 for _, _, se in pts):
        return nan, nan, nan, nan
    w = [1 / se ** 2 for _, _, se in pts]
    sw = sum(w)
    xm = sum(wi * x for wi, (x, _, _) in zip(w, pts)) / sw
    ym = sum(wi * y for wi, (_, y, _) in zip(w, pts)) / sw
    sxx = sum(wi * (x - xm) ** 2 for wi, (x, _, _) in zip(w, pts))
    if sxx == 0:
        return nan, nan, xm, ym
    slope = sum(wi * (x - xm) * (y - ym) for wi, (x, y, _) in zip(w, pts)) / sxx
    return slope, 1 / math.sqrt(sxx), xm, ym


def run_folder(out, pen, phase, draw=0):
    """A run's folder: OUT/p<P> for the first lattice phase (as before --phases), OUT/p<P>-y<k> after;
    -d<d> appended for draw d > 0 (as before --draws for the first)."""
    name = "p%g" % pen if phase == 0 else "p%g-y%d" % (pen, phase)
    return os.path.join(out, name if draw == 0 else "%s-d%d" % (name, draw))


# --draws: draw d runs at the Safety Factor less d times this. A step 1.4 % shorter (0.69 for 0.7)
# changes no physics, but the fragments' chaotic spread makes the force another sample of it.
DRAW_STEP = 0.01


def run_name(pen, phase, draw):
    """How a run is named in the sweep's lines: "p = 6 mm, phase 1" (", draw 1" for draw d > 0)."""
    return "p = %g mm, phase %d%s" % (pen, phase, ", draw %d" % draw if draw else "")


def finished(run, text, final):
    """The force history of a finished run of this deck in `run`, or None: the same lcm.yaml but
    for comments and a history that reaches the final time (to within one output interval). A
    run that went on longer is taken back too, its history cut at `final`: a deck that differs
    only in a later Final Time (--stop-at, or none, against a run to the block's end) runs the
    same steps up to `final` (the explicit step does not depend on it; src/solvers/verlet.cpp)."""
    csv_path = os.path.join(run, "lcm_Disc.csv")
    if not (same_deck(run, text, longer_only=True) and os.path.exists(csv_path)):
        return None
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    if not reaches(rows, final):
        return None
    interval = float(rows[-1]["time"]) - float(rows[-2]["time"])
    return [r for r in rows if float(r["time"]) <= final + 0.5 * interval]


def same_deck(run, text, longer_only):
    """Whether the lcm.yaml in `run` is the deck `text` but for comments and its Final Time: a
    later one only (longer_only, a run to take back), or any (a checkpoint to resume from, which
    kerf allows to go on to another Final Time; docs/checkpoints.md)."""
    deck_path = os.path.join(run, "lcm.yaml")
    if not os.path.exists(deck_path):
        return False
    final_time = lambda line: float(line.split(":")[1]) if line.strip().startswith("Final Time:") else None
    statements = lambda deck_text: [l for l in deck_text.splitlines() if not l.lstrip().startswith("#")]
    with open(deck_path) as f:
        ran, wanted = statements(f.read()), statements(text)
    if len(ran) != len(wanted):
        return False
    for a, b in zip(ran, wanted):
        if a != b and not (final_time(a) is not None and final_time(b) is not None
                           and (final_time(a) >= final_time(b) or not longer_only)):
            return False  # another deck, or (longer_only) one that stopped earlier
    return True


def checkpoints(run):
    """The checkpoints kerf wrote in `run` when it was stopped by a signal (lcm.restart/)."""
    folder = os.path.join(run, "lcm.restart")
    return sorted(f for f in os.listdir(folder) if f.startswith("checkpoint-") and f.endswith(".nc")) \
        if os.path.isdir(folder) else []


def reaches(rows, t_end):
    """Whether a force history reaches time t_end, to within one output interval (its last)."""
    if len(rows) < 2:
        return False
    last, before = float(rows[-1]["time"]), float(rows[-2]["time"])
    return last >= t_end - 1.5 * (last - before)


def say(line):
    """One line to stdout in one write, so lines of runs in parallel threads do not interleave."""
    sys.stdout.write(line + "\n")
    sys.stdout.flush()


def run_one(args, pen, phase, draw=0):
    """Writes and runs (or, with --reuse, takes back) one penetration at one lattice phase, draw
    `draw` of it; returns its steady-window samples and figures."""
    v = VARIANTS[args.variant]
    run = run_folder(args.out, pen, phase, draw)
    name = run_name(pen, phase, draw)
    os.makedirs(run, exist_ok=True)
    text, x0, travel = deck(args.variant, pen, args.speed, args.damage, args.stretch_scaling, args.compressive_stretch,
                            args.material, args.contact_radius, disc_y=phase * v["dx"] / args.phases,
                            stop_at=args.stop_at, damping=args.numerical_damping,
                            disc_friction=args.disc_friction, disc_spin=args.disc_spin,
                            elastic_slip=args.elastic_slip, safety_factor=args.safety_factor - draw * DRAW_STEP,
                            dwell=args.dwell / 1000.0, contact_damping=args.contact_damping,
                            fragment_friction=args.fragment_friction,
                            fragment_friction_model=args.fragment_friction_model)
    wall_path = os.path.join(run, "wall_s.txt")  # the run's wall time, kept for a reused run's sweep row
    rows = finished(run, text, travel / args.speed + args.dwell / 1000.0) if args.reuse else None
    if rows is not None:
        say("%s: reusing the finished run in %s" % (name, run))
        wall = float("nan")
        if os.path.exists(wall_path):
            with open(wall_path) as f:
                wall = float(f.read())
    else:
        # A run stopped by a signal (kerf writes a checkpoint and exits 4) goes on from its
        # checkpoint with --reuse, its wall time so far kept in wall_s.txt; any other run starts
        # over, without the checkpoints of an earlier deck.
        stopped = checkpoints(run)
        resume = args.reuse and bool(stopped) and same_deck(run, text, longer_only=False)
        before = 0.0
        if resume:
            say("%s: resuming the stopped run in %s from %s" % (name, run, stopped[-1]))
            if os.path.exists(wall_path):
                with open(wall_path) as f:
                    before = float(f.read())
        with open(os.path.join(run, "lcm.yaml"), "w") as f:
            f.write(text)
        cmd = kerf_command(args.kerf, "lcm.yaml", args.np, "--quiet", "--restart" if resume else "--fresh")
        start = time.time()
        r = subprocess.run(cmd, cwd=run, capture_output=True, text=True)
        wall = round(before + time.time() - start, 1)  # as kept in wall_s.txt, so a reused run sums the same
        saved = checkpoints(run) if r.returncode == 4 else []
        if saved:
            with open(wall_path, "w") as f:
                f.write("%.1f\n" % wall)
            raise RuntimeError("%s was stopped (kerf wrote %s after %.0f s); run the sweep again with --reuse to "
                               "go on from there" % (name, os.path.join(run, "lcm.restart", saved[-1]), wall))
        if r.returncode != 0:
            raise RuntimeError("kerf failed for %s:\n%s" % (name, r.stderr))
        with open(wall_path, "w") as f:
            f.write("%.1f\n" % wall)
        with open(os.path.join(run, "lcm_Disc.csv")) as f:
            rows = list(csv.DictReader(f))
    finite = all(math.isfinite(float(x[k])) for x in rows for k in ("normal", "rolling", "side"))
    s = steady(rows, x0, travel, args.speed, v["lx"], args.stop_at or 0.75)
    normal = [float(x["normal"]) / 1000 for x in s]
    rolling = [float(x["rolling"]) / 1000 for x in s]
    # The side force's median: fragments thrown against the disc's flank give single samples
    # of several MN that would swamp a mean of a force that is zero by symmetry.
    side = sorted(float(x["side"]) / 1000 for x in s)[len(s) // 2]
    n_mean, n_std = stats(normal)
    say("%s: normal %.1f +- %.1f kN (standard error %.1f), rolling %.2f kN, side (median) %.2f kN"
        " (%d samples, %.0f s)" % (name, n_mean, n_std, standard_error(batch_means(normal)),
                                   stats(rolling)[0], side, len(s), wall))
    if args.dwell > 0:
        last_rows = 2 * v["dx"] / args.speed  # s: the cut's last two rows of points
        cut, blocks = dwell_relaxation(rows, travel / args.speed, last_rows)
        say("%s: disc stopped at %.2f lx: normal %.1f kN over its last 2 rows (%.1f ms), then %s kN "
            "over the dwell's %g ms blocks" % (name, args.stop_at, cut, 1e3 * last_rows,
                                               ", ".join("%.1f" % b for b in blocks), 1e3 * DWELL_BLOCK))
    return dict(rows=rows, normal=normal, rolling=rolling, side=side, finite=finite, wall=wall)


DWELL_BLOCK = 0.002  # s: the dwell's force is averaged over blocks this long


def dwell_relaxation(rows, t_stop, last):
    """How the normal force relaxes on a disc that stopped at t_stop (deck's dwell): its mean over
    the cut's `last` seconds before the stop, and its means over the dwell's consecutive
    DWELL_BLOCK-long blocks (those the history reaches the end of), kN."""
    def mean(a, b):
        values = [float(r["normal"]) / 1000 for r in rows if a <= float(r["time"]) < b]
        return sum(values) / len(values) if values else float("nan")
    blocks = 0
    while reaches(rows, t_stop + (blocks + 1) * DWELL_BLOCK):
        blocks += 1
    return mean(t_stop - last, t_stop), [mean(t_stop + k * DWELL_BLOCK, t_stop + (k + 1) * DWELL_BLOCK)
                                         for k in range(blocks)]


def replicate_error(groups):
    """The standard error of the mean of all runs' means, `groups` of them, each group the runs at
    one lattice position (its replicates): from the runs' scatter about their group's mean,
    pooled over the groups (sum of squares over sum of len - 1 degrees of freedom), over the
    number of runs; NaN where no group has two runs."""
    dof = sum(len(g) - 1 for g in groups)
    if not dof:
        return float("nan")
    scatter = sum((x - sum(g) / len(g)) ** 2 for g in groups for x in g)
    return math.sqrt(scatter / dof / sum(len(g) for g in groups))


def lattice_position(phase, phases):
    """Which lattice position phase k of `phases` (line of cut at k dx / phases) is: k and
    phases - k are mirror images of each other about a row of points (the block is symmetric
    about the centred line of cut, phase 0), so the same position, its side force reversed."""
    return min(phase, phases - phase) if phase else 0


def combine(pen, runs, draws=1):
    """One penetration's sweep row from its runs at every lattice phase (phase by phase, each
    phase's `draws` draws in a row): the mean over the phases of each phase's mean over its
    draws, the samples' pooled standard deviation, the standard error from the runs' batch means
    together (so the spread between phases counts) and, where some lattice position has two runs
    (draws, or mirror phases: lattice_position), the standard error from their scatter about
    each position's mean (replicate_error)."""
    means = [stats(r["normal"])[0] for r in runs]
    phases = len(runs) // draws
    by_phase = [means[j * draws:(j + 1) * draws] for j in range(phases)]
    groups = {}
    for j, phase_means in enumerate(by_phase):
        groups.setdefault(lattice_position(j, phases), []).extend(phase_means)
    pooled = lambda key: math.sqrt(sum(stats(r[key])[1] ** 2 for r in runs) / len(runs))
    se = standard_error([m for r in runs for m in batch_means(r["normal"])])
    return dict(penetration_mm=pen, normal_kN=sum(means) / len(runs), normal_std_kN=pooled("normal"),
                rolling_kN=sum(stats(r["rolling"])[0] for r in runs) / len(runs), rolling_std_kN=pooled("rolling"),
                side_kN=statistics.median(r["side"] for r in runs), samples=sum(len(r["normal"]) for r in runs),
                wall_s=round(sum(r["wall"] for r in runs), 1), finite=int(all(r["finite"] for r in runs)),
                normal_se_kN=se, phases=phases,
                phase_normals_kN=" ".join("%.1f" % (sum(m) / draws) for m in by_phase),
                draws=draws, replicate_se_kN=replicate_error(list(groups.values())))


def run_motion(run):
    """A run's disc path and steady window, read back from its deck (RUN/lcm.yaml): the disc
    centre's start x0 and speed (Position X: "X0 + SPEED*t"), the block's length and where the
    steady window ends, as a fraction of that length (0.75, or the --stop-at the run ended at, or
    where the disc stopped for a dwell: Position X: "X0 + SPEED*min(t, T_STOP)")."""
    with open(os.path.join(run, "lcm.yaml")) as f:
        text = f.read()
    m = re.search(r'Position X: "([-0-9.eE]+) *\+ *([0-9.eE+-]+)\*(?:t|min\(t, *([0-9.eE+-]+)\))"', text)
    x0, speed = float(m.group(1)), float(m.group(2))
    lx = float(re.search(r"X Length: *([0-9.eE+-]+)", text).group(1))
    final = float(re.search(r"Final Time: *([0-9.eE+-]+)", text).group(1))
    if m.group(3) is not None:
        final = min(final, float(m.group(3)))
    return x0, speed, lx, min(0.75, (x0 + speed * final) / lx)


def speed_of(folder, penetration=None):
    """The rolling speed of a sweep's run at this penetration (None: of its first run)."""
    if penetration is None:
        runs = sorted(n for n in os.listdir(folder) if os.path.exists(os.path.join(folder, n, "lcm.yaml")))
        if not runs:
            raise ValueError("%s holds no run (no p<P>/lcm.yaml)" % folder)
        return run_motion(os.path.join(folder, runs[0]))[1]
    return run_motion(os.path.join(folder, "p%g" % penetration))[1]


def speed_change(fast, slow):
    """Pairs the runs of the sweeps at two speeds (FAST/p<P>[-y<k>] with SLOW's folders of the same
    name, e.g. sweeps at half the other's speed) over the steady window all cover (the shortest
    one's, when one ran --stop-at). FAST and SLOW are each a sweep folder or a list of them. Each
    folder's draws (--draws: p<P>[-y<k>]-d<d>) and each further folder at one speed are
    replicates, the same scene drawn again (a slightly different step, another number of ranks)
    where one run is one draw of a chaotic spread. Only the (penetration, phase) runs every
    replicate has count, so each replicate covers the same lattice phases.

    Per penetration and speed: each phase's mean normal force (the replicates' mean), the
    lattice mean (over phases and replicates) with two standard errors: `se`, by batch means
    over every run's window (the scatter within runs, as combine's), and `replicate_se`, from
    the replicates' scatter about their phase's mean, pooled over the phases (replicate_error;
    NaN with one replicate); and the relative change of the normal and rolling forces from FAST
    to SLOW, the normal's with both errors (the two speeds' errors, independent, in quadrature)."""
    fast = [fast] if isinstance(fast, str) else list(fast)
    slow = [slow] if isinstance(slow, str) else list(slow)
    def replicates(folder):  # per draw, {(penetration, phase): run folder}, as run_folder names them
        draws = {}
        for name in os.listdir(folder):
            m = re.fullmatch(r"p([0-9.]+)(?:-y([0-9]+))?(?:-d([0-9]+))?", name)
            if m and os.path.exists(os.path.join(folder, name, "lcm_Disc.csv")):
                draws.setdefault(int(m.group(3) or 0), {})[(float(m.group(1)), int(m.group(2) or 0))] = \
                    os.path.join(folder, name)
        return [draws[d] for d in sorted(draws)]
    sides = [[r for folder in side for r in replicates(folder)] for side in (fast, slow)]
    both = set.intersection(*(set(r) for side in sides for r in side)) if all(sides) else set()
    if not both:
        raise ValueError("no penetration and phase has a finished run in every one of %s" % ", ".join(fast + slow))
    motion = {run: run_motion(run) for side in sides for r in side for key, run in r.items() if key in both}
    for folders, side in zip((fast, slow), sides):
        speeds = {motion[r[key]][1] for r in side for key in both}
        if len(speeds) > 1:
            raise ValueError("the replicates %s are at different speeds (%s m/s)"
                             % (", ".join(folders), ", ".join("%g" % v for v in sorted(speeds))))
    end = min(m[3] for m in motion.values())
    def window(run):
        x0, speed, lx, _ = motion[run]
        with open(os.path.join(run, "lcm_Disc.csv")) as f:
            rows = list(csv.DictReader(f))
        if not reaches(rows, (end * lx - x0) / speed):
            raise ValueError("%s: the force history ends before the disc centre reaches %.2f of the block's length "
                             "(a run still going?)" % (run, end))
        s = steady(rows, x0, None, speed, lx, end)
        return [float(r["normal"]) / 1000 for r in s], [float(r["rolling"]) / 1000 for r in s]
    out = []
    for pen in sorted({p for p, _ in both}):
        keys = sorted(key for key in both if key[0] == pen)
        results = []
        for side in sides:
            w = [[window(r[key]) for key in keys] for r in side]  # [replicate][phase]
            means = [[stats(normal)[0] for normal, _ in phases] for phases in w]
            phase_normals = [sum(m[j] for m in means) / len(means) for j in range(len(keys))]
            results.append(dict(
                speed=motion[side[0][keys[0]]][1], replicates=len(side), phase_normals=phase_normals,
                replicate_normals=means, normal=sum(phase_normals) / len(keys),
                rolling=sum(stats(rolling)[0] for phases in w for _, rolling in phases) / (len(keys) * len(side)),
                se=standard_error([m for phases in w for normal, _ in phases for m in batch_means(normal)]),
                replicate_se=replicate_error([[m[j] for m in means] for j in range(len(keys))])))
        f, s = results
        ratio = s["normal"] / f["normal"]
        error = lambda key: ratio * math.hypot(f[key] / f["normal"], s[key] / s["normal"])
        out.append(dict(penetration_mm=pen, end=end, phases=[k for _, k in keys],
                        fast=f, slow=s, normal_change=ratio - 1.0, rolling_change=s["rolling"] / f["rolling"] - 1.0,
                        normal_change_se=error("se"), normal_change_replicate_se=error("replicate_se")))
    return out


def read_sweep(folder):
    """FOLDER/sweep.csv's rows, numbers as floats (the phases' means stay a string)."""
    with open(os.path.join(folder, "sweep.csv")) as f:
        return [{k: (x if k == "phase_normals_kN" else float(x)) for k, x in r.items()} for r in csv.DictReader(f)]


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--variant", default="coarse", choices=sorted(VARIANTS))
    a.add_argument("--pen", type=float, nargs="+", default=[3, 4, 6, 7])
    # 5 m/s: the speed below which the forces no longer depend on it (README, "Cutting speed");
    # the convergence runs of the README used 10 m/s, which gives 25 % more.
    a.add_argument("--speed", type=float, default=5.0)
    a.add_argument("--kerf", default=os.path.join(HERE, "..", "..", "build", "kerf"))
    a.add_argument("--np", type=int, default=1)
    a.add_argument("--jobs", type=int, default=1, help="runs at once (each on --np ranks)")
    a.add_argument("--phases", type=int, default=1,
                   help="run each penetration with the disc's line of cut at this many positions across the "
                        "lattice (k dx / PHASES, k = 0 .. PHASES-1) and average them")
    a.add_argument("--draws", type=int, default=1,
                   help="run each penetration and phase this many times, draw d at the Safety Factor less d x %g "
                        "(another draw of a chaotic run), and average them; their scatter gives a second "
                        "standard error (replicate_se_kN)" % DRAW_STEP)
    a.add_argument("--stop-at", type=float, default=None, metavar="FRACTION",
                   help="end each run when the disc centre reaches this fraction of the block's length "
                        "(0.25 < FRACTION <= 0.75; the steady window ends there too): a shorter run for a check, "
                        "e.g. of the speed")
    a.add_argument("--dwell", type=float, default=0.0, metavar="MS",
                   help="with --stop-at: stop the disc there and hold it for MS milliseconds, and print how the normal "
                        "force relaxes meanwhile (a rate-independent response would hold it); the steady window "
                        "ends at the stop")
    a.add_argument("--reuse", action="store_true",
                   help="take back a run whose folder holds the same deck and a finished force history, and "
                        "resume one that was stopped by a signal from its checkpoint")
    a.add_argument("--damage", default="tension", choices=sorted(DAMAGE))
    a.add_argument("--stretch-scaling", default="fixed", choices=["fixed", "energy"],
                   help="fixed: the paper's critical stretch at every spacing; energy: scaled with the horizon so "
                        "that the fracture energy stays the paper's (s_c sqrt(16 mm / delta))")
    a.add_argument("--material", default="lps", choices=sorted(MATERIALS),
                   help="lps: LPS ('Elastic', surface softening); pals: PALS (no surface effect; damaged points' "
                        "multipliers recomputed); pals-keep: PALS as Peridigm's (multipliers kept after damage)")
    a.add_argument("--compressive-stretch", type=float, default=None,
                   help="tension-compression: the critical compressive stretch (default 0.01)")
    a.add_argument("--contact-radius", type=float, default=0.6,
                   help="the fragments' Short Range Force contact radius / dx (default 0.6): how close two points "
                        "whose bond broke come before they repel, so how much load crushed rock carries")
    a.add_argument("--numerical-damping", type=float, default=0.0, metavar="ETA",
                   help="the Verlet solver's Numerical Damping: the fraction of every point's velocity removed per "
                        "step (0 <= ETA < 1; default 0, undamped); ETA / dt is the mass-proportional damping rate")
    a.add_argument("--contact-damping", type=float, default=0.0, metavar="ZETA",
                   help="the fragments' Short Range Force Damping Ratio: a dashpot beside each pair's spring, ZETA "
                        "times critical (0 <= ZETA <= 1; default 0, Peridigm's elastic contact), so freed points stop "
                        "rattling")
    a.add_argument("--fragment-friction", type=float, default=0.5, metavar="MU",
                   help="the fragments' Short Range Force Friction Coefficient (default 0.5): the friction between "
                        "points whose bond broke")
    a.add_argument("--fragment-friction-model", default="Velocity", choices=["Velocity", "Stick Slip"],
                   help="the fragments' Short Range Force Friction Model: Velocity (default, Peridigm's: mu N against "
                        "the pair's relative velocity, which creeps under a load below mu N) or Stick Slip (a "
                        "tangential spring per pair bounded by mu N, which holds it)")
    a.add_argument("--disc-friction", default="Velocity", choices=["Velocity", "Stick Slip"],
                   help="the disc's Friction Model: Velocity (default; rate-dependent at slow sliding) or Stick Slip "
                        "(a penalty on the tangential slip bounded by mu N: rate-independent)")
    a.add_argument("--elastic-slip", type=float, default=0.0, metavar="FRACTION",
                   help="with --disc-friction \"Stick Slip\": the slip at which a stuck point's friction reaches "
                        "mu N, as a fraction of dx (default 0: the penalty stiffness's own, mu times the penetration)")
    a.add_argument("--safety-factor", type=float, default=0.7, metavar="SF",
                   help="the Verlet solver's Safety Factor (default 0.7); a slightly different one (0.69) gives another "
                        "draw of a run whose force is chaotic, for an ensemble")
    a.add_argument("--disc-spin", default="prescribed", choices=["prescribed", "free"],
                   help="prescribed: the disc spins at the no-slip rate (default); free: it turns on its bearing "
                        "under the friction's moment (Free Spin, moment of inertia %g kg m^2)" % DISC_INERTIA)
    a.add_argument("--check", nargs=2, type=float, metavar=("LOW_KN", "HIGH_KN"),
                   help="exit 1 unless, at every penetration, every force sample is finite, the mean normal force "
                        "is within [LOW, HIGH] kN, the rolling/normal ratio within [0.02, 0.5] and the side "
                        "force's median within 5%% of the normal force (it is zero by symmetry)")
    a.add_argument("--out", default=None)
    a.add_argument("--no-plot", action="store_true")
    a.add_argument("--plot-only", action="store_true", help="plot OUT/sweep.csv and the runs' histories again")
    args = a.parse_args()
    if args.jobs < 1 or args.phases < 1 or args.draws < 1:
        a.error("--jobs, --phases and --draws must be at least 1")
    if not 0.0 <= args.numerical_damping < 1.0:
        a.error("--numerical-damping %g: expected a fraction of the velocity per step in [0, 1)" % args.numerical_damping)
    if not 0.0 <= args.contact_damping <= 1.0:
        a.error("--contact-damping %g: expected a fraction of critical damping in [0, 1]" % args.contact_damping)
    if args.fragment_friction < 0.0:
        a.error("--fragment-friction %g: expected a friction coefficient >= 0" % args.fragment_friction)
    if args.elastic_slip < 0.0 or (args.elastic_slip > 0.0 and args.disc_friction != "Stick Slip"):
        a.error("--elastic-slip %g: expected a fraction of dx >= 0, and only with --disc-friction \"Stick Slip\""
                % args.elastic_slip)
    if not 0.0 < args.safety_factor <= 1.0:
        a.error("--safety-factor %g: expected a fraction of the stable step in (0, 1]" % args.safety_factor)
    if args.safety_factor - (args.draws - 1) * DRAW_STEP <= 0.0:
        a.error("--draws %d: the last draw's Safety Factor %g - %d x %g is not positive"
                % (args.draws, args.safety_factor, args.draws - 1, DRAW_STEP))
    if args.stop_at is not None and not 0.25 < args.stop_at <= 0.75:
        a.error("--stop-at %g: expected a fraction of the block's length in (0.25, 0.75]" % args.stop_at)
    if args.dwell < 0.0 or (args.dwell > 0.0 and args.stop_at is None):
        a.error("--dwell %g: expected milliseconds >= 0, and only with --stop-at (where the disc stops)" % args.dwell)
    args.out = args.out or os.path.join(HERE, "results", args.variant)
    out = args.out
    os.makedirs(out, exist_ok=True)
    v = VARIANTS[args.variant]
    if args.plot_only:
        results = read_sweep(out)
        args.speed = speed_of(out, results[0]["penetration_mm"])  # the runs', not the command line's
        histories = {r["penetration_mm"]: list(csv.DictReader(open(os.path.join(run_folder(out, r["penetration_mm"], 0),
                                                                                 "lcm_Disc.csv"))))
                     for r in results}
        plot(results, histories, out, args, v)
        return
    tasks = [(pen, phase, draw) for pen in args.pen for phase in range(args.phases) for draw in range(args.draws)]
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {task: pool.submit(run_one, args, *task) for task in tasks}
        try:
            runs = {task: f.result() for task, f in futures.items()}
        except RuntimeError as e:
            sys.exit(str(e))
    results = [combine(pen, [runs[(pen, k, d)] for k in range(args.phases) for d in range(args.draws)], args.draws)
               for pen in sorted(args.pen)]
    histories = {pen: runs[(pen, 0, 0)]["rows"] for pen in args.pen}
    for r in results:
        replicates = ("; %d draws" % r["draws"] if r["draws"] > 1 else "") + (
            "; from the replicates' scatter %.1f" % r["replicate_se_kN"] if math.isfinite(r["replicate_se_kN"]) else "")
        print("p = %g mm: normal %.1f +- %.1f kN (standard error %.1f; phases %s%s), rolling %.2f +- %.2f kN, "
              "side (median) %.2f kN (%d samples)" % (r["penetration_mm"], r["normal_kN"], r["normal_std_kN"],
                                                      r["normal_se_kN"], r["phase_normals_kN"], replicates, r["rolling_kN"],
                                                      r["rolling_std_kN"], r["side_kN"], r["samples"]), flush=True)
    slope, slope_se = trend(results)[:2]
    if math.isfinite(slope):
        print("normal force against penetration: %.1f +- %.1f kN/mm (weighted least squares)" % (slope, slope_se))
    with open(os.path.join(out, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(results[0]))
        w.writeheader()
        w.writerows(results)
    if not args.no_plot:
        plot(results, histories, out, args, v)
    if args.check and not check(results, *args.check):
        sys.exit(1)


def check(results, low, high):
    """The suite's check of a sweep: finite forces, the mean normal force in a band, a rolling/normal
    ratio of the CSM's order and a side force that keeps the symmetry."""
    ok = True
    for r in results:
        ratio = r["rolling_kN"] / r["normal_kN"] if r["normal_kN"] > 0 else float("nan")
        tests = [("finite forces", r["finite"] == 1),
                 ("normal %.1f kN in [%g, %g]" % (r["normal_kN"], low, high), low <= r["normal_kN"] <= high),
                 ("rolling/normal %.3f in [0.02, 0.5]" % ratio, 0.02 <= ratio <= 0.5),
                 ("|side| %.2f kN <= 5%% of normal" % abs(r["side_kN"]), abs(r["side_kN"]) <= 0.05 * r["normal_kN"])]
        for name, passed in tests:
            print("check p = %g mm: %s: %s" % (r["penetration_mm"], name, "PASS" if passed else "FAIL"))
            ok = ok and passed
    return ok


def plot(results, histories, out, args, v):
    try:
        import matplotlib
    except ImportError:
        sys.exit("lcm.py: the plots need python3-matplotlib (Debian's, for /usr/bin/python3): "
                 "scripts/setup.sh --bench-tools installs it; the numbers are in " + os.path.join(out, "sweep.csv"))
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ps = sorted(CSM)
    ax.fill_between(ps, [CSM[p][0] for p in ps], [CSM[p][1] for p in ps], color="0.85",
                    label="CSM model, tip 12.7-19 mm (normal)")
    pens = [r["penetration_mm"] for r in results]
    ax.errorbar(pens, [r["normal_kN"] for r in results], yerr=[r["normal_std_kN"] for r in results], fmt="none",
                ecolor="C0", alpha=0.35, lw=4, label="Kerf normal, samples' std")
    if all("normal_se_kN" in r for r in results):  # sweeps written before the standard error have only the std
        phases, draws = int(results[0].get("phases", 1)), int(results[0].get("draws", 1))
        runs = ", ".join(([] if phases == 1 else ["%d lattice phases" % phases]) + ([] if draws == 1 else ["%d draws" % draws]))
        ax.errorbar(pens, [r["normal_kN"] for r in results], yerr=[2 * mean_error(r) for r in results],
                    fmt="o-", color="C0", capsize=3,
                    label="Kerf normal, mean +- 2 standard errors" + (" (%s)" % runs if runs else ""))
        slope, slope_se, xm, ym = trend(results)
        if math.isfinite(slope):
            ends = [min(pens), max(pens)]
            ax.plot(ends, [ym + slope * (x - xm) for x in ends], ":", color="C0", lw=1,
                    label="weighted fit: %.1f +- %.1f kN/mm" % (slope, slope_se))
    else:
        ax.plot(pens, [r["normal_kN"] for r in results], "o-", color="C0", label="Kerf normal (mean)")
    ax.errorbar(pens, [r["rolling_kN"] for r in results], color="C1",
                yerr=[r["rolling_std_kN"] for r in results], fmt="s-", label="Kerf rolling")
    ax.plot(ps, [0.5 * sum(CSM[p]) * math.tan(0.5 * math.acos((R - p / 1000) / R)) for p in ps], "k--",
            lw=0.8, label="CSM rolling (band middle)")
    ax.set_xlabel("penetration (mm)")
    ax.set_ylabel("mean force (kN)")
    ax.set_title("LCM disc cutter, %s variant (dx = %g mm), %g m/s" % (args.variant, v["dx"] * 1000, args.speed))
    ax.legend(fontsize=7, loc="center", bbox_to_anchor=(0.5, 0.36))  # between the rolling and the normal forces
    fig.tight_layout()
    fig.savefig(os.path.join(out, "lcm_forces.png"), dpi=110)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for pen, rows in histories.items():
        ax.plot([float(x["time"]) * 1000 for x in rows], [float(x["normal"]) / 1000 for x in rows], lw=0.8,
                label="normal, p = %g mm" % pen)
    ax.set_xlabel("time (ms)")
    ax.set_ylabel("force (kN)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "lcm_force_time.png"), dpi=110)


if __name__ == "__main__":
    main()
