#!/usr/bin/env python3
"""Every GL entry point truelight's GL code calls is OpenGL 3.3 core, or KHR_debug's (an optional
extension there, used only behind hasKhrDebug() in gl_error.cpp and egl_context.cpp).

The entry points are read from the programs themselves: libepoxy resolves each GL function
through a symbol epoxy_glNAME, undefined in every object that calls it (nm). The version of each
is read from the Khronos header glcorearb.h (core profile only: what a core context may call),
section by section (GL_VERSION_1_0 ... GL_VERSION_4_6, then the extensions).

usage: gl33_entry_points_test.py GLCOREARB_H RASTER_GL_ARCHIVE PROGRAM...
"""
import re
import subprocess
import sys

GUARDED_KHR_DEBUG_OBJECTS = {"gl_error.cpp.o", "egl_context.cpp.o"}
# KHR_debug's commands (its specification, "New Procedures and Functions"): on desktop GL they
# have the core 4.3 names, so glcorearb.h declares them under GL_VERSION_4_3 only.
KHR_DEBUG = {"glDebugMessageControl", "glDebugMessageInsert", "glDebugMessageCallback",
             "glGetDebugMessageLog", "glGetPointerv", "glPushDebugGroup", "glPopDebugGroup",
             "glObjectLabel", "glGetObjectLabel", "glObjectPtrLabel", "glGetObjectPtrLabel"}


def sections(header):
    """{function: {the GL_VERSION_x_y and extension sections that declare it}}"""
    section, found = None, {}
    for line in open(header):
        m = re.match(r"#define (GL_[A-Za-z0-9_]+) 1$", line)
        if m:
            section = m.group(1)
        m = re.match(r"GLAPI .*APIENTRY (gl[A-Za-z0-9_]+) ", line)
        if m and section:
            found.setdefault(m.group(1), set()).add(section)
    return found


def allowed_core(section):
    m = re.match(r"GL_VERSION_(\d)_(\d)$", section)
    return m is not None and (int(m.group(1)), int(m.group(2))) <= (3, 3)


def entry_points(path):
    """[(object, function)]: objects are archive members, or the program itself."""
    out = subprocess.run(["nm", "-A", "-u", "-D" if not path.endswith(".a") else "-u", path],
                         capture_output=True, text=True, check=True).stdout
    calls = []
    for line in out.splitlines():
        m = re.match(r"(.*?): *U (epoxy_gl[A-Z][A-Za-z0-9_]*)$", line.strip())
        if m:
            calls.append((m.group(1).split(":")[-1], m.group(2)[len("epoxy_"):]))
    return calls


def main():
    header, archive, programs = sys.argv[1], sys.argv[2], sys.argv[3:]
    declared = sections(header)
    problems, checked = [], set()
    for path in [archive] + programs:
        for obj, fn in entry_points(path):
            checked.add(fn)
            where = declared.get(fn, set())
            if not where:
                problems.append(f"{path}: {obj}: {fn} is not in the core profile at all")
            elif any(allowed_core(s) for s in where):
                continue
            elif fn in KHR_DEBUG:
                if path == archive and obj not in GUARDED_KHR_DEBUG_OBJECTS:
                    problems.append(f"{path}: {obj}: {fn} (KHR_debug) outside the guarded files")
            else:
                problems.append(f"{path}: {obj}: {fn} needs {min(where)}")
    if len(checked) < 40:
        problems.append(f"only {len(checked)} GL entry points found: is nm reading the programs?")
    for p in problems:
        print("FAIL:", p)
    if problems:
        return 1
    print(f"{len(checked)} GL entry points, all OpenGL 3.3 core (or guarded KHR_debug)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
