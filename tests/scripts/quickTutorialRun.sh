# Sourced by the tutorials' -quick smoke tests:
#   . quickTutorialRun.sh PROJECT_DIR TUTORIAL    (e.g. tutorials/benchmark)
# copies the tutorial to a temporary folder (removed at exit), runs its
# Allclean and `Allrun -quick` there and leaves the shell in it; exits 1 if
# the Allrun fails. Defines fail MESSAGE, which counts into $failures.
project="$1"
. "$project/etc/bashrc" || exit 1
name=$(basename "$2")
work=$(mktemp -d "${TMPDIR:-/tmp}/${name}QuickTest.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$project/$2" "$work/"
cd "$work/$name" || exit 1
./Allclean  # the copy may carry the results of an earlier run in this tree
./Allrun -quick || { echo "FAILED: Allrun -quick exited $?"; exit 1; }

failures=0
fail() { echo "FAILED: $*"; failures=$((failures + 1)); }
