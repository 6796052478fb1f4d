#!/usr/bin/env bash
# What `check` and `gate` say they were made from (docs/REPORTS.md, "Provenance"), read back and
# checked against the files themselves: report.json's provenance, each junit.xml property,
# index.html's table and every EXR's string header attributes (read with OpenEXR's API) agree;
# the hashes are those of the files (sha256sum, and the shader folder's rule recomputed here);
# the command line is the one run; the GL strings are the driver's; Embree's version is the
# installed library's (its header's RTC_VERSION_STRING); the date is now, in UTC. The EXRs follow
# viewers' conventions: mask.Y and normalAngle.Y with their meaning in the header, Rec.709
# chromaticities.
# usage: provenance_test.sh TRUELIGHT SOURCE_DIR EXR_ATTRIBUTES   (exit 77: no OpenGL context)
set -u
truelight=$1
source_dir=$2
exr_attributes=$3
fail() { echo "FAIL: $*"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || fail "cannot enter $work"
spots=$source_dir/scenes/focused/spot_falloff.json
cp -r "$source_dir/raster_gl/shaders" mine
mkdir mine/notes && echo "a file beside the shaders is hashed too" >mine/notes/readme.txt
cp "$source_dir/tests/suite/thresholds.json" limits.json

"$truelight" check "$spots" --camera above --size 64x36 --no-diagnosis --shaders mine \
  --thresholds limits.json --out "check out" >log 2>&1
rc=$?
if [ $rc -eq 3 ]; then echo "SKIP: no OpenGL context here: $(cat log)"; exit 77; fi
[ $rc -eq 0 ] || fail "check exited $rc: $(cat log)"
cat >suite.json <<JSON
{"format": "truelight-suite/1", "description": "two scenes", "size": "64x36",
 "thresholds": "$work/limits.json",
 "views": [{"scene": "$spots", "cameras": ["above"]},
           {"scene": "$source_dir/scenes/focused/cel_bands.json"}]}
JSON
"$truelight" gate --suite suite.json --shaders mine --no-diagnosis --out gate >log 2>&1 ||
  fail "gate exited $?: $(cat log)"
# compare: two renders made by `render`, no render of its own; it names the two files.
for r in gl rt; do
  "$truelight" render "$spots" --renderer $r --camera above --size 64x36 --out renders >log 2>&1 ||
    fail "render --renderer $r exited $?: $(cat log)"
done
raster_exr=$(ls renders/*-gl.exr) && reference_exr=$(ls renders/*-rt.exr) ||
  fail "render wrote $(ls renders)"
"$truelight" compare "$raster_exr" "$reference_exr" --thresholds limits.json --out compared \
  >log 2>&1
rc=$?
[ $rc -le 1 ] || fail "compare exited $rc: $(cat log)"
for exr in "check out"/*.exr gate/*.exr compared/*.exr "$raster_exr" "$reference_exr"; do
  "$exr_attributes" "$exr" >"$exr.attributes.json" || fail "$exr: not readable by OpenEXR"
done
xmllint --xpath '//properties/property' "check out/junit.xml" >check.properties 2>/dev/null ||
  fail "check out/junit.xml has no properties"
xmllint --xpath '//properties/property' gate/junit.xml >gate.properties 2>/dev/null ||
  fail "gate/junit.xml has no properties"

python3 - "$work" "$source_dir" "$("$truelight" --version)" "$truelight" <<'PY' || exit 1
import datetime, glob, hashlib, html, json, os, re, socket, sys
work, source, version, truelight = sys.argv[1:5]

def sha256(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()

def folder_sha256(folder):  # docs/REPORTS.md: sorted relative paths, NUL, size, NUL, bytes
    files = []
    for root, _, names in os.walk(folder):
        for n in names:
            p = os.path.join(root, n)
            if os.path.isfile(p) and not os.path.islink(p):
                files.append((os.path.relpath(p, folder).encode(), p))
    h = hashlib.sha256()
    for rel, p in sorted(files):
        data = open(p, "rb").read()
        h.update(rel + b"\0" + str(len(data)).encode() + b"\0" + data)
    return h.hexdigest()

header = open("/usr/include/embree3/rtcore_config.h").read()
embree = re.search(r'RTC_VERSION_STRING "([^"]+)"', header).group(1)
expected_run = {
    "truelight.version": version.split()[-1],
    "shaders.folder": os.path.join(work, "mine"),
    "shaders.sha256": folder_sha256(os.path.join(work, "mine")),
    "thresholds.file": os.path.join(work, "limits.json"),
    "thresholds.sha256": sha256(os.path.join(work, "limits.json")),
    "embree.version": embree,
    "host": socket.gethostname(),
}
assert version.split()[-1] in version, version

def check_run(name, run, command):
    for key, want in expected_run.items():
        assert run.get(key) == want, f"{name}: {key} = {run.get(key)!r}, expected {want!r}"
    assert run["command"] == command, f"{name}: command {run['command']!r}, expected {command!r}"
    commit = run["truelight.commit"]
    assert re.fullmatch(r"[0-9A-Za-z._+-]+", commit), f"{name}: commit {commit!r}"
    date = datetime.datetime.strptime(run["date"], "%Y-%m-%dT%H:%M:%SZ")
    age = datetime.datetime.utcnow() - date
    assert datetime.timedelta(0) <= age < datetime.timedelta(minutes=10), f"{name}: date {date}"
    for key in ("gl.vendor", "gl.renderer", "gl.version"):
        assert run.get(key, "?") not in ("", "?"), f"{name}: no {key}"
    assert re.match(r"\d+\.\d+", run["gl.version"]), run["gl.version"]
    for key in ("stableMaxError", "unstableTolerance", "unstableMaxFraction"):
        assert run[f"thresholds.{key}"] == str(json.load(open(os.path.join(work, "limits.json")))[key]) \
            or float(run[f"thresholds.{key}"]) == json.load(open(os.path.join(work, "limits.json")))[key], key

def check_views(name, report):
    for v in report["views"]:
        p = v["provenance"]
        scene = p["scene.file"]
        assert os.path.isabs(scene) and p["scene.sha256"] == sha256(scene), f"{name}: {v['name']}: {p}"
        assert re.fullmatch(r"[0-9a-f]{64}", p["scene.contentSha256"]), p
        assert p["gl.renderer"] == report["provenance"]["gl.renderer"], p
        # The EXR holds the run's and the view's provenance, value for value.
        exr = json.load(open(os.path.join(os.path.dirname(name), v["files"]["exr"]) + ".attributes.json"))
        for key, value in list(report["provenance"].items()) + list(p.items()):
            assert exr.get(key) == value, f"{v['files']['exr']}: {key} = {exr.get(key)!r}, expected {value!r}"
        # Viewer conventions (docs/REPORTS.md, "EXR layers"): single channels as .Y, their
        # meaning in the header, Rec.709 primaries with a D65 white.
        channels = exr["exr:channels"]
        for c in ("mask.Y", "normalAngle.Y", "raster.R", "R", "G", "B", "error.Y"):
            assert c in channels, f"{v['files']['exr']}: no {c} in {channels}"
        assert not [c for c in channels if c.endswith((".bits", ".deg"))], channels
        assert "512 specular power" in exr["layer.mask.Y"], exr["layer.mask.Y"]
        assert "degrees" in exr["layer.normalAngle.Y"], exr["layer.normalAngle.Y"]
        rec709 = [0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290]
        assert all(abs(a - b) < 1e-6 for a, b in zip(exr["exr:chromaticities"], rec709)), exr["exr:chromaticities"]

def check_files(folder, properties_file, command):
    report = json.load(open(os.path.join(work, folder, "report.json")))
    run = report["provenance"]
    check_run(folder, run, command)
    check_views(os.path.join(work, folder, "report.json"), report)
    props = dict(re.findall(r'<property name="([^"]*)" value="([^"]*)"/>', open(properties_file).read()))
    props = {html.unescape(k): html.unescape(v) for k, v in props.items()}
    for key, value in run.items():
        assert props.get(key) == value, f"{folder}/junit.xml: property {key} = {props.get(key)!r}"
    page = open(os.path.join(work, folder, "index.html")).read()
    table = page[page.index('id="provenance"'):page.index("</details>")]
    for key, value in run.items():
        row = f"<tr><th>{html.escape(key, quote=False)}</th><td><code>{html.escape(value)}</code></td></tr>"
        assert row.replace("&#x27;", "&#39;") in table.replace("&#x27;", "&#39;"), \
            f"{folder}/index.html: no row for {key}: {row}"
    return report

check_command = (f"{truelight} check {source}/scenes/focused/spot_falloff.json --camera above "
                 f"--size 64x36 --no-diagnosis --shaders mine --thresholds limits.json --out 'check out'")
check_files("check out", os.path.join(work, "check.properties"), check_command)
gate = check_files("gate", os.path.join(work, "gate.properties"),
                   f"{truelight} gate --suite suite.json --shaders mine --no-diagnosis --out gate")
assert gate["provenance"]["suite.sha256"] == sha256(os.path.join(work, "suite.json"))
scenes = {v["provenance"]["scene.file"] for v in gate["views"]}
assert len(scenes) == 2, f"gate: the views name {scenes}"
# compare names what it compared, and what made each file where the file says so (the raster's
# GL strings); it renders nothing, so it names no shaders, Embree or scene.
compared = json.load(open(os.path.join(work, "compared", "report.json")))
run = compared["provenance"]
for key in ("thresholds.file", "thresholds.sha256", "host", "truelight.version"):
    assert run.get(key) == expected_run[key], f"compare: {key} = {run.get(key)!r}"
assert run["command"].startswith(f"{truelight} compare "), run["command"]
assert not [k for k in run if k.startswith(("shaders.", "embree.", "gl.", "scene."))], run
(view,) = compared["views"]
p = view["provenance"]
raster_file = glob.glob(os.path.join(work, "renders", "*-gl.exr"))[0]
reference_file = glob.glob(os.path.join(work, "renders", "*-rt.exr"))[0]
for role, path in (("raster", raster_file), ("reference", reference_file)):
    assert p[f"{role}.file"] == path, f"compare: {role}.file = {p.get(role + '.file')!r}"
    assert p[f"{role}.sha256"] == sha256(path), f"compare: {role}.sha256"
made = json.load(open(raster_file + ".attributes.json"))
assert made.get("gl.renderer"), f"render's EXR carries no gl.renderer: {made}"
assert p["raster.gl.renderer"] == made["gl.renderer"], p
# The reference's own EXR follows the viewers' conventions too: its mask is mask.Y, its meaning in
# the header; a layer's meaning is not provenance, so compare does not copy it.
rt = json.load(open(reference_file + ".attributes.json"))
assert "mask.Y" in rt["exr:channels"], rt["exr:channels"]
assert not [c for c in rt["exr:channels"] if c.endswith((".bits", ".deg"))], rt["exr:channels"]
assert "512 specular power" in rt["layer.mask.Y"], rt.get("layer.mask.Y")
assert not [k for k in p if k.startswith(("raster.layer.", "reference.layer."))], p
exr = json.load(open(os.path.join(work, "compared", view["files"]["exr"]) + ".attributes.json"))
for key, value in list(run.items()) + list(p.items()):
    assert exr.get(key) == value, f"compare EXR: {key} = {exr.get(key)!r}, expected {value!r}"
page = open(os.path.join(work, "compared", "index.html")).read()
assert html.escape(sha256(reference_file)) in page, "compare: index.html does not name the reference's hash"

print(f"provenance: {len(gate['provenance'])} run keys agree in report.json, junit.xml, "
      f"index.html and {len(glob.glob(os.path.join(work, '*', '*.exr')))} EXRs; "
      f"commit {gate['provenance']['truelight.commit']}, {gate['provenance']['gl.renderer']}")
PY
echo PASS
