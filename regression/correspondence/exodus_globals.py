"""Global variables of an Exodus file, read through ncdump: globals(path) -> (times, {name: series})."""
import re
import subprocess


def read(path):
    out = subprocess.run(["ncdump", "-v", "name_glo_var,vals_glo_var,time_whole", path], capture_output=True,
                         universal_newlines=True, check=True).stdout
    names = re.findall(r'"([^"]+)"', out.split("name_glo_var =")[1].split(";")[0])
    vals = [float(v) for v in out.split("vals_glo_var =")[1].split(";")[0].replace("\n", " ").split(",")]
    times = [float(v) for v in out.split("time_whole =")[1].split(";")[0].replace("\n", " ").split(",")]
    n = len(names)
    return times, {name: vals[k::n] for k, name in enumerate(names)}
