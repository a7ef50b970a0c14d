#!/usr/bin/env bash
# Rigid tools (contact/rigid_bodies.hpp), checked against mechanics:
#  1. resting.yaml: two points under a body force on a rigid half space; the floor's mean normal
#     reaction over the run equals their weight rho g V (1%).
#  2. rolling.yaml: a disc cutter crossing an elastic block at a fixed penetration with friction
#     0.3. Rolling without slip the drag is small (|rolling force| < 5% of mu N); sliding
#     (no spin) the drag reaches at most the Coulomb bound mu N and at least 0.6 mu N (points under
#     the tip partly stick and ride along with it); the side force vanishes by symmetry. The sliding
#     run on 2 ranks gives the same reactions (1e-6).
#  2b. Friction Model "Stick Slip" (a penalty on the tangential slip with the Coulomb bound) is
#     rate-independent: sliding at 20 and at 10 m/s over the same stretch of the block drags with
#     the same mu N (2 %), at least 0.9 mu N. The default "Velocity" model's drag at both speeds is
#     printed beside it (its cap at the force that stops a point within one step makes it a
#     viscosity at slow sliding).
#  2c. Free Spin (a disc on its bearing) with Stick Slip friction drags with less than 5 % of mu N
#     (2 ranks: the same force history within 1e-8 of the normal force);
#     the same disc with its spin prescribed at the no-slip rate slips over its sunk-in contact arc
#     and is pushed on with nearly the full mu N (below -0.9 mu N).
#  3. the reactions are also Exodus global variables (Disc_Normal_Force, ...).
#  4. a tool's own Output Frequency: resting.yaml with Exodus records every 100 steps and the
#     floor's CSV every 7 steps writes exactly every 7th row of the every-step run's CSV.
#  4b. Stick Slip's Elastic Slip: the two resting points pulled along x by half their Coulomb
#     bound (0.5 mu rho g, ramped in over 5 ms while the contact settles) and damped to rest
#     stick at a tangential offset of half the Elastic Slip gamma (the tangential spring
#     mu N / gamma holds 0.5 mu N there: 1 %); without it (the Penalty Stiffness as the
#     tangential one) at 0.5 mu phi, phi = rho g / k the penetration.
# usage: run_tools.sh KERF MPIEXEC WORKDIR
set -u
kerf=$1 mpiexec=$2 work=$3
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
cp "$here"/two_points.txt "$here"/resting.yaml .
fail() { echo "FAIL: $*"; exit 1; }
mean() {  # mean CSV COLUMN [TMIN TMAX]
  python3 -c "
import csv, sys
rows = [r for r in csv.DictReader(open('$1')) if ${3:-0} <= float(r['time']) <= ${4:-1e300}]
print(sum(float(r['$2']) for r in rows) / len(rows))"
}
"$kerf" resting.yaml --quiet || fail "resting run"
weight=$(python3 -c "print(7800.0 * 9810.0 * 2e-9)")
normal=$(mean resting_Floor.csv normal)
echo "resting: mean normal reaction $normal N, weight $weight N"
python3 -c "import sys; sys.exit(abs($normal / $weight - 1) > 0.01)" || fail "mean reaction is not the weight"
mkdir -p sampled
sed -e 's/^    Output Frequency: 1$/    Output Frequency: 100/' \
    -e 's/^      Penalty Stiffness: 1.0e13$/      Penalty Stiffness: 1.0e13\n      Output Frequency: 7/' resting.yaml > sampled/resting.yaml
grep -q "^      Output Frequency: 7" sampled/resting.yaml || fail "could not write the sampled deck"
cp two_points.txt sampled/
(cd sampled && "$kerf" resting.yaml --quiet) || fail "sampled run"
python3 -c "
import sys
every = open('resting_Floor.csv').read().splitlines()
sampled = open('sampled/resting_Floor.csv').read().splitlines()
want = every[:1] + every[1::7]
print('sampled CSV: %d rows (every-step run: %d)' % (len(sampled) - 1, len(every) - 1))
sys.exit(sampled != want or len(want) < 10)" || fail "the floor's Output Frequency 7 does not write every 7th step"

for gamma in 1.0e-5 0; do
  d=elastic_slip_$gamma && mkdir -p $d && cp two_points.txt $d/
  extra='      Friction Coefficient: 0.3\n      Friction Model: "Stick Slip"'
  [ $gamma = 0 ] || extra="$extra\n      Elastic Slip: $gamma"
  sed -e "s/^      Penalty Stiffness: 1.0e13$/      Penalty Stiffness: 1.0e13\n$extra/" \
      -e 's/^      Safety Factor: 0.1$/      Safety Factor: 0.1\n      Numerical Damping: 0.01/' \
      -e 's/^  Solver:$/    Pull:\n      Type: "Body Force"\n      Block: "block_1"\n      Coordinate: "x"\n      Value: "0.5*0.3*7800.0*9810.0*min(1, 200*t)"\n  Solver:/' \
      resting.yaml > $d/resting.yaml
  grep -q "Numerical Damping" $d/resting.yaml && grep -q "Pull:" $d/resting.yaml || fail "could not write the $d deck"
  (cd $d && "$kerf" resting.yaml --quiet) || fail "$d run"
done
grep -q "Elastic Slip: 1.0e-5" elastic_slip_1.0e-5/resting.yaml || fail "could not write the Elastic Slip deck"
if command -v ncdump > /dev/null; then
  python3 -c "
import sys
sys.path.insert(0, '$here/../kerf_diff')
from independent_check import read
phi = 7800.0 * 9810.0 / 1.0e13
for path, want in (('elastic_slip_1.0e-5/resting.e', 0.5e-5), ('elastic_slip_0/resting.e', 0.5 * 0.3 * phi)):
    ux = read(path)['DisplacementX'][-1]
    print('stuck under half the Coulomb bound (%s): offsets %s m, expected %.4e' % (path.split('/')[0], ' '.join('%.4e' % u for u in ux.values()), want))
    if max(abs(u / want - 1) for u in ux.values()) > 0.01: sys.exit(1)" ||
    fail "a stuck point's offset is not half the Elastic Slip (or 0.5 mu phi without it)"
fi

for mode in roll slide slide_np2; do
  mkdir -p $mode
  rolling=true; [ "$mode" = roll ] || rolling=false
  sed "s/ROLLING/$rolling/" "$here/rolling.yaml" > $mode/rolling.yaml
  if [ "$mode" = slide_np2 ]; then
    (cd $mode && "$mpiexec" -n 2 "$kerf" rolling.yaml --quiet) || fail "$mode run"
  else
    (cd $mode && "$kerf" rolling.yaml --quiet) || fail "$mode run"
  fi
done
# Averages over the steady part of the crossing (the disc is wholly on the block).
for mode in roll slide slide_np2; do
  for c in normal rolling side; do eval "${mode}_$c=$(mean $mode/rolling_Disc.csv $c 0.0008 0.0014)"; done
done
echo "rolling: normal $roll_normal N, rolling $roll_rolling N, side $roll_side N"
echo "sliding: normal $slide_normal N, rolling $slide_rolling N, side $slide_side N (mu N = $(python3 -c "print(0.3*$slide_normal)") N)"
python3 -c "import sys; sys.exit(abs($roll_rolling) > 0.05 * 0.3 * $roll_normal)" || fail "rolling without slip drags"
python3 -c "import sys; r = $slide_rolling / (0.3 * $slide_normal); sys.exit(not 0.6 < r <= 1.0 + 1e-9)" ||
  fail "sliding drag is not between 0.6 mu N and the Coulomb bound mu N"
python3 -c "import sys; sys.exit(abs($roll_side) > 1e-3 * $roll_normal or abs($slide_side) > 1e-3 * $slide_normal)" || fail "side force"
python3 -c "import sys; sys.exit(abs($slide_np2_normal / $slide_normal - 1) > 1e-6 or abs($slide_np2_rolling / $slide_rolling - 1) > 1e-6)" ||
  fail "2 ranks give other reactions ($slide_np2_normal, $slide_np2_rolling)"
for model in velocity stickslip; do
  for speed in 20 10; do
    d=rate_${model}_$speed && mkdir -p $d
    final=$(python3 -c "print(1.5e-3 * 20 / $speed)")
    sed -e "s/ROLLING/false/" -e "s/+ 20.0\*t/+ $speed.0*t/" -e "s/Final Time: 1.5e-3/Final Time: $final/" "$here/rolling.yaml" > $d/rolling.yaml
    [ $model = stickslip ] && sed -i 's/^      Friction Coefficient: 0.3$/      Friction Coefficient: 0.3\n      Friction Model: "Stick Slip"/' $d/rolling.yaml
    grep -q "+ $speed.0\*t" $d/rolling.yaml || fail "could not write the $speed m/s deck"
    (cd $d && "$kerf" rolling.yaml --quiet) || fail "$d run"
    t0=$(python3 -c "print(0.0008 * 20 / $speed)") t1=$(python3 -c "print(0.0014 * 20 / $speed)")
    eval "${model}_${speed}=$(python3 -c "print($(mean $d/rolling_Disc.csv rolling $t0 $t1) / (0.3 * $(mean $d/rolling_Disc.csv normal $t0 $t1)))")"
  done
done
grep -q '"Stick Slip"' rate_stickslip_10/rolling.yaml || fail "could not write the Stick Slip deck"
# A disc on its bearing (Free Spin, steel disc 0.1 m x 4 mm: I = m R^2 / 2 = 3.1e-4 kg m^2) with
# Stick Slip friction: it turns until the friction's moment about the axle vanishes, so it drags
# little, where the prescribed no-slip spin slips over the sunk-in contact arc with the full mu N.
for spin in prescribed free; do
  d=bearing_$spin && mkdir -p $d
  sed -e "s/ROLLING/true/" -e 's/^      Friction Coefficient: 0.3$/      Friction Coefficient: 0.3\n      Friction Model: "Stick Slip"/' "$here/rolling.yaml" > $d/rolling.yaml
  [ $spin = free ] && sed -i 's/^      Rolling: true$/      Rolling: true\n      Free Spin: true\n      Moment of Inertia: 3.1e-4/' $d/rolling.yaml
  (cd $d && "$kerf" rolling.yaml --quiet) || fail "$d run"
  eval "bearing_${spin}=$(python3 -c "print($(mean $d/rolling_Disc.csv rolling 0.0008 0.0014) / (0.3 * $(mean $d/rolling_Disc.csv normal 0.0008 0.0014)))")"
done
grep -q "Free Spin: true" bearing_free/rolling.yaml || fail "could not write the Free Spin deck"
mkdir -p bearing_free_np2 && cp bearing_free/rolling.yaml bearing_free_np2/
(cd bearing_free_np2 && "$mpiexec" -n 2 "$kerf" rolling.yaml --quiet) || fail "Free Spin run on 2 ranks"
python3 -c "
import csv, sys
a = list(csv.DictReader(open('bearing_free/rolling_Disc.csv'))); b = list(csv.DictReader(open('bearing_free_np2/rolling_Disc.csv')))
scale = max(abs(float(r['normal'])) for r in a)
sys.exit(len(a) != len(b) or max(abs(float(x[k]) - float(y[k])) for x, y in zip(a, b) for k in ('normal', 'rolling')) > 1e-8 * scale)" ||
  fail "Free Spin on 2 ranks gives other reactions than serial"
echo "rolling drag / mu N with Stick Slip: spin prescribed $bearing_prescribed, free spin $bearing_free"
python3 -c "import sys; sys.exit(not (abs($bearing_free) < 0.05 and $bearing_prescribed < -0.9))" ||
  fail "a freely spinning disc drags (or the prescribed spin's slip over the contact arc is gone)"
echo "sliding drag / mu N at 20 and 10 m/s: Velocity $velocity_20, $velocity_10; Stick Slip $stickslip_20, $stickslip_10"
python3 -c "import sys; sys.exit(not (abs($stickslip_10 / $stickslip_20 - 1) < 0.02 and min($stickslip_10, $stickslip_20) > 0.9))" ||
  fail "Stick Slip friction depends on the sliding speed or does not reach mu N"
if command -v ncdump > /dev/null; then
  ncdump -v name_glo_var slide/rolling.e | grep -q '"Disc_Normal_Force"' || fail "no Disc_Normal_Force global variable"
fi
# 5. Stick Slip's slip is a history field, so a checkpoint keeps it: the sliding run stopped at
#    0.7 ms and resumed writes the uninterrupted run's force history bit for bit. A Free Spin run
#    (its rate is not in checkpoints yet) refuses to resume, naming the parameter.
for d in restart_ref restart_run restart_free; do
  mkdir -p $d
  src=rate_stickslip_20/rolling.yaml; [ $d = restart_free ] && src=bearing_free/rolling.yaml
  sed 's/^  Solver:$/  Restart:\n    Directory: "checkpoints"\n    Interval Steps: 200\n  Solver:/' $src > $d/rolling.yaml
  grep -q "Interval Steps: 200" $d/rolling.yaml || fail "could not write the $d deck"
done
(cd restart_ref && "$kerf" rolling.yaml --quiet) || fail "restart reference run"
for d in restart_run restart_free; do
  sed -i 's/Final Time: 1.5e-3/Final Time: 0.0007/' $d/rolling.yaml
  (cd $d && "$kerf" rolling.yaml --quiet) || fail "$d first part"
  sed -i 's/Final Time: 0.0007/Final Time: 1.5e-3/' $d/rolling.yaml
done
(cd restart_run && "$kerf" rolling.yaml --quiet 2> resume.log) || fail "resumed run"
grep -q "resuming from" restart_run/resume.log || fail "the second part did not resume from a checkpoint"
cmp -s restart_ref/rolling_Disc.csv restart_run/rolling_Disc.csv || fail "the resumed Stick Slip run differs from the uninterrupted one"
(cd restart_free && "$kerf" rolling.yaml --quiet 2> resume.log) && fail "a Free Spin run resumed"
grep -q "Free Spin" restart_free/resume.log || fail "the refused Free Spin restart does not name the parameter"
echo "restart: Stick Slip resumed bit for bit; Free Spin refused"
echo "rigid tools: ok"
