#!/usr/bin/env bash
# The bad-scene corpus: each tests/scenes/bad/*.yaml names, on its first lines,
#   # expect: LINE: TEXT        the error's line and a fixed text its message contains
#   # stage: evaluate           (optional) the error appears only when evaluating
# Every file must make `mgr validate` (static errors) and `mgr export` exit 2 with
# "FILE:LINE:COL: error: ... TEXT" on stderr, never crash, and leave no output file.
# The scenes run in parallel (MGR_JOBS at a time, default the core count); each prints its
# failures, one line each.
set -u
mgr=${1:?usage: run_bad_corpus.sh PATH/TO/mgr}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL $1: $2"; }

# check NAME FILE LINE TEXT CODE STDERR
check() {
    local name=$1 file=$2 line=$3 text=$4 code=$5 err=$6
    if [ "$code" -ne 2 ]; then fail "$name" "exit $code, expected 2; stderr: $err"; return; fi
    case "$err" in
        *"$file:$line:"*": error: "*) ;;
        *) fail "$name" "expected '$file:$line:COL: error:', got: $err"; return ;;
    esac
    case "$err" in
        *"$text"*) ;;
        *) fail "$name" "expected the message to contain '$text', got: $err" ;;
    esac
}

# one SCENE: its three commands, in a folder of its own for the export.
one() {
    local scene=$1 expect line text stage err code last out leftovers
    expect=$(grep -m1 '^# expect: ' "$scene" | sed 's/^# expect: //')
    line=${expect%%:*}
    text=${expect#*: }
    stage=$(grep -m1 '^# stage: ' "$scene" | sed 's/^# stage: //')
    if [ -z "$expect" ]; then fail "$scene" "no '# expect: LINE: TEXT' line"; return; fi

    err=$("$mgr" validate "$scene" 2>&1 >/dev/null); code=$?
    if [ "$stage" = "evaluate" ]; then
        [ "$code" -eq 0 ] || fail "$scene" "validate should pass (error only at evaluation), exit $code: $err"
    else
        check "$scene (validate)" "$scene" "$line" "$text" "$code" "$err"
    fi

    # Evaluating every node gives the same error.
    err=$("$mgr" info "$scene" --no-cache 2>&1 >/dev/null); code=$?
    check "$scene (info)" "$scene" "$line" "$text" "$code" "$err"

    # Exporting the last node (the corpus puts the faulty node last) fails the same way and
    # writes nothing.
    out=$work/$(basename "$scene" .yaml)
    mkdir -p "$out"
    last=$(sed -n 's/^  \([a-z_][a-z0-9_]*\):.*/\1/p' "$scene" | tail -n1)
    err=$("$mgr" export "$scene" --node "${last:-x}" -o "$out/out.nrrd" --no-cache 2>&1 >/dev/null); code=$?
    check "$scene (export)" "$scene" "$line" "$text" "$code" "$err"
    leftovers=$(ls -A "$out")
    [ -z "$leftovers" ] || fail "$scene" "left files behind: $leftovers"
}
export -f one check fail
export mgr work

cd "$here/../.." >/dev/null || exit 1
count=$(ls tests/scenes/bad/*.yaml | wc -l)
ls tests/scenes/bad/*.yaml | xargs -P "${MGR_JOBS:-$(nproc)}" -I{} bash -c 'one "$1"' _ {} >"$work/failures.txt"
failures=$(grep -c '^FAIL ' "$work/failures.txt")
cat "$work/failures.txt"
echo "bad-scene corpus: $count scenes, $failures failures"
[ "$failures" -eq 0 ]
