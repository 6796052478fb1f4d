#!/usr/bin/env bash
# `check` and `gate` write their report when a view cannot run (docs/REPORTS.md), through the real
# CLI: a copy of the project's shaders with a semicolon missing in phong.fs.glsl (the commonest
# student error) is exit 2 for check, 1 for gate, with junit.xml valid against junit.xsd (an
# <error type="shader-compile"> per view, the compiler's log in system-out), report.json naming
# the error, the file and the log, and index.html saying what failed and where; a machine without
# EGL is exit 3, reported the same way with type "environment".
# usage: stopped_report_test.sh TRUELIGHT SOURCE_DIR    (exit 77: no OpenGL context here)
set -u
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_setup.sh" "$@"
size=64x36
spots=$source_dir/scenes/focused/spot_falloff.json

"$truelight" check "$spots" --camera above --size $size --no-diagnosis --out probe >log 2>&1
rc=$?
if [ $rc -eq 3 ]; then echo "SKIP: no OpenGL context here: $(cat log)"; exit 77; fi
[ $rc -eq 0 ] || fail "check of the project's shaders exited $rc: $(cat log)"

mkdir broken
cp "$source_dir"/raster_gl/shaders/*.glsl broken/
# The student's mistake: `sunView.direction = mat3(view) * dirLight.direction` without its ';'.
sed -i 's/^\(  sunView\.direction = mat3(view) \* dirLight\.direction\);$/\1/' broken/phong.fs.glsl
cmp -s broken/phong.fs.glsl "$source_dir/raster_gl/shaders/phong.fs.glsl" &&
  fail "the semicolon was not removed (phong.fs.glsl changed?)"

xpath() { xmllint --xpath "$2" "$1" 2>/dev/null; }

# valid FILE TESTS ERRORS: junit.xml valid against the schema, with these counts, no failure.
valid() {
  xmllint --noout --schema "$schema" "$1" >xmllint.log 2>&1 ||
    fail "$1 is not valid against junit.xsd: $(cat xmllint.log)"
  [ "$(xpath "$1" 'string(/testsuites/testsuite/@tests)')" = "$2" ] || fail "$1: tests != $2"
  [ "$(xpath "$1" 'string(/testsuites/testsuite/@errors)')" = "$3" ] || fail "$1: errors != $3"
  [ "$(xpath "$1" 'string(/testsuites/testsuite/@failures)')" = 0 ] || fail "$1: failures != 0"
}

# report_names DIR TYPE FILE: report.json's error (and every view's) has TYPE, FILE, a log where
# it is a compile error; index.html says the same.
report_names() {
  python3 - "$1/report.json" "$2" "$3" <<'PY' || fail "$1/report.json: $(head -c 2000 "$1/report.json")"
import json, sys
report, kind, file = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3]
e = report["error"]
assert report["pass"] is False, "pass is not false"
assert e["type"] == kind, f"error type {e['type']!r}, expected {kind!r}"
assert e["file"].endswith(file), f"error file {e['file']!r}, expected ...{file}"
if kind == "shader-compile":
    assert "phong.fs.glsl:" in e["log"], f"the log does not locate the error: {e['log']!r}"
for v in report["views"]:
    assert v["errorType"] == kind and v["error"], f"view {v['name']}: {v['errorType']!r}"
print(f"report.json: {e['type']}: {e['message'][:80]!r}; log {e['log'][:80]!r}")
PY
  grep -q "could not run ($2)" "$1/index.html" || fail "$1/index.html does not say what failed"
  [ -z "$3" ] || grep -q "<code>[^<]*$3</code>" "$1/index.html" ||
    fail "$1/index.html does not name $3"
}

"$truelight" check "$spots" --camera above --size $size --shaders broken --out check >log 2>&1
rc=$?
[ $rc -eq 2 ] || fail "check of the broken shaders exited $rc, expected 2: $(cat log)"
grep -q "phong.fs.glsl: does not compile" log || fail "check: stderr does not say why: $(cat log)"
valid check/junit.xml 1 1
[ "$(xpath check/junit.xml 'string(//error/@type)')" = shader-compile ] ||
  fail "check: no shader-compile error: $(cat check/junit.xml)"
xpath check/junit.xml 'string(//testcase/system-out)' | grep -q 'phong.fs.glsl:[0-9]*' ||
  fail "check: system-out holds no compiler log: $(cat check/junit.xml)"
report_names check shader-compile broken/phong.fs.glsl
[ -z "$(find check -name '*.tmp*' -o -name '*.exr' -o -name '*.png')" ] ||
  fail "check: files other than the report left: $(ls check)"
echo "check, broken shaders: exit 2, $(xpath check/junit.xml 'string(//error/@message)' | head -c 100)"

# The page as a browser builds it (headless Chromium's DOM, not the bytes): the ERROR section
# holds the message, the file and the compiler's log whole (a log with '<' or '&' must not break
# the markup), and the "Made from" table its rows.
if [ -x /usr/bin/chromium ]; then
  /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$work/chromium" --dump-dom "file://$work/check/index.html" \
    >check/dom.html 2>/dev/null || fail "chromium could not open check/index.html"
  python3 - check/dom.html check/report.json <<'PY' || fail "check/index.html in Chromium"
import html.parser, json, sys
dom, report = open(sys.argv[1]).read(), json.load(open(sys.argv[2]))

class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.stack, self.text, self.rows = [], {}, []
    def handle_starttag(self, tag, attrs):
        self.stack.append((tag, dict(attrs).get("class", ""), dict(attrs).get("id", "")))
    def handle_endtag(self, tag):
        while self.stack and self.stack.pop()[0] != tag:
            pass
    def handle_data(self, data):
        for tag, cls, ident in self.stack:
            self.text[cls] = self.text.get(cls, "") + data if cls else self.text.get(cls, "")
        if any(ident == "provenance" for _, _, ident in self.stack) and self.stack[-1][0] == "th":
            self.rows.append(data)

page = Page()
page.feed(dom)
error = report["error"]
assert "could not run (shader-compile)" in page.text.get("error", ""), page.text.get("error")
assert page.text.get("error-log", "").strip() == error["log"].strip(), \
    f"the log in the DOM differs from report.json's: {page.text.get('error-log', '')[:200]!r}"
assert error["file"] in page.text.get("error-file", ""), page.text.get("error-file")
for key in report["provenance"]:
    assert key in page.rows, f"the Made from table has no row {key}: {page.rows}"
print(f"chromium: ERROR section with {len(error['log'])} bytes of log, {len(page.rows)} rows made from")
PY
else
  echo "note: /usr/bin/chromium absent, the page was not opened in a browser"
fi

cat >suite.json <<JSON
{"format": "truelight-suite/1", "description": "two scenes", "size": "$size",
 "thresholds": "$source_dir/tests/suite/thresholds.json",
 "views": [{"scene": "$spots", "cameras": ["above"]},
           {"scene": "$source_dir/scenes/focused/cel_bands.json"}]}
JSON
"$truelight" gate --suite suite.json --shaders broken --out gate >log 2>&1
rc=$?
[ $rc -eq 1 ] || fail "gate of the broken shaders exited $rc, expected 1: $(cat log)"
views=$(xpath gate/junit.xml 'count(//testcase)')
[ "$views" -ge 2 ] || fail "gate: $views test cases, expected one per view"
valid gate/junit.xml "$views" "$views"
[ "$(xpath gate/junit.xml 'count(//error[@type="shader-compile"])')" = "$views" ] ||
  fail "gate: not every view is a shader-compile error"
report_names gate shader-compile broken/phong.fs.glsl
echo "gate, broken shaders: exit 1, $views views reported as shader-compile errors"

# stopped_set NAME TYPE SED_SCRIPT STDERR_TEXT: a copy of the project's shaders changed in
# phong.fs.glsl by SED_SCRIPT, checked: exit 2, stderr saying STDERR_TEXT, a valid junit.xml with
# one <error type="TYPE">, report.json and index.html naming the file.
stopped_set() {
  local name=$1 type=$2 script=$3 text=$4
  mkdir "$name"
  cp "$source_dir"/raster_gl/shaders/*.glsl "$name"/
  sed -i "$script" "$name/phong.fs.glsl"
  ! cmp -s "$name/phong.fs.glsl" "$source_dir/raster_gl/shaders/phong.fs.glsl" ||
    fail "$name: phong.fs.glsl was not changed (the project's shader changed?)"
  "$truelight" check "$spots" --camera above --size $size --shaders "$name" --out "$name-out" \
    >log 2>&1
  rc=$?
  [ $rc -eq 2 ] || fail "$name: check exited $rc, expected 2: $(cat log)"
  grep -q "$text" log || fail "$name: stderr does not say '$text': $(cat log)"
  valid "$name-out/junit.xml" 1 1
  [ "$(xpath "$name-out/junit.xml" 'string(//error/@type)')" = "$type" ] ||
    fail "$name: no $type error: $(cat "$name-out/junit.xml")"
  report_names "$name-out" "$type" "$name/phong.fs.glsl"
  echo "check, $name: exit 2, $(xpath "$name-out/junit.xml" 'string(//error/@message)' |
    head -c 100)"
}

# A set that compiles but does not link: the fragment shader's block holds a member the vertex
# shader does not write (GLSL 3.30 section 4.3.7: the blocks must match). The linker's log, in
# system-out, names the block.
stopped_set unlinked shader-link 's/^  vec2 texCoords;$/&\n  vec3 tangentView;/' "do not link"
xpath unlinked-out/junit.xml 'string(//testcase/system-out)' | grep -qi 'Attribs' ||
  fail "unlinked: system-out holds no linker log naming the block: $(cat unlinked-out/junit.xml)"
# An #include of a file that is not there: a source error, located at the including line.
stopped_set unresolved shader-source \
  's|^#include "truelight/shading/lighting.glsl"$|#include "truelight/shading/lightning.glsl"|' \
  "lightning.glsl"

__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$truelight" check "$spots" --camera above \
  --size $size --out noegl >log 2>&1
rc=$?
[ $rc -eq 3 ] || fail "check without EGL exited $rc, expected 3: $(cat log)"
valid noegl/junit.xml 1 1
[ "$(xpath noegl/junit.xml 'string(//error/@type)')" = environment ] ||
  fail "no EGL: no environment error: $(cat noegl/junit.xml)"
report_names noegl environment ""
echo "check without EGL: exit 3, $(xpath noegl/junit.xml 'string(//error/@message)' | head -c 100)"
echo PASS
