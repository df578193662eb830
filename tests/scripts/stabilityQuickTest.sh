#!/bin/bash
# One scene of the hard-case suite in CI: tutorials/stability/<scene>/Allrun
# -quick (coarse, a fraction of its time) with every method, in a copy, then
# the suite's table. Passes when every case passes the suite's criteria:
# reached its end time, no particle lost, every PPE solve converged, the fluid
# speed below 2 sqrt(2 (g + a_t) H + v0^2) + the tank's peak speed (a_t its peak
# acceleration).
#   stabilityQuickTest.sh PROJECT_DIR SCENE
project="$1" scene="$2"
. "$project/etc/bashrc" || exit 1
work=$(mktemp -d "${TMPDIR:-/tmp}/stabilityQuickTest.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/stability"
cp -r "$project/tutorials/stability/scripts" "$project/tutorials/stability/$scene" "$work/stability/"
cd "$work/stability" || exit 1
"./$scene/Allclean"  # the copy may carry cases of an earlier run in this tree
OMP_NUM_THREADS=1 "./$scene/Allrun" -quick || echo "Allrun -quick exited $? (the table says which case)"
cases=
for d in "$scene"/*/; do
    [ -f "$d/scene.info" ] && cases="$cases ${d%/}"
done
[ -n "$cases" ] || { echo "FAILED: no case of $scene got to the solver"; exit 1; }
/usr/bin/python3 scripts/stabilityTable.py --out results $cases
status=$?
cat results/stability.md
exit $status
