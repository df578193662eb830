#!/bin/bash
# A hard-case run split in two (a session's end): fallingBlock -quick with the
# traditional method is stopped by SIGTERM part-way, then carried on with
# Allrun -continue. Passes when
#   - the continued case reaches its end and the suite's table says so, with
#     the steps of both parts added up;
#   - its final particles equal those of the same case run in one go, bit for
#     bit (binary times carry the step and Δt: docs/robustness-run.md).
#   stabilityContinueTest.sh PROJECT_DIR
project="$1"
. "$project/etc/bashrc" || exit 1
work=$(mktemp -d "${TMPDIR:-/tmp}/stabilityContinueTest.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
# PCG diagonal, as the tutorials, said here so a change of the suite's solver
# does not silently end the test: with BoomerAMG a reused multigrid hierarchy
# is rebuilt at another step after a restart, and the restart agrees with the
# run in one go to the solver's tolerance, not bit for bit (docs/stability.md).
solverChoice="-solution solvers.p.preconditioner=diagonal"
fail() { echo "FAILED: $*"; exit 1; }

for run in whole split; do
    mkdir -p "$work/$run/stability"
    cp -r "$project/tutorials/stability/scripts" "$project/tutorials/stability/fallingBlock" "$work/$run/stability/"
    (cd "$work/$run/stability" && ./fallingBlock/Allclean >/dev/null)
done

(cd "$work/whole/stability" && ./fallingBlock/Allrun -quick -methods traditional $solverChoice) || fail "the run in one go"

case="$work/split/stability/fallingBlock/traditional"
(cd "$work/split/stability" && exec ./fallingBlock/Allrun -quick -methods traditional $solverChoice) &
driver=$!
# Stop the solver once it is past t = 0.2 s of 0.6 s.
solver=
for _ in $(seq 600); do
    if grep -q '^Time = 0\.[2-5]' "$case/log.mpsSloshingFoam" 2>/dev/null; then
        for pid in $(pgrep -x mpsSloshingFoam); do
            [ "$(readlink "/proc/$pid/cwd")" = "$case" ] && solver=$pid
        done
        break
    fi
    sleep 0.05
done
[ -n "$solver" ] || fail "the solver was not caught running"
kill -TERM "$solver"
wait "$driver"
grep -q '^Signal 15 (SIGTERM) received: wrote time' "$case/log.mpsSloshingFoam" || fail "no signal stop in the log"

cd "$work/split/stability" || exit 1
/usr/bin/python3 scripts/stabilityTable.py --out stopped fallingBlock/traditional >/dev/null
grep -q 'interrupted by SIGTERM' stopped/stability.md || fail "the table does not call the stopped case interrupted"

./fallingBlock/Allrun -quick -methods traditional $solverChoice -continue || fail "Allrun -continue"
[ "$(grep -c 'mpsFoam: Moving Particle' "$case/log.mpsSloshingFoam")" = 2 ] || fail "the log does not hold two parts"
/usr/bin/python3 scripts/stabilityTable.py --out results fallingBlock/traditional || fail "the continued case does not pass"
cat results/stability.md

steps() { awk '/^Steps / { n += $2 } END { print n }' "$1"; }
whole=$(steps "$work/whole/stability/fallingBlock/traditional/log.mpsSloshingFoam")
split=$(steps "$case/log.mpsSloshingFoam")
echo "steps: one go $whole, two parts $split"
[ "$whole" = "$split" ] || fail "the two parts took $split steps, the run in one go $whole"
grep -q "| reached end | $split |" results/stability.md || fail "the table does not add the parts' steps"
for f in positions U p; do
    cmp -s "$work/whole/stability/fallingBlock/traditional/0.6/$f" "$case/0.6/$f" ||
        fail "0.6/$f differs from the run in one go"
done
echo "the continued run ends on the same particles as the run in one go"
