# cache_common.sh: sourced by validation_cache.sh and study_cache.sh, the
# tests of the report's keyed caches, with bin, work and name (the test's)
# set: starts in an empty WORK_DIR. The caller then sets file (the cached
# file), key (its key file), reuse (stderr's words when it is reused) and
# remake (stderr's words before "(REASON)" when it is made again), runs
# `rep [VAR=VALUE...] -- ARGS...` and calls reused WHAT or remade WHAT REASON.
rm -rf "$work"
mkdir -p "$work"
cd "$work"
n=0
# rotochute report ARGS --out rN.pdf --work w --data data, with the
# environment's VAR=VALUE; its stderr in err.txt
rep() {
    n=$((n + 1))
    vars=
    while [ "$1" != -- ]; do
        vars="$vars $1"
        shift
    done
    shift
    # shellcheck disable=SC2086 # VAR=VALUE words, split on purpose
    env $vars "$bin" report "$@" --out "r$n.pdf" --work w --data data 2>err.txt >/dev/null ||
        { cat err.txt >&2; fail "report $n failed"; }
}
fail() { echo "$name: $*" >&2; exit 1; }
ident() { stat -c '%i %y' "$file"; }
reused() {
    grep -qF "$reuse" err.txt || { cat err.txt >&2; fail "$1: $file was not reused"; }
    grep -qF "$remake" err.txt && fail "$1: $file was made again"
    [ "$(ident)" = "$before" ] || fail "$1: $file was rewritten"
}
remade() {
    grep -F "$remake ($2" err.txt >/dev/null ||
        { cat err.txt >&2; fail "$1: $file not made again with the reason '$2'"; }
    [ "$(ident)" != "$before" ] || fail "$1: $file is the old file"
    test -s "$key" || fail "$1: no key file after $file was made"
    before=$(ident)
}
# the key itself: a faked engine version, a key of format 0 (FORMAT: its
# first line's name), none at all; each makes the file again (report: the
# caller's command)
key_checks() {
    sed 's/^engine_version .*/engine_version 0/' "$key" >key.tmp && mv key.tmp "$key"
    report
    remade "engine version 0 in the key" "the engine version (RC_ENGINE_VERSION) changed: 0 in its key file,"
    sed "1s/.*/$1 0/" "$key" >key.tmp && mv key.tmp "$key"
    report
    remade "a key of format 0" "its key file is of another format"
    rm "$key"
    report
    remade "no key" "it has no key file"
}
before=none
