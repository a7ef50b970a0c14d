#!/usr/bin/env bash
# Checkpoint/restart scenarios on ring_restart.yaml (two Verlet lists, critical-stretch damage,
# a checkpoint every 40 steps). Each compares a run that was stopped and resumed with one that
# was not, with kerf-diff: exact.comp (bit for bit) when the rank count is the same, the
# round-off tolerances of ranks.comp when it changes.
# usage: run_restart.sh SCENARIO KERF KERF_DIFF MPIEXEC WORKDIR
#   split        Peridigm's pattern: run to a lower Final Time, then run the full deck (resumes)
#   interrupt    SIGINT mid-run (exit 4, "resume with"), then --restart
#   terminate    the same with SIGTERM (what a batch system sends at the end of a job)
#   kill_loop    kill -9 at random moments, rerunning the same command until it finishes
#   ranks        2 ranks to half, resumed on 1 and on 3 ranks; 2 ranks split on 2 ranks
#   corrupt      the newest checkpoint truncated / damaged: the previous one is used
#   refuse       checkpoints of another deck, mesh or format version are refused, naming which
#   minutes      a wall-clock interval writes checkpoints
#   contact      Peridigm's Contact_Perforation (contact + damage) split in two halves; and with
#                Stick Slip friction (a history per contact pair), serial and on 2 ranks
#   implicit     Peridigm's Compression_QS_3x2x2 (QuasiStatic) and CompressionImplicit_2x1x1
#                (Implicit) split in two halves
#   rerun        rerunning a finished deck does nothing; --fresh starts over
set -u
scenario=$1 kerf=$2 kerf_diff=$3 mpiexec=$4 work=$5
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
deck="$here/ring_restart.yaml"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2

fail() { echo "FAIL: $*"; exit 1; }
# run NP DECK [args...]: kerf on NP ranks in the current folder; returns kerf's exit code.
run() {
  local np=$1 d=$2
  shift 2
  if [ "$np" -eq 1 ]; then "$kerf" "$d" --quiet "$@"; else "$mpiexec" -n "$np" "$kerf" "$d" --quiet "$@"; fi
}
same() {  # same A B [COMP]: outputs A and B agree (bit for bit unless a comp file is given)
  "$kerf_diff" -f "${3:-$here/exact.comp}" "$1" "$2" > "diff_$(basename "$1" .e)_$(basename "$2" .e).log" ||
    { cat "diff_$(basename "$1" .e)_$(basename "$2" .e).log"; fail "$1 and $2 differ"; }
}
# A deck in a folder of its own, with the lists' Final Times changed by a sed expression.
make_deck() {  # make_deck FOLDER SED_EXPR
  mkdir -p "$1" && sed "$2" "$deck" > "$1/ring.yaml"
}
reference() {  # reference FOLDER NP [SED_EXPR]: an uninterrupted run
  make_deck "$1" "${3:-}"
  (cd "$1" && run "$2" ring.yaml) || fail "reference run on $2 ranks failed"
}
half='s/Final Time: 6.0e-5/Final Time: 4.5e-5/'
long='s/Final Time: 6.0e-5/Final Time: 2.4e-4/'

case "$scenario" in
  split)
    reference ref 1
    make_deck run "$half" && cd run && run 1 ring.yaml || fail "first half"
    ls checkpoints/checkpoint-000000268.nc > /dev/null || fail "no checkpoint at the end of the shortened list"
    [ "$(ls checkpoints | tr '\n' ' ')" = "checkpoint-000000200.nc checkpoint-000000240.nc checkpoint-000000268.nc " ] ||
      fail "Keep: 3 should leave the checkpoints of steps 200, 240 (interval 40) and 268 (end), found: $(ls checkpoints)"
    sed -i 's/Final Time: 4.5e-5/Final Time: 6.0e-5/' ring.yaml
    run 1 ring.yaml 2> second.log || { cat second.log; fail "second half"; }
    same ../ref/ring.e ring.e
    ;;
  interrupt|terminate)
    signal=INT; [ "$scenario" = terminate ] && signal=TERM
    reference ref 1 "$long"
    make_deck run "$long" && cd run
    "$kerf" ring.yaml --quiet 2> first.log &
    pid=$!
    # Once the run is stepping (its first checkpoint is written), interrupt it.
    for wait in $(seq 400); do
      [ -n "$(ls checkpoints 2> /dev/null)" ] && break
      sleep 0.05
    done
    sleep 0.3
    kill -$signal $pid
    wait $pid
    rc=$?
    cat first.log
    [ $rc -eq 4 ] || fail "expected exit code 4 after SIG$signal, got $rc"
    grep -q "resume with: .*--restart" first.log || fail "no line saying how to resume"
    grep -q "checkpoint checkpoints/checkpoint-" first.log || fail "no checkpoint named"
    run 1 ring.yaml --restart 2> second.log || { cat second.log; fail "resumed run"; }
    same ../ref/ring.e ring.e
    ;;
  kill_loop)
    reference ref 1 "$long"
    make_deck run "$long" && cd run
    sed -i 's/Interval Steps: 40/Interval Steps: 15/' ring.yaml
    kills=0
    for attempt in 1 2 3 4 5; do
      before=$(ls checkpoints 2> /dev/null | tail -1)
      "$kerf" ring.yaml --quiet 2>> runs.log &
      pid=$!
      # Kill at a random moment after this run has written a checkpoint of its own (a loaded
      # machine may take longer to start than any fixed sleep).
      for wait in $(seq 400); do
        [ "$(ls checkpoints 2> /dev/null | tail -1)" != "$before" ] && break
        kill -0 $pid 2> /dev/null || break
        sleep 0.05
      done
      sleep "0.$((RANDOM % 3))$((RANDOM % 10))"
      if kill -KILL $pid 2> /dev/null; then kills=$((kills + 1)); fi
      wait $pid 2> /dev/null
    done
    echo "killed $kills times"
    run 1 ring.yaml 2>> runs.log || { cat runs.log; fail "final resumed run"; }
    grep -q "resuming from" runs.log || fail "no run resumed"
    same ../ref/ring.e ring.e
    ;;
  ranks)
    reference ref1 1
    reference ref2 2
    make_deck two "$half" && (cd two && run 2 ring.yaml) || fail "2-rank first half"
    for np in 1 2 3; do
      mkdir -p "on$np" && cp -r two/checkpoints two/ring.e "on$np/" && cp "$deck" "on$np/ring.yaml"
      (cd "on$np" && run "$np" ring.yaml 2> resume.log) || { cat "on$np/resume.log"; fail "resume on $np ranks"; }
      same ref1/ring.e "on$np/ring.e" "$here/ranks.comp"
    done
    same ref2/ring.e on2/ring.e  # the same rank count: bit for bit
    ;;
  corrupt)
    reference ref 1
    make_deck run "$half" && cd run && run 1 ring.yaml || fail "first half"
    sed -i 's/Final Time: 4.5e-5/Final Time: 6.0e-5/' ring.yaml
    cp -r checkpoints saved
    newest=checkpoints/checkpoint-000000268.nc
    truncate -s $(( $(stat -c %s $newest) / 2 )) $newest
    run 1 ring.yaml 2> truncated.log || { cat truncated.log; fail "resume past a truncated checkpoint"; }
    grep -q "skipping corrupt checkpoint: checkpoints/checkpoint-000000268.nc" truncated.log || { cat truncated.log; fail "truncation not reported"; }
    grep -q "resuming from checkpoints/checkpoint-000000240.nc" truncated.log || fail "did not fall back to the previous checkpoint"
    same ../ref/ring.e ring.e
    # A flipped byte near the end (inside the bond data) fails its checksum.
    rm -rf checkpoints && cp -r saved checkpoints
    size=$(stat -c %s $newest)
    printf '\x5a' | dd of=$newest bs=1 seek=$((size - 100)) conv=notrunc status=none
    run 1 ring.yaml 2> flipped.log || { cat flipped.log; fail "resume past a damaged checkpoint"; }
    grep -q "checksum mismatch" flipped.log || { cat flipped.log; fail "damage not detected"; }
    same ../ref/ring.e ring.e
    # Only damaged checkpoints: the run stops (exit 3) and names them.
    rm -rf checkpoints && mkdir checkpoints && cp saved/checkpoint-000000268.nc checkpoints/ && truncate -s 1000 $newest
    run 1 ring.yaml 2> none.log
    rc=$?
    [ $rc -eq 3 ] || fail "expected exit 3 with only a corrupt checkpoint, got $rc"
    grep -q "no usable checkpoint" none.log || { cat none.log; fail "no clear message"; }
    ;;
  refuse)
    make_deck run "$half" && cd run && run 1 ring.yaml || fail "first half"
    expect_refusal() {  # expect_refusal WHAT PATTERN
      run 1 other.yaml 2> refuse.log
      rc=$?
      cat refuse.log
      [ $rc -eq 2 ] || fail "$1: expected exit 2, got $rc"
      grep -q "$2" refuse.log || fail "$1: the message does not say '$2'"
    }
    sed 's/Bulk Modulus: 160.0e9/Bulk Modulus: 150.0e9/' ring.yaml > other.yaml
    expect_refusal "other material" "written by a different deck: Materials differs"
    sed 's/Number Points Radius: 4/Number Points Radius: 5/' ring.yaml > other.yaml
    expect_refusal "other grid" "Discretization differs"
    sed 's/Safety Factor: 0.8/Safety Factor: 0.7/' ring.yaml > other.yaml
    expect_refusal "other solver list" "solver list 1 differs"
    # A mesh file changed under an unchanged deck: the mesh fingerprint.
    python3 -c "
for k in range(60): print(0.001*(k%5), 0.001*((k//5)%4), 0.001*(k//20), 1, 1e-9)" > points.txt
    cat > text.yaml <<'EOF'
Peridigm:
  Discretization: {Type: "Text File", Input Mesh File: "points.txt"}
  Materials: {Steel: {Material Model: "Elastic", Density: 7800.0, Bulk Modulus: 160.0e9, Shear Modulus: 79.3e9}}
  Blocks: {All: {Block Names: "block_1", Material: "Steel", Horizon: 0.0021}}
  Boundary Conditions: {Push: {Type: "Initial Velocity", Block: "block_1", Coordinate: "x", Value: "10.0*x"}}
  Restart: true
  Solver: {Initial Time: 0.0, Final Time: 1.0e-6, Verlet: {Fixed dt: 1.0e-7}}
  Output: {Output Filename: "text", Output Frequency: 5, Output Variables: {Displacement: true}}
EOF
    run 1 text.yaml || fail "text-file deck"
    ls text.restart/checkpoint-000000010.nc > /dev/null || fail "no checkpoint in the default folder text.restart"
    sed -i '1s/^0.0 /0.0001 /' points.txt
    run 1 text.yaml 2> refuse.log
    rc=$?
    cat refuse.log
    [ $rc -eq 2 ] && grep -q "different mesh" refuse.log || fail "a changed mesh file was not refused (exit $rc)"
    # Another format version (rewritten with netCDF's own tools when they are installed).
    if command -v ncgen > /dev/null && command -v ncdump > /dev/null; then
      f=checkpoints/checkpoint-000000268.nc
      ncdump $f | sed 's/:kerf_checkpoint_format = 1 ;/:kerf_checkpoint_format = 99 ;/' > v99.cdl
      ncgen -k cdf5 -o $f v99.cdl || fail "ncgen"
      cp ring.yaml other.yaml
      expect_refusal "format version" "checkpoint format version 99"
    else
      echo "ncdump/ncgen not installed: the format-version refusal is not checked"
    fi
    # --restart with nothing to resume from.
    mkdir -p empty && cp ring.yaml empty/ && cd empty
    run 1 ring.yaml --restart 2> none.log
    rc=$?
    [ $rc -eq 2 ] && grep -q "no checkpoint in 'checkpoints' to resume from" none.log || { cat none.log; fail "--restart without a checkpoint (exit $rc)"; }
    ;;
  contact)
    # Peridigm's Contact_Perforation_With_Restart pattern on the Contact_Perforation deck.
    src="$here/../peridigm/Contact_Perforation"
    for d in ref run; do
      mkdir -p $d && cp "$src/Contact_Perforation.g" $d/
      sed 's#<ParameterList>#<ParameterList>\n  <Parameter name="Restart" type="bool" value="true"/>#' "$src/Contact_Perforation.xml" > $d/perforation.xml
    done
    (cd ref && run 1 perforation.xml) || fail "reference run"
    cd run
    sed -i 's#name="Final Time" type="double" value="7.0e-2"#name="Final Time" type="double" value="3.5e-2"#' perforation.xml
    run 1 perforation.xml || fail "first half"
    sed -i 's#name="Final Time" type="double" value="3.5e-2"#name="Final Time" type="double" value="7.0e-2"#' perforation.xml
    run 1 perforation.xml 2> second.log || { cat second.log; fail "second half"; }
    grep -q "resuming from perforation.restart/checkpoint-" second.log || { cat second.log; fail "did not resume"; }
    same ../ref/Contact_Perforation.e Contact_Perforation.e
    # A contact model that keeps a history per pair (friction "Stick Slip": each pair's elastic
    # slip): the checkpoint holds the slips by pair, so the split run equals the uninterrupted
    # one bit for bit, on 1 rank and on 2 (each rank takes its own points' slips from the file).
    # The split is at 1.5e-2, while the projectile is in contact (at 3.5e-2 it touches nothing).
    cd .. && stick='<Parameter name="Friction Coefficient" type="double" value="0.3"/><Parameter name="Friction Model" type="string" value="Stick Slip"/>'
    for d in stick_ref stick_ref2 stick_run stick_ranks; do
      mkdir -p $d && cp "$src/Contact_Perforation.g" $d/
      sed "s#\(<Parameter name=\"Spring Constant\" type=\"double\" value=\"1950.0e3\"/>\)#\1$stick#" ref/perforation.xml > $d/perforation.xml
      grep -q "Stick Slip" $d/perforation.xml || fail "the Stick Slip deck was not written"
    done
    (cd stick_ref && run 1 perforation.xml) || fail "Stick Slip: reference run"
    (cd stick_ref2 && run 2 perforation.xml) || fail "Stick Slip: reference run on 2 ranks"
    for d in stick_run stick_ranks; do
      np=1; [ $d = stick_ranks ] && np=2
      (cd $d && sed -i 's#name="Final Time" type="double" value="7.0e-2"#name="Final Time" type="double" value="1.5e-2"#' perforation.xml &&
        run $np perforation.xml) || fail "Stick Slip: first part on $np ranks"
      ncdump -h $d/perforation.restart/$(ls $d/perforation.restart | tail -1) | grep -q "contact_pairs = " ||
        fail "Stick Slip: the checkpoint holds no contact pair history"
      (cd $d && sed -i 's#name="Final Time" type="double" value="1.5e-2"#name="Final Time" type="double" value="7.0e-2"#' perforation.xml &&
        run $np perforation.xml 2> second.log) || { cat $d/second.log; fail "Stick Slip: second part"; }
      grep -q "resuming from perforation.restart/checkpoint-" $d/second.log || { cat $d/second.log; fail "Stick Slip: did not resume"; }
    done
    same stick_ref/Contact_Perforation.e stick_run/Contact_Perforation.e
    same stick_ref2/Contact_Perforation.e stick_ranks/Contact_Perforation.e
    # the slips matter: without friction the run differs
    "$kerf_diff" -f "$here/exact.comp" ref/Contact_Perforation.e stick_ref/Contact_Perforation.e > /dev/null &&
      fail "Stick Slip friction changed nothing in Contact_Perforation"
    ;;
  implicit)
    # QuasiStatic: the first half is 10 of the 20 load steps (the same load-step size).
    for case in Compression_QS_3x2x2 CompressionImplicit_2x1x1; do
      src="$here/../peridigm/$case"
      for d in ref_$case run_$case; do
        mkdir -p $d
        sed 's#<ParameterList>#<ParameterList>\n  <Parameter name="Restart" type="bool" value="true"/>#' "$src/$case.xml" > $d/$case.xml
      done
      (cd ref_$case && run 1 $case.xml) || fail "$case reference run"
      (
        cd run_$case
        cp $case.xml full.xml
        sed -i 's#name="Final Time" type="double" value="0.00005"#name="Final Time" type="double" value="0.000025"#; s#name="Number of Load Steps" type="int" value="20"#name="Number of Load Steps" type="int" value="10"#' $case.xml
        run 1 $case.xml || fail "$case first half"
        cp full.xml $case.xml
        run 1 $case.xml 2> second.log || { cat second.log; fail "$case second half"; }
        grep -q "resuming from" second.log || { cat second.log; fail "$case did not resume"; }
      ) || exit 1
      same ref_$case/$case.e run_$case/$case.e
    done
    ;;
  minutes)
    # A wall-clock interval of 12 ms on a run of about a second: many checkpoints, none missed.
    make_deck run 's/Interval Steps: 40/Interval Minutes: 0.0002/; s/Keep: 3/Keep: 1000/' && cd run
    "$kerf" ring.yaml 2> run.log || { cat run.log; fail "run"; }
    n=$(ls checkpoints | wc -l)
    echo "$n checkpoints"
    [ "$n" -ge 5 ] || fail "expected several checkpoints from a 0.0002-minute interval, found $n"
    grep -q "wrote $n checkpoints in checkpoints" run.log || { cat run.log; fail "summary does not count $n checkpoints"; }
    ;;
  rerun)
    reference ref 1
    cd ref && cp ring.e first.e
    run 1 ring.yaml 2> again.log || { cat again.log; fail "rerun"; }
    same first.e ring.e
    run 1 ring.yaml --fresh || fail "--fresh run"
    same first.e ring.e
    ls checkpoints/checkpoint-000000375.nc > /dev/null || fail "--fresh wrote no checkpoints"
    ;;
  *)
    echo "unknown scenario $scenario"
    exit 2
    ;;
esac
echo "restart scenario $scenario: ok"
