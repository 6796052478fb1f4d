#!/usr/bin/env python3
"""Output paths are ours, never the input's (docs/SECURITY.md, "Output file names"): scenes whose
name, variant and camera are absolute paths, hold "..", "/", a NUL, control characters, 300
characters or HTML are rendered (render --renderer rt, and check and gate where GL can render
here) into an --out folder deep inside a scratch folder. Every file lies inside --out, every
printed path exists, nothing appears anywhere else, and report.json, junit.xml and index.html
parse and hold each name escaped (JSON: the name itself; XML: the name with what XML forbids
replaced; HTML: no element made from a name).

usage: hostile_names_test.py TRUELIGHT SOURCE_DIR
"""
import html.parser
import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

HOSTILE = {
    "absolute": "/tmp/truelight-abs",
    "dotdot": "../../escaped",
    "dots": "..",
    "slashes": "a/b/c",
    "nul": "cut\u0000here",
    "control": "bell\u0007esc\u001b[31mred\nline\ttab\rcr",
    "long": "x" * 300,
    "html": '<script>alert("x")</script>&amp;<img src=x onerror=alert(1)>',
    "dash": "-rf",
    "hidden": ".hidden",
    "empty-ish": " ",
    "unicode": "rue \u00e9clair\u00e9e \u202e\u2066 bidi",
    "c1": "c1\u009b31m",
}

failures = []
cases = 0


def check(condition, what):
    global cases
    cases += 1
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def scene_with(base, name, camera, variant):
    scene = json.loads(json.dumps(base))
    scene["name"] = name
    scene["cameras"] = {camera: next(iter(base["cameras"].values()))}
    scene["variants"] = {variant: {}}
    return scene


def run(args, cwd):
    return subprocess.run(args, cwd=cwd, capture_output=True, timeout=600)


def view_options(name):
    """--variant and --camera naming the hostile variant and camera (the first camera is the
    default); a NUL cannot be in a command line: that one is the default camera only."""
    if "\u0000" in name:
        return []
    return [f"--variant={name}", f"--camera={name}"]


def inside(path, folder):
    real, root = os.path.realpath(path), os.path.realpath(folder)
    return real == root or real.startswith(root + os.sep)


def snapshot(folder):
    found = set()
    for dirpath, dirnames, filenames in os.walk(folder):
        for n in dirnames + filenames:
            found.add(os.path.relpath(os.path.join(dirpath, n), folder))
    return found


class NoScript(html.parser.HTMLParser):
    """Collects the tags of the page: a name must never become one."""

    def __init__(self):
        super().__init__()
        self.tags = []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)


def xml_safe(text):
    out = []
    for ch in text:
        code = ord(ch)
        ok = ch in "\t\n\r" or (0x20 <= code <= 0xD7FF) or (0xE000 <= code <= 0xFFFD) or code > 0xFFFF
        out.append(ch if ok else "\ufffd")
    return "".join(out)


def check_report(folder, names, label):
    report = json.load(open(os.path.join(folder, "report.json"), encoding="utf-8"))
    junit = ElementTree.parse(os.path.join(folder, "junit.xml")).getroot()
    page = open(os.path.join(folder, "index.html"), encoding="utf-8").read()
    parser = NoScript()
    parser.feed(page)
    check("script" not in parser.tags and parser.tags.count("img") == 6 * len(report["views"]),
          f"{label}: index.html has elements made from a name: {sorted(set(parser.tags))}")
    check("\u0000" not in page and "\u001b" not in page, f"{label}: index.html holds a control character")
    cases_xml = junit.findall(".//testcase")
    check(len(cases_xml) == len(report["views"]), f"{label}: junit.xml has {len(cases_xml)} cases")
    for view, case in zip(report["views"], cases_xml):
        check(view["scene"] in names, f"{label}: report.json scene {view['scene']!r} is not one given")
        check(case.get("classname") == xml_safe(view["scene"]),
              f"{label}: junit classname {case.get('classname')!r} for {view['scene']!r}")
        for key in ("exr", "raster", "reference", "heat"):
            f = view["files"][key]
            check("/" not in f and not f.startswith(".") and os.path.isfile(os.path.join(folder, f)),
                  f"{label}: report file {f!r}")
        check(f'id="{view["name"]}"' in page, f"{label}: no section id {view['name']}")


def main(truelight, source):
    base = json.load(open(os.path.join(source, "scenes/focused/cel_bands.json")))
    work = tempfile.mkdtemp(prefix="truelight-hostile-")
    scenes_dir = os.path.join(work, "scenes")
    deep = os.path.join(work, "a", "b", "c")
    os.makedirs(scenes_dir)
    os.makedirs(deep)
    files = []
    for key, name in HOSTILE.items():
        # Each hostile string as the scene's name, and as its camera and variant too.
        path = os.path.join(scenes_dir, key + ".json")
        json.dump(scene_with(base, name, name, name), open(path, "w"), ensure_ascii=False)
        files.append((key, path, name))
    before = snapshot(work)
    abs_before = set(os.listdir("/tmp"))

    out = os.path.join(deep, "render")
    printed = []
    for key, path, name in files:
        r = run([truelight, "render", path, "--renderer", "rt", *view_options(name),
                 "--size", "32x18", "--out", out], cwd=deep)
        check(r.returncode == 0, f"render {key}: exit {r.returncode}: {r.stderr.decode(errors='replace')}")
        for line in r.stdout.decode().splitlines():
            printed.append(line)
            check(os.path.isfile(line) and inside(line, out), f"render {key}: printed {line!r}")
    check(len(printed) == len(files), f"render printed {len(printed)} paths for {len(files)} scenes")
    made = os.listdir(out)
    check(len(made) == 2 * len(files), f"render wrote {len(made)} files for {len(files)} scenes")
    check(all(not m.startswith(".") and "/" not in m for m in made), f"render names: {made}")

    gl = run([truelight, "render", files[0][1], "--renderer", "gl", "--size", "8x8",
              *view_options(files[0][2]), "--out", os.path.join(work, "probe")], cwd=deep)
    if gl.returncode == 3:
        print("skipped check and gate: no EGL context here:", gl.stderr.decode(errors="replace").strip())
    else:
        check(gl.returncode == 0, f"gl probe: exit {gl.returncode} {gl.stderr.decode(errors='replace')}")
        for key, path, name in files:
            folder = os.path.join(deep, "check-" + key)
            r = run([truelight, "check", path, *view_options(name), "--size", "32x18",
                     "--no-diagnosis", "--out", folder], cwd=deep)
            check(r.returncode in (0, 1), f"check {key}: exit {r.returncode}: {r.stderr.decode(errors='replace')}")
            for line in r.stdout.decode().splitlines():
                if line.startswith("report: "):
                    check(os.path.isfile(line[8:]) and inside(line[8:], folder),
                          f"check {key}: printed {line!r}")
            check_report(folder, [name], f"check {key}")
        suite = {"format": "truelight-suite/1", "size": "32x18",
                 "thresholds": os.path.join(source, "tests/suite/thresholds.json"),
                 "views": [{"scene": p, "variants": [n], "cameras": [n]} for _, p, n in files]}
        suite_file = os.path.join(scenes_dir, "suite.json")
        json.dump(suite, open(suite_file, "w"))
        folder = os.path.join(deep, "gate")
        r = run([truelight, "gate", "--suite", suite_file, "--no-diagnosis", "--out", folder], cwd=deep)
        check(r.returncode in (0, 1), f"gate: exit {r.returncode}: {r.stderr.decode(errors='replace')}")
        check(len(os.listdir(folder)) == 4 * len(files) + 3,
              f"gate wrote {len(os.listdir(folder))} files for {len(files)} views (collisions?)")
        check_report(folder, [n for _, _, n in files], "gate")
        last = r.stdout.decode().splitlines()[-1]
        check(os.path.isfile(last.split("report: ")[-1]), f"gate: printed {last!r}")
        check(not any(c in r.stdout.decode() for c in "\u0000\u0007\u001b"),
              "gate printed a control character")

    after = snapshot(work)
    outside = sorted(p for p in after - before
                     if not p.startswith(os.path.join("a", "b", "c")) and not p.startswith("probe")
                     and p != os.path.join("scenes", "suite.json"))
    check(not outside, f"written outside --out: {outside}")
    check(not any(n.startswith("truelight-abs") for n in set(os.listdir("/tmp")) - abs_before),
          "written into /tmp by an absolute name")
    print(f"hostile names: {cases} checks over {len(files)} hostile names, {len(failures)} failed")
    if not failures:
        subprocess.run(["rm", "-rf", work])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
