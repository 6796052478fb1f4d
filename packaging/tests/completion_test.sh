#!/usr/bin/env bash
# The generated bash completion, driven as bash drives it (COMP_WORDS, COMP_CWORD): subcommands,
# a subcommand's options and not another's, the choices of --spot-angle-units, nested
# subcommands, file names for TEXT values and positionals, nothing for numbers.
# Usage: completion_test.sh TRUELIGHT_BASH
set -euo pipefail
source "$1"
failed=0

# complete WORD... : the completions of the last WORD (the one under the cursor).
complete_words() {
  COMP_WORDS=(truelight "$@")
  COMP_CWORD=$#
  COMPREPLY=()
  _truelight
  printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' ' | sed 's/ $//'
}

expect() {
  local want=$1
  shift
  local got
  got=$(complete_words "$@")
  if [ "$got" != "$want" ]; then
    echo "FAIL: truelight $* -> '$got', expected '$want'" >&2
    failed=1
  else
    echo "ok: truelight $* -> '$got'"
  fi
}

expect "check compare gate grade render scene sweep view" ""
expect "gate" "ga"
expect "--shaders --shard" gate --sha
expect "--spot-angle-units --spp" render --sp
expect "" compare --sp
expect "deg rad" check --spot-angle-units ""
expect "rad" view --variant night --spot-angle-units r
expect "export-obj info" scene ""
expect "--variant" scene info --v
expect "--help --out --variant" scene export-obj --
expect "" render --spp ""
expect "--help --version" --

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/shaders-a" "$work/shaders-b"
touch "$work/street.json"
expect "$work/shaders-a $work/shaders-b" gate --shaders "$work/sh"
expect "$work/street.json" check "$work/st"
exit "$failed"
