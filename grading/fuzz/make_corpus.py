#!/usr/bin/env python3
"""Writes the archive reader's seed corpus (corpus/*.zip): archives made the way students make
them (a folder zipped by Windows' Explorer, by macOS's Finder with __MACOSX/ and .DS_Store, by
Info-ZIP's `zip -r` with a build folder beside the sources), and the hostile kinds the reader
must refuse. Run from anywhere: python3 grading/fuzz/make_corpus.py. Deterministic (fixed
timestamps), so the committed files change only when this script does."""
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
OUT = os.path.join(HERE, "corpus")
SHADERS = ["phong.vs.glsl", "phong.fs.glsl", "edge.vs.glsl", "edge.fs.glsl", "sky.vs.glsl",
           "sky.fs.glsl"]
DATE = (2025, 10, 14, 23, 58, 0)


def shader(name):
    with open(os.path.join(ROOT, "raster_gl", "shaders", name), "rb") as f:
        return f.read()


def write(name, entries, compression=zipfile.ZIP_DEFLATED):
    """entries: (arcname, bytes or None for a folder, unix mode or None)."""
    with zipfile.ZipFile(os.path.join(OUT, name), "w", compression) as z:
        for arcname, data, mode in entries:
            info = zipfile.ZipInfo(arcname, DATE)
            info.compress_type = compression
            if mode is not None:
                info.external_attr = mode << 16
                info.create_system = 3
            else:  # MS-DOS attributes, as Windows writes them: 0x10 a folder, 0x20 a file
                info.create_system = 0
                info.external_attr = 0x10 if data is None else 0x20
            z.writestr(info, b"" if data is None else data)


def sources(prefix):
    out = [(prefix + "/", None, None), (prefix + "/shaders/", None, None)]
    for f in ["main.cpp", "models.cpp", "car.cpp", "car.hpp", "textures.cpp"]:
        out.append((f"{prefix}/{f}", f"// {f}\nint f() {{ return 0; }}\n".encode(), None))
    out += [(f"{prefix}/shaders/{s}", shader(s), None) for s in SHADERS]
    return out


def main():
    os.makedirs(OUT, exist_ok=True)
    for f in os.listdir(OUT):
        os.remove(os.path.join(OUT, f))
    # Windows Explorer: "Send to > Compressed folder", folders as entries, no Unix modes.
    write("windows_explorer.zip", sources("INF2705_remise_TP2"))
    # macOS Finder: AppleDouble files under __MACOSX/ and a .DS_Store.
    mac = sources("INF2705_remise_TP2")
    mac.append(("INF2705_remise_TP2/.DS_Store", b"\x00\x00\x00\x01Bud1" + b"\x00" * 64, 0o100644))
    mac.append(("__MACOSX/", None, None))
    mac += [(f"__MACOSX/INF2705_remise_TP2/shaders/._{s}", b"\x00\x05\x16\x07" + b"\x00" * 40,
             0o100644) for s in SHADERS]
    write("macos_finder.zip", mac)
    # Stored, nested deeper, with CMake's copy in build/.
    nested = sources("remise/TP2")
    nested += [(f"remise/TP2/build/shaders/{s}", shader(s), 0o100644) for s in SHADERS]
    write("stored_nested_build_copy.zip", nested, zipfile.ZIP_STORED)
    # Hostile: names leaving the folder, a link, a missing file.
    write("dotdot.zip", sources("TP2") + [("../../evil.glsl", b"x", None)])
    write("absolute.zip", [("/tmp/evil.glsl", b"x", None)] + sources("TP2"))
    write("symlink.zip", sources("TP2")[:-1] + [("TP2/shaders/sky.fs.glsl", b"/etc/passwd",
                                                 0o120777)])
    write("missing_sky.zip", sources("TP2")[:-2])
    write("empty.zip", [])
    # Info-ZIP's zip, as on Linux: `zip -r -X` (no extra fields, so the bytes are stable).
    if shutil.which("zip"):
        with tempfile.TemporaryDirectory() as tmp:
            for arcname, data, _ in sources("INF2705_remise_TP2"):
                path = os.path.join(tmp, arcname)
                if data is None:
                    os.makedirs(path, exist_ok=True)
                    continue
                with open(path, "wb") as f:
                    f.write(data)
                os.utime(path, (1760486280, 1760486280))
            for d in ["INF2705_remise_TP2/shaders", "INF2705_remise_TP2"]:
                os.utime(os.path.join(tmp, d), (1760486280, 1760486280))
            target = os.path.join(OUT, "infozip_linux.zip")
            subprocess.run(["zip", "-q", "-r", "-X", "-D", target, "INF2705_remise_TP2"],
                           cwd=tmp, check=True, env={**os.environ, "TZ": "UTC"})
    else:
        print("make_corpus: no `zip` tool, infozip_linux.zip not written", file=sys.stderr)
    print("\n".join(sorted(os.listdir(OUT))))


if __name__ == "__main__":
    main()
