"""Driver: python3 -m kerf_bench [options] (bench/run.sh sets PYTHONPATH); see bench/README.md."""
import argparse
import datetime
import os
import shutil
import sys
import tempfile

from . import accuracy, core, machining, report, skip, stability, throughput

ALL = "abcdefghij"
TITLES = {"a": "a_anchor", "b": "b_points", "c": "c_horizon", "d": "d_neighbor_search", "e": "e_accuracy",
          "f": "f_throughput", "g": "g_growth_plots", "h": "h_stability", "i": "i_skip",
          "j": "j_correspondence"}


def main():
    ap = argparse.ArgumentParser(description="Kerf benchmark suite")
    ap.add_argument("--quick", action="store_true", help="smaller suite (a few minutes on 2 cores)")
    ap.add_argument("--label", default=None, help="results folder name under bench/results (default: date)")
    ap.add_argument("--only", default=ALL, help="benchmarks to run, e.g. 'a' or 'bd' (default %s)" % ALL)
    ap.add_argument("--repeat", type=int, default=None, help="repeats of each timed case (default 1 quick, 3 full)")
    ap.add_argument("--np", type=int, default=2, help="ranks of the parallel runs (default 2)")
    ap.add_argument("--keep", action="store_true", help="keep the temporary deck/output folder")
    ap.add_argument("--timeout", type=int, default=1800, help="seconds per kerf run")
    ap.add_argument("--retries", type=int, default=None,
                    help="rerun a case up to this many more times when other processes kept more than "
                         "0.3 CPUs busy during it (default 0 quick, 2 full)")
    ap.add_argument("--max-wait", type=float, default=None,
                    help="before each run, wait up to this many seconds for other processes to use < 0.3 CPUs "
                         "(default 10 quick, 90 full; 0 disables)")
    cfg = ap.parse_args()
    cfg.kerf = os.path.abspath(os.environ.get("KERF", os.path.join(core.REPO, "build", "kerf")))
    if not (os.path.isfile(cfg.kerf) and os.access(cfg.kerf, os.X_OK)):
        sys.exit("bench: no kerf executable at %s (set KERF=/path/to/kerf)" % cfg.kerf)
    cfg.mpirun = shutil.which("mpirun") or "mpirun"
    cfg.gnu_time = "/usr/bin/time" if os.access("/usr/bin/time", os.X_OK) else None
    cfg.repeat = cfg.repeat or (1 if cfg.quick else 3)
    cfg.scaling_steps = 10
    cfg.load_start = "%.2f %.2f %.2f" % os.getloadavg()
    only = [c for c in ALL if c in cfg.only]
    started = datetime.datetime.now()
    label = cfg.label or started.strftime("%Y-%m-%d_%H%M%S") + ("_quick" if cfg.quick else "")
    outdir = os.path.join(core.BENCH_DIR, "results", label)
    os.makedirs(outdir, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="kerf-bench-")
    if cfg.max_wait is None:
        cfg.max_wait = 10.0 if cfg.quick else 90.0
    if cfg.retries is None:
        cfg.retries = 0 if cfg.quick else 2
    sys.stderr.write("bench: kerf %s, %s mode, results in %s, decks and outputs in %s\n" % (
        cfg.kerf, "quick" if cfg.quick else "full", outdir, tmp))
    try:
        return run_all(cfg, only, started, outdir, tmp)
    finally:
        if cfg.keep:
            sys.stderr.write("bench: kept %s (runs.log has every command and its stderr)\n" % tmp)
        else:
            shutil.rmtree(tmp, ignore_errors=True)


def run_all(cfg, only, started, outdir, tmp):
    runner = core.Runner(cfg.kerf, tmp, cfg.mpirun, cfg.gnu_time, cfg.timeout, cfg.max_wait, cfg.retries)
    results, sections, files, failed = {}, [], [], 0
    for b in only:
        t0 = datetime.datetime.now()
        sys.stderr.write("bench %s (%s)\n" % (b, TITLES[b]))
        if b in core.BENCHES:
            results[b] = core.BENCHES[b](runner, cfg)
            core.write_csv(os.path.join(outdir, core.NAMES[b] + ".csv"), results[b])
            failed += sum(1 for r in results[b] if not r["ok"])
        elif b == "e":
            rows = accuracy.run(runner, cfg)
            failed += sum(1 for r in rows if not r["ok"])
            sections.append(report.section_e(rows, outdir, cfg, files))
        elif b == "f":
            res = throughput.run(runner, cfg)
            failed += sum(1 for r in res["rows"] if not r["ok"])
            sections.append(report.section_f(res, outdir, cfg, files))
        elif b == "g":
            sections.append(report.section_g(results, outdir, files))
        elif b == "h":
            sections.append(report.section_h(stability.run(runner, cfg), outdir, cfg, files))
        elif b == "j":
            res = machining.run(runner, cfg)
            failed += sum(1 for r in res["taylor"] if not r["ok"])
            sections.append(report.section_j(res, outdir, cfg, files))
        elif b == "i":
            res = skip.run(runner, cfg)
            failed += sum(1 for r in res["rows"] if not r["ok"])
            sections.append(report.section_i(res, outdir, cfg, files))
        sys.stderr.write("bench %s: %.0f s\n" % (b, (datetime.datetime.now() - t0).total_seconds()))
    finished = datetime.datetime.now()
    text = core.summary(cfg, results, started, finished, tmp, extra_sections=sections, extra_files=files)
    with open(os.path.join(outdir, "summary.md"), "w") as fh:
        fh.write(text)
    runner.log.close()
    sys.stderr.write("bench: wrote %s (%.0f s)\n" % (os.path.join(outdir, "summary.md"),
                                                   (finished - started).total_seconds()))
    if failed:
        sys.stderr.write("bench: %d timed run(s) failed; see the CSVs' error column\n" % failed)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
