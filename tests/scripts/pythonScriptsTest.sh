#!/bin/bash
# The Python scripts of the repository: every one with a main is executable
# in git and starts with a shebang (so "scripts/responsePeriod.py CASE" works
# as the README writes it), the modules are not; run directly under a first
# python3 on PATH that lacks numpy, a script restarts itself with Debian's;
# on too little data they end with a clear message and exit 1, no traceback.
#   pythonScriptsTest.sh PROJECT_DIR
project="$1"
cd "$project" || exit 1

failures=0
fail() { echo "FAILED: $*"; failures=$((failures + 1)); }

# --- shebang and executable bit of each script, none on modules
while read -r mode file; do
    if grep -q '^if __name__ == "__main__":' "$file"; then
        case "$file" in tests/*) continue ;; esac  # run by the tests with their interpreter
        [ "$(head -c 2 "$file")" = "#!" ] || fail "$file: no shebang"
        [ "$mode" = 100755 ] || fail "$file: not executable in git (git update-index --chmod=+x $file)"
    else
        [ "$mode" = 100644 ] || fail "$file: a module, executable in git"
    fi
done < <(git ls-files -s '*.py' | awk '{print $1, $4}')
echo "checked $(git ls-files '*.py' | wc -l) Python files"

work=$(mktemp -d "${TMPDIR:-/tmp}/pythonScriptsTest.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
scripts="$project/tutorials/sloshing/dsmeTank2D/scripts"

# --- a first python3 on PATH without numpy (Debian's, its packages hidden)
if [ -x /usr/bin/python3 ] && /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
    mkdir -p "$work/bin"
    cp -L /usr/bin/python3 "$work/bin/python3.bare"
    printf '#!/bin/sh\nexec "%s" -S "$@"\n' "$work/bin/python3.bare" >"$work/bin/python3"
    chmod +x "$work/bin/python3"
    PATH="$work/bin:$PATH" python3 -c 'import numpy' 2>/dev/null && fail "the bare python3 has numpy"
    bare="$work/bin:"
else
    echo "no /usr/bin/python3 with numpy: the restart under Debian's python3 is not checked"
    bare=
fi

# A case with the gauges of a 0.3 s run (interfaceHeight's columns: time, then one per gauge).
mkdir -p "$work/short/postProcessing/wallGauges/0"
{
    echo "# Time h0 h1"
    awk 'BEGIN { for (i = 0; i <= 300; i++) { t = i / 1000; printf "%g %g %g\n", t, 0.35 + 0.01 * sin(5.8215 * t), 0.35 - 0.01 * sin(5.8215 * t) } }'
} >"$work/short/postProcessing/wallGauges/0/height.dat"

run() # EXPECTED_STATUS EXPECTED_TEXT COMMAND...
{
    local want="$1" text="$2" out st
    shift 2
    out=$(PATH="$bare$PATH" "$@" 2>&1)
    st=$?
    if [ "$st" -ne "$want" ]; then
        fail "$* exited with $st, not $want:"$'\n'"$out"
    elif [[ "$out" != *"$text"* ]]; then
        fail "$*: no '$text' in:"$'\n'"$out"
    elif [[ "$out" == *Traceback* ]]; then
        fail "$*: a traceback:"$'\n'"$out"
    else
        echo "ok: $* ($st): $(head -n 1 <<<"$out" | cut -c 1-150)"
    fi
}

cd "$work" || exit 1
run 1 "case $work/short has only 0.3 s of data" "$scripts/responsePeriod.py" "$work/short"
run 1 "the response period needs at least 2 periods" "$scripts/responsePeriod.py" "$work/short"
run 1 "has only 0.3 s of data" "$scripts/responsePeriod.py" "$work/short" 0
run 1 "no $work/missing/postProcessing/wallGauges" "$scripts/responsePeriod.py" "$work/missing"
run 1 "usage: responsePeriod.py CASE" "$scripts/responsePeriod.py"
run 0 "no probe data" "$scripts/oscillationStudy.py" "$work/short"
run 1 "usage: plotFront.py OUTPUT.png CASE" "$project/tutorials/damBreak/koshizukaOka2D/plotFront.py"

# A long enough record: the periods come out.
mkdir -p "$work/long/postProcessing/wallGauges/0"
awk 'BEGIN { print "# Time h0"; for (i = 0; i <= 8000; i++) { t = i / 1000; printf "%g %g\n", t, 0.35 + 0.01 * sin(5.8215 * t) } }' \
    >"$work/long/postProcessing/wallGauges/0/height.dat"
run 0 "gauge 0: 4 periods, mean 1.0793 s, forcing 1.0793 s, difference +0.00 %" "$scripts/responsePeriod.py" "$work/long"

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
