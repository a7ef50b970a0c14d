"""Kerf benchmark suite (bench/run.sh runs `python3 -m kerf_bench`); see bench/README.md.

core        decks of the throughput boxes, running kerf, parsing its summary; benchmarks a-d and their summary
decks       YAML decks and Text File point clouds for the other benchmarks
exodus      a standard-library reader of kerf's Exodus (netCDF classic) output
accuracy    e: run time against error (wave speed, elastic constants, bond-breaking time)
throughput  f: bond updates/s per core, memory per point/bond, scaling, STREAM triad
stability   h: energy balance, critical time step, noise growth
skip        i: the cost of unused models and unrequested outputs
plots       PNG plots (matplotlib)
report      CSVs, plots and summary sections of e-i (g: the cost-growth plots from b and c)
"""
