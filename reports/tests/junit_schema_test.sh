#!/usr/bin/env bash
# Every junit.xml the commands write is valid against reports/junit/junit.xsd (xmllint), and
# says what happened: `check` of a passing view (no failure, the heat map attached), of a
# failing one (a mutant shader set: a <failure> with the diagnosis), of one whose render is
# stopped (an endless shader: an <error>, counted in errors), and `gate` of the project's suite.
# Each attachment names a file that exists from the working directory the command ran in.
# A file without `errors` must be refused, so that the validation itself is seen to work.
# usage: junit_schema_test.sh TRUELIGHT SOURCE_DIR    (exit 77: no OpenGL context here)
set -u
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_setup.sh" "$@"
size=160x90
lod=$source_dir/scenes/focused/glass_stack.json
spots=$source_dir/scenes/focused/spot_falloff.json
mkdir endless
cp "$source_dir"/raster_gl/shaders/*.glsl endless/
cp "$source_dir"/raster_gl/tests/endless/phong.fs.glsl endless/

xpath() { xmllint --xpath "$2" "$1" 2>/dev/null; }

# Valid, with the counts expected, and every attachment an existing file (relative to here).
check_junit() {
  local file=$1 tests=$2 failures=$3 errors=$4
  xmllint --noout --schema "$schema" "$file" >"$work/xmllint.log" 2>&1 ||
    fail "$file is not valid against junit.xsd: $(cat "$work/xmllint.log")"
  for pair in "tests=$tests" "failures=$failures" "errors=$errors"; do
    local name=${pair%%=*} want=${pair#*=}
    local got
    got=$(xpath "$file" "string(/testsuites/testsuite/@$name)")
    [ "$want" = any ] || [ "$got" = "$want" ] || fail "$file: $name=$got, expected $want"
  done
  [ "$(xpath "$file" 'count(//testcase)')" = "$(xpath "$file" 'string(//testsuite/@tests)')" ] ||
    fail "$file: not one testcase per test"
  while IFS= read -r heat; do
    [ -f "$heat" ] || fail "$file: the attachment $heat is not a file from $work"
  done < <(grep -o '\[\[ATTACHMENT|[^]]*\]\]' "$file" | sed 's/^\[\[ATTACHMENT|//; s/\]\]$//')
}

"$truelight" check "$lod" --camera front --size $size --no-diagnosis --out pass >log 2>&1
rc=$?
if [ $rc -eq 3 ]; then echo "SKIP: no OpenGL context here: $(cat log)"; exit 77; fi
[ $rc -eq 0 ] || fail "check of the project's shaders exited $rc: $(cat log)"
check_junit pass/junit.xml 1 0 0
[ "$(grep -c '\[\[ATTACHMENT|pass/glass_stack-default-front-heat.png\]\]' pass/junit.xml)" = 1 ] ||
  fail "pass: no heat map attachment: $(cat pass/junit.xml)"
echo "check, passing view: valid, heat map attached"

"$truelight" check "$spots" --camera above --size $size --shaders "$source_dir/tests/mutants/no-attenuation" \
  --out "$work/fail" >log 2>&1
rc=$?
[ $rc -eq 1 ] || fail "check of the no-attenuation mutant exited $rc, expected 1: $(cat log)"
check_junit fail/junit.xml 1 1 0
[ "$(xpath fail/junit.xml 'string(//failure/@type)')" = lighting-mismatch ] ||
  fail "fail: no lighting-mismatch failure"
xpath fail/junit.xml 'string(//failure)' | grep -q attenuat ||
  fail "fail: the failure does not carry the diagnosis: $(xpath fail/junit.xml 'string(//failure)')"
echo "check, no-attenuation mutant: valid, failure says: $(xpath fail/junit.xml 'string(//failure)' | head -c 100)"

"$truelight" check "$spots" --camera above --size $size --shaders endless --render-timeout 2 \
  --no-diagnosis --out error >log 2>&1
rc=$?
[ $rc -eq 1 ] || fail "check of the endless shader exited $rc, expected 1: $(cat log)"
check_junit error/junit.xml 1 0 1
[ "$(xpath error/junit.xml 'string(//error/@type)')" = render-failed ] || fail "error: no render-failed error"
xpath error/junit.xml 'string(//error/@message)' | grep -q "did not finish in 2 s" ||
  fail "error: the message does not say why: $(xpath error/junit.xml 'string(//error/@message)')"
echo "check, endless shader: valid, error: $(xpath error/junit.xml 'string(//error/@message)')"

"$truelight" gate --size $size --no-diagnosis --out gate >log 2>&1
rc=$?
[ $rc -eq 0 ] || fail "gate of the project's shaders exited $rc: $(cat log)"
check_junit gate/junit.xml any 0 0
echo "gate: valid, $(xpath gate/junit.xml 'string(//testsuite/@tests)') test cases"

# The validator refuses what the schema forbids: the same file without `errors`.
sed 's/ errors="[0-9]*"//' fail/junit.xml >no-errors.xml
cmp -s fail/junit.xml no-errors.xml && fail "the mutation did not apply"
if xmllint --noout --schema "$schema" no-errors.xml >"$work/xmllint.log" 2>&1; then
  fail "a junit.xml without errors= was accepted"
fi
echo "refused without errors=: $(grep -m1 errors "$work/xmllint.log")"
echo PASS
