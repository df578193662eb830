#!/bin/bash
# The accuracy-cost map's CI smoke test: tutorials/accuracyCost/Allrun -quick
# in a copy runs every case, method and knob, and its CSV holds one finished
# row per run with a finite error and cost. The time-step knob must act on
# every case: maxCo 0.1 (maxDeltaT scaled with it) takes about twice the
# steps of the base's 0.2, also in the still tank, where the Courant number
# alone would not bind. Nothing about accuracy is asserted at these spacings.
#   accuracyCostQuickTest.sh PROJECT_DIR
. "${0%/*}/quickTutorialRun.sh" "$1" tutorials/accuracyCost
csv=results/accuracyCost.csv
[ -f "$csv" ] || { echo "FAILED: no $csv"; exit 1; }
# 3 cases x (4 methods at one l0 + 3 tolerances + 3 maxCo).
rows=$(($(wc -l <"$csv") - 1))
[ "$rows" -eq 30 ] || fail "$rows rows in $csv, expected 30"
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    { if (!($c["status"] == "finished" && $c["particles"] > 0 && $c["steps"] > 0 && $c["wallTime_s"] > 0 &&
            $c["error_percent"] != "nan" && $c["error_percent"] >= 0)) { print "FAILED: incomplete row: " $0; bad = 1 } }
    END { exit bad }' "$csv" || failures=$((failures + 1))
for k in freeDecay hydrostatic damBreakPressure; do
    awk -F, -v k="$k" 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
        $1 == k && $c["method"] == "MPS-MST-MFS" && $c["tolerance"] == 1e-08 && $c["maxCo"] == 0.2 { base = $c["steps"] }
        $1 == k && $c["maxCo"] == 0.1 { fine = $c["steps"] }
        $1 == k && $c["pareto"] == 1 { front++ }
        END {
            if (!(base > 0 && fine > 1.8 * base)) { print "FAILED: " k ": maxCo 0.1 took " fine " steps, the base " base; bad = 1 }
            if (front < 1) { print "FAILED: " k ": no run on the Pareto front"; bad = 1 }
            exit bad }' "$csv" || failures=$((failures + 1))
done
grep -q "^| 10 % |" results/accuracyCost.md || fail "no accuracy-threshold table in results/accuracyCost.md"
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
    for f in accuracyCost_freeDecay accuracyCost_hydrostatic accuracyCost_damBreakPressure accuracyCostOrder; do
        [ -f "results/$f.png" ] || fail "no results/$f.png"
    done
fi
cat "$csv"
[ "$failures" -eq 0 ] && echo "accuracy-cost quick: all checks passed"
exit $((failures > 0))
