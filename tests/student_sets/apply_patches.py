#!/usr/bin/env python3
"""Makes a shader set from a base set and unified diffs (tests/student_sets/README.md).

    apply_patches.py BASE_DIR OUT_DIR [PATCH ...]

Copies every file of BASE_DIR into OUT_DIR (created, emptied first), then applies each PATCH in
order. A patch is a unified diff (`diff -u`, `git diff`) whose paths name files of the set
(`a/phong.fs.glsl`, `b/phong.fs.glsl`, or the bare name). Every hunk must apply exactly: its
context and removed lines must be found as they are, at the line the hunk says or, where an
earlier edit moved it, the nearest place; nothing is fuzzed. A hunk that does not apply stops
with its patch, file and line, exit status 2, and OUT_DIR left without the set.
"""
import os
import re
import shutil
import sys

HUNK = re.compile(r"^@@ -(\d+)(?:,(\d+))? \+(\d+)(?:,(\d+))? @@")


class PatchError(Exception):
    pass


def strip_path(path):
    path = path.split("\t")[0].strip()
    if path.startswith(("a/", "b/")):
        path = path[2:]
    if path.startswith("/") or ".." in path.split("/"):
        raise PatchError(f"path {path!r} leaves the shader set")
    return path


def parse(patch_file):
    """[(file, [(old_start, [(' '|'-'|'+', text)])])], in the patch's order."""
    with open(patch_file, encoding="utf-8") as f:
        lines = f.read().split("\n")
    files, i = [], 0
    while i < len(lines):
        if lines[i].startswith("--- ") and i + 1 < len(lines) and lines[i + 1].startswith("+++ "):
            target = strip_path(lines[i + 1][4:])
            hunks = []
            files.append((target, hunks))
            i += 2
            continue
        m = HUNK.match(lines[i])
        if m:
            if not files:
                raise PatchError(f"{patch_file}:{i + 1}: a hunk before any file header")
            old_len = int(m.group(2) or 1)
            new_len = int(m.group(4) or 1)
            body, i = [], i + 1
            while old_len > 0 or new_len > 0:
                if i >= len(lines):
                    raise PatchError(f"{patch_file}: the hunk at line {m.group(0)} ends early")
                line = lines[i]
                if line.startswith("\\"):  # "\ No newline at end of file"
                    i += 1
                    continue
                kind, text = (line[:1] or " "), line[1:]
                if kind not in " -+":
                    raise PatchError(f"{patch_file}:{i + 1}: not a hunk line: {line!r}")
                old_len -= kind in " -"
                new_len -= kind in " +"
                body.append((kind, text))
                i += 1
            files[-1][1].append((int(m.group(1)), body, m.group(0)))
            continue
        i += 1
    if not files:
        raise PatchError(f"{patch_file}: no file in the patch")
    return files


def apply_hunk(text_lines, start, body, where):
    old = [t for k, t in body if k in " -"]
    new = [t for k, t in body if k in " +"]
    want = max(start - 1, 0)
    # The stated line first, then outwards.
    for offset in range(0, len(text_lines) + 1):
        for at in (want - offset, want + offset) if offset else (want,):
            if 0 <= at <= len(text_lines) - len(old) and text_lines[at:at + len(old)] == old:
                return text_lines[:at] + new + text_lines[at + len(old):]
    raise PatchError(f"{where}: the hunk's lines are not in the file")


def apply(out_dir, patch_file):
    for target, hunks in parse(patch_file):
        path = os.path.join(out_dir, target)
        if not os.path.isfile(path):
            raise PatchError(f"{patch_file}: {target} is not a file of the set")
        with open(path, encoding="utf-8") as f:
            content = f.read()
        ends_with_newline = content.endswith("\n")
        text_lines = content.split("\n")
        if ends_with_newline:
            text_lines.pop()
        for start, body, header in hunks:
            text_lines = apply_hunk(text_lines, start, body, f"{patch_file}: {target} {header}")
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(text_lines) + ("\n" if ends_with_newline else ""))


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    base, out, patches = argv[1], argv[2], argv[3:]
    if not os.path.isdir(base):
        print(f"apply_patches: {base}: not a folder", file=sys.stderr)
        return 2
    shutil.rmtree(out, ignore_errors=True)
    shutil.copytree(base, out)
    try:
        for patch in patches:
            apply(out, patch)
    except (PatchError, OSError, UnicodeDecodeError) as e:
        shutil.rmtree(out, ignore_errors=True)
        print(f"apply_patches: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
