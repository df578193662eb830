#!/bin/bash
# tutorials/stability/scripts/restartEnsemble on the DSME tank at l0 = 0.02:
# a case run to t = 0.1 s is restarted from 0.1 to 0.12 s by two members.
# Passes when
#   - each member reaches 0.12 s and has its line, and the summary its mean;
#   - the members took different step sequences: the one writing every
#     5 ms wrote 0.105 ... 0.12, the other only 0.12;
#   - -schemes and -solution reach every member's dictionaries;
#   - the source case is not changed (it is only read);
#   - a missing start time and an end before it are refused with exit 1.
#   restartEnsembleTest.sh PROJECT_DIR
project="$1"
. "$project/etc/bashrc" || exit 1
work=$(mktemp -d "${TMPDIR:-/tmp}/restartEnsembleTest.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
export OMP_NUM_THREADS=1
ensemble="$project/tutorials/stability/scripts/restartEnsemble"

src="$work/source"
mkdir -p "$src"
cp -r "$project/tutorials/sloshing/dsmeTank2D/system" "$project/tutorials/sloshing/dsmeTank2D/constant" "$src/"
mpsDictionary -case "$src" system/mpsBlockParticlesDict -set "l0=0.02" >/dev/null || fail "mpsDictionary l0"
mpsDictionary -case "$src" system/controlDict -set "endTime=0.1,writeControl=adjustableRunTime,writeInterval=0.1" >/dev/null ||
    fail "mpsDictionary controlDict"
mpsBlockParticles -case "$src" >/dev/null 2>&1 || fail "mpsBlockParticles"
(cd "$src" && mpsSloshingFoam >log.mpsSloshingFoam 2>&1) || { tail "$src/log.mpsSloshingFoam"; fail "the source run"; }
[ -d "$src/0.1" ] || fail "the source run wrote no time 0.1"
before=$(cd "$src" && find . -type f -exec md5sum {} + | sort)

cd "$work" || exit 1
out=$("$ensemble" "$src" 0.1 0.12 -name test -members "1 0.005" -schemes "correctedCoeffs.minEigenvalue=0.5" \
    -solution "MPS.collision.distance=0.85" 2>&1)
st=$?
[ "$st" -eq 0 ] || { echo "$out"; fail "restartEnsemble exited with $st"; }
echo "$out"
[ "$(grep -c 'reached 0.1200 s' <<<"$out")" -eq 2 ] || fail "not two members reaching 0.12 s"
grep -q '^test: 2 members, mean' <<<"$out" || fail "no summary line"
[ "$(cat restartEnsemble/test/summary.txt | wc -l)" -eq 3 ] || fail "summary.txt does not hold the two members and the mean"
wrote() { (cd "restartEnsemble/test/$1" && ls -d 0.1?* | tr '\n' ' '); }
[ "$(wrote 0.005)" = "0.105 0.11 0.115 0.12 " ] || fail "the 5 ms member wrote '$(wrote 0.005)'"
[ "$(wrote 1)" = "0.12 " ] || fail "the member without writes wrote '$(wrote 1)'"
for m in 1 0.005; do
    [ "$(mpsDictionary -case "restartEnsemble/test/$m" system/mpsSchemes -entry correctedCoeffs.minEigenvalue -value)" = 0.5 ] ||
        fail "member $m: -schemes did not set correctedCoeffs.minEigenvalue"
    [ "$(mpsDictionary -case "restartEnsemble/test/$m" system/mpsSolution -entry MPS.collision.distance -value)" = 0.85 ] ||
        fail "member $m: -solution did not set MPS.collision.distance"
done
[ "$(cd "$src" && find . -type f -exec md5sum {} + | sort)" = "$before" ] || fail "the source case was changed"

"$ensemble" "$src" 0.05 0.12 >/dev/null 2>&1 && fail "a missing start time was accepted"
"$ensemble" "$src" 0.1 0.09 >/dev/null 2>&1 && fail "an end before the start was accepted"
echo "restartEnsembleTest: passed"
