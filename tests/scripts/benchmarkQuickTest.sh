#!/bin/bash
# The benchmark's CI smoke test: tutorials/benchmark/Allrun -quick in a copy
# runs every case and solver, and its CSV holds one complete row per run
# (particles, steps, a time per step, stage times, PPE iterations, memory).
# Nothing about speed is asserted: the figures are printed.
#   benchmarkQuickTest.sh PROJECT_DIR
. "${0%/*}/quickTutorialRun.sh" "$1" tutorials/benchmark
csv=results/benchmark.csv
[ -f "$csv" ] || { echo "FAILED: no $csv"; exit 1; }
# Runs expected: dsme008 x 3 solvers, dsme004 x 2, threads x 1, scaling 2 sizes x 2 solvers.
rows=$(($(wc -l <"$csv") - 1))
[ "$rows" -eq 10 ] || fail "$rows rows in $csv, expected 10"
for want in "dsme008,diagonal" "dsme008,BoomerAMG" "dsme008,CHOLMOD" "dsme004,diagonal" "dsme004,BoomerAMG" \
            "scaling,diagonal" "scaling,BoomerAMG"; do
    grep -q "^$want," "$csv" || fail "no $want row"
done
grep -q "^dsme004,BoomerAMG,1," "$csv" || fail "no one-thread row"
# Each row: particles > 0, steps > 0, ms/step > 0, PPE iterations >= 1, memory > 0.
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    { if (!($c["particles"] > 0 && $c["steps"] > 0 && $c["ms_per_step"] > 0 && $c["ms_PPE_solve"] > 0 &&
            $c["ppe_iterations"] >= 1 && $c["bytes_per_particle"] > 0)) { print "FAILED: incomplete row: " $0; bad = 1 } }
    END { exit bad }' "$csv" || failures=$((failures + 1))
grep -q "^dsme008,BoomerAMG,.*" "$csv" && awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    $1 == "dsme008" && $2 == "BoomerAMG" && $c["amg_setups"] < 1 { print "FAILED: no AMG setup counted"; exit 1 }' "$csv" ||
    failures=$((failures + 1))
[ -f results/benchmark.md ] || fail "no results/benchmark.md"
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
    [ -f results/scaling.png ] || fail "no results/scaling.png"
fi
cat results/benchmark.md
[ "$failures" -eq 0 ] && echo "benchmark quick: all checks passed"
exit $((failures > 0))
