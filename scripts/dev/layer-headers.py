#!/usr/bin/env python3
"""Public headers by layer: include/llum/<layer>/ (docs/architecture.md, "Headers").

Moves every public header still at a flat place (include/llum/X.h) into its layer's folder,
moves the headers that became public from src/<layer>/ (gl's context, program, render
target, RAII objects, culling, shader sources; glsl's lexer), and rewrites every include of
them across the tree to the new paths. Re-runnable: on a tree already moved it changes
nothing; on a tree where someone added files with the old paths it fixes those files.

    python3 scripts/dev/layer-headers.py            # move and rewrite
    python3 scripts/dev/layer-headers.py --check    # change nothing; exit 1 if something would
    python3 scripts/dev/layer-headers.py --resolve  # after a merge: settle include conflicts

After merging a branch that still has the flat paths, --resolve settles each conflict hunk
made of #include lines alone by taking the side that spells the old paths (the side with the
other branch's changes; this side only renamed), then moves and rewrites as above; it names
the files it settled (git add them) and those with conflicts left for a person.

A flat header the table does not know takes the layer of its src/<layer>/X.cpp; one with no
such source stops the script with its name (add it to LAYER_OF below).
"""

import argparse
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# include/llum/X.h -> include/llum/<layer>/X.h
LAYER_OF = {
    # core: no OpenGL, no files
    "Assert": "core", "BitmapFont": "core", "Camera": "core", "Composite": "core",
    "Error": "core", "HeapTuning": "core", "Image": "core", "ImageCompare": "core",
    "Lighting": "core", "Material": "core", "Mesh": "core", "Messages": "core",
    "Names": "core", "Normals": "core", "Orientation": "core", "Primitives": "core",
    "RenderOptions": "core", "Scene": "core", "SurfaceFacts": "core", "Version": "core",
    "VertexCache": "core",
    # io: files and child processes
    "Apng": "io", "AtomicFile": "io", "MaterialNames": "io", "MeshExport": "io",
    "ModelImport": "io", "ObjExport": "io", "Png": "io", "Subprocess": "io",
    # scene: the scene file
    "SceneLoader": "scene", "SceneWriter": "scene", "ViewChoice": "scene",
    # soft: the CPU reference
    "Explain": "soft", "SoftRenderer": "soft",
    # gl
    "GlRenderer": "gl", "GlViewLayer": "gl",
    # check
    "Check": "check", "StudentProgram": "check", "StudentServer": "check", "Trace": "check",
}

# src/<layer>/X.h that became public: (layer, X) -> the layer whose folder it joins.
MADE_PUBLIC = {
    ("gl", "Context"): "gl",
    ("gl", "GlApi"): "gl",
    ("gl", "GlObjects"): "gl",
    ("gl", "Program"): "gl",
    ("gl", "RenderTarget"): "gl",
    ("gl", "ExactCulling"): "gl",
    ("gl", "ShaderSources"): "gl",
    ("glsl", "Lexer"): "glsl",
}

LAYERS = ["core", "io", "scene", "soft", "gl", "glsl", "check", "lab", "lecture"]
# Where includes are rewritten (C++), and where mentions of the old paths in prose are.
CODE_DIRS = ["include", "src", "apps", "tests", "fuzz", "bench", "web/src"]
TEXT_DIRS = ["docs", "cmake", "src", "apps", "tests", "fuzz", "bench", "web", "shaders"]
TEXT_FILES = ["CMakeLists.txt", "README.md"]
CODE_EXT = (".cpp", ".h", ".hpp", ".inl")
TEXT_EXT = (".md", ".txt", ".cmake", ".glsl", ".vert", ".frag", ".geom")
SKIP_DIRS = {"node_modules", "data", ".git"}

INCLUDE = re.compile(r'^(\s*#\s*include\s*)([<"])([^">]+)([">])', re.M)


def git(*args):
    return subprocess.run(["git", "-C", ROOT, *args], check=True, capture_output=True,
                          text=True).stdout


def walk(dirs, exts):
    for d in dirs:
        top = os.path.join(ROOT, d)
        for here, subdirs, files in os.walk(top):
            subdirs[:] = sorted(s for s in subdirs if s not in SKIP_DIRS)
            for f in sorted(files):
                if f.endswith(exts):
                    yield os.path.join(here, f)


def flat_headers():
    inc = os.path.join(ROOT, "include", "llum")
    return sorted(f[:-2] for f in os.listdir(inc)
                  if f.endswith(".h") and os.path.isfile(os.path.join(inc, f)))


def layer_of(name):
    if name in LAYER_OF:
        return LAYER_OF[name]
    found = [layer for layer in LAYERS if os.path.isfile(os.path.join(ROOT, "src", layer,
                                                                      name + ".cpp"))]
    if len(found) == 1:
        return found[0]
    sys.exit(f"layer-headers: include/llum/{name}.h: no layer known (no single src/<layer>/"
             f"{name}.cpp); add it to LAYER_OF in scripts/dev/layer-headers.py")


def moves():
    """(old path, new path) of every header still to move."""
    out = []
    for name in flat_headers():
        out.append((f"include/llum/{name}.h", f"include/llum/{layer_of(name)}/{name}.h"))
    for (layer, name), to in MADE_PUBLIC.items():
        old = f"src/{layer}/{name}.h"
        if os.path.isfile(os.path.join(ROOT, old)):
            out.append((old, f"include/llum/{to}/{name}.h"))
    return out


def flat_names():
    """Every flat name ever moved (the table, plus any header found flat now)."""
    names = dict(LAYER_OF)
    for name in flat_headers():
        names[name] = layer_of(name)
    return names


def rewrite_include(path, spelled, flat):
    """The new spelling of one #include's path in the file at path, or None."""
    m = re.fullmatch(r"llum/([A-Za-z0-9_]+)\.h", spelled)
    if m and m.group(1) in flat:
        return f"llum/{flat[m.group(1)]}/{m.group(1)}.h"
    here = os.path.dirname(path)
    m = re.fullmatch(r"(?:([a-z]+)/)?([A-Za-z0-9_]+)\.h", spelled)
    if not m:
        return None
    layer, name = m.group(1), m.group(2)
    public = os.path.relpath(here, ROOT).split(os.sep)[0] == "include"
    if layer is None and not public and os.path.isfile(os.path.join(here, spelled)):
        return None  # a header of the file's own folder
    for (old_layer, made), to in MADE_PUBLIC.items():
        if made == name and layer in (None, old_layer):
            return f"llum/{to}/{name}.h"
    # "soft/Pipeline.h" inside src/soft: the layer's own private header, spelled plainly
    rel = os.path.relpath(here, ROOT).split(os.sep)
    if layer is not None and rel[:2] == ["src", layer] and len(rel) == 2 and \
            os.path.isfile(os.path.join(here, name + ".h")):
        return f"{name}.h"
    return None


def rewrite_code(path, flat):
    text = open(path, encoding="utf-8").read()

    def one(m):
        new = rewrite_include(path, m.group(3), flat)
        return m.group(0) if new is None else f"{m.group(1)}{m.group(2)}{new}{m.group(4)}"

    return INCLUDE.sub(one, text)


def clang_format(text, path):
    """The text as clang-format leaves it (.clang-format; the includes' order follows the new
    paths), so that a second run finds nothing to do."""
    if not shutil.which("clang-format"):
        sys.exit("layer-headers: clang-format is needed (apt-get install clang-format)")
    return subprocess.run(["clang-format", f"--assume-filename={path}"], input=text,
                          check=True, capture_output=True, text=True, cwd=ROOT).stdout


def rewrite_generated(text):
    """The includes cmake/*.cmake writes into generated sources (EmbedShaders.cmake)."""
    def one(m):
        for (old_layer, name), to in MADE_PUBLIC.items():
            if m.group(1) in (f"{name}.h", f"{old_layer}/{name}.h"):
                return f'#include \\"llum/{to}/{name}.h\\"'
        return m.group(0)

    return re.sub(r'#include \\"([A-Za-z0-9_/]+\.h)\\"', one, text)


def rewrite_prose(text, flat):
    """Mentions of the old paths in comments and docs: llum/X.h, src/gl/Context.h."""
    names = "|".join(sorted(flat, key=len, reverse=True))
    text = re.sub(r"(?<![A-Za-z0-9_])llum/(" + names + r")\.h\b",
                  lambda m: f"llum/{flat[m.group(1)]}/{m.group(1)}.h", text)
    for (old_layer, name), to in MADE_PUBLIC.items():
        text = re.sub(r"(?<![A-Za-z0-9_/])src/" + old_layer + "/" + name + r"\.h\b",
                      f"include/llum/{to}/{name}.h", text)
    return text


HUNK = re.compile(r"^<<<<<<< [^\n]*\n(.*?)(?:^\|\|\|\|\|\|\| [^\n]*\n.*?)?^=======\n(.*?)"
                  r"^>>>>>>> [^\n]*\n", re.M | re.S)


def resolve(flat):
    """Settles the include-only conflict hunks of the files git says are unmerged."""
    unmerged = git("diff", "--name-only", "--diff-filter=U").split()
    for rel in unmerged:
        path = os.path.join(ROOT, rel)
        if not rel.endswith(CODE_EXT) or not os.path.isfile(path):
            print(f"conflict left: {rel}")
            continue
        text = open(path, encoding="utf-8").read()

        def old_spelling(side):
            return any(rewrite_include(path, m.group(3), flat) is not None
                       for m in INCLUDE.finditer(side))

        def one(m):
            ours, theirs = m.group(1), m.group(2)
            lines = (ours + theirs).splitlines()
            if not all(l.strip() == "" or INCLUDE.match(l) for l in lines):
                return m.group(0)
            old = [side for side in (ours, theirs) if old_spelling(side)]
            return old[0] if len(old) == 1 else m.group(0)

        after = HUNK.sub(one, text)
        if after != text:
            open(path, "w", encoding="utf-8").write(after)
        left = HUNK.search(after) is not None
        print(f"conflict left: {rel}" if left else f"settled (git add it): {rel}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="change nothing; exit 1 if needed")
    ap.add_argument("--resolve", action="store_true",
                    help="first settle a merge's include-only conflicts")
    args = ap.parse_args()
    if args.resolve:
        resolve(flat_names())

    flat = flat_names()
    todo = moves()
    changed = []
    for old, new in todo:
        if os.path.exists(os.path.join(ROOT, new)):
            sys.exit(f"layer-headers: both {old} and {new} exist: merge them by hand, then rerun")
        changed.append(f"move {old} -> {new}")
        if not args.check:
            os.makedirs(os.path.dirname(os.path.join(ROOT, new)), exist_ok=True)
            git("mv", old, new)

    seen = set()
    for path in walk(CODE_DIRS, CODE_EXT):
        seen.add(path)
        before = open(path, encoding="utf-8").read()
        after = rewrite_prose(rewrite_code(path, flat), flat)
        if after != before:
            after = clang_format(after, path)
            changed.append(f"rewrite {os.path.relpath(path, ROOT)}")
            if not args.check:
                open(path, "w", encoding="utf-8").write(after)
    prose = list(walk(TEXT_DIRS, TEXT_EXT)) + [os.path.join(ROOT, f) for f in TEXT_FILES]
    for path in prose:
        if path in seen or not os.path.isfile(path):
            continue
        before = open(path, encoding="utf-8").read()
        after = rewrite_prose(before, flat)
        if path.endswith(".cmake"):
            after = rewrite_generated(after)
        if after != before:
            changed.append(f"rewrite {os.path.relpath(path, ROOT)}")
            if not args.check:
                open(path, "w", encoding="utf-8").write(after)

    for line in changed:
        print(line)
    if args.check and changed:
        print(f"layer-headers: {len(changed)} change(s) pending: run scripts/dev/layer-headers.py",
              file=sys.stderr)
        return 1
    if not changed:
        print("layer-headers: nothing to do")
    return 0


if __name__ == "__main__":
    sys.exit(main())
