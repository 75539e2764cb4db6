#!/usr/bin/env python3
"""The layering of docs/architecture.md, checked on the source tree (ctest: LayersTest).

    python3 scripts/dev/check-layers.py [ROOT]     # exit 1 with one line per breach
    python3 scripts/dev/check-layers.py --selftest # a tree with each breach: all found?

What the build cannot see, this does: the compiler already refuses a header of a layer a
target does not link (each layer's include root holds its own folder alone,
cmake/LlumLibrary.cmake); this checks that the links themselves follow the layers' order and
that nothing opens a way around the roots:

1. a layer's files (include/llum/<layer>/, src/<layer>/) include public headers of the layers
   below it alone (ALLOWED), and only headers that exist in a layer's folder (a flat
   "llum/X.h" is left over: scripts/dev/layer-headers.py moves it);
2. a layer's private header (src/<layer>/X.h) is included by that layer's files, and from
   outside only by tests and fuzzers, through the layer's private tier ("check/X.h");
3. no CMake file adds a source folder (src, src/<layer>) or the whole include/ to an include
   path (only cmake/LlumLibrary.cmake makes the roots), nor compiles a layer's sources outside
   the layer's own CMakeLists;
4. a layer's CMakeLists links only the layers ALLOWED below it; a private tier
   (llum_<layer>_private) is linked from tests/ and fuzz/ alone;
5. tests, fuzzers and benchmarks link the layers they test, never the umbrella llum::llum.
"""

import os
import re
import shutil
import sys
import tempfile

# A layer may include the public headers of these (docs/architecture.md draws them).
ALLOWED = {
    "core": set(),
    "io": {"core"},
    "soft": {"core"},
    "scene": {"core", "io", "soft"},
    "gl": {"core", "io", "soft", "scene"},
    "glsl": {"core"},
    "check": {"core", "io", "soft", "scene", "gl", "glsl", "lab"},
    "lab": {"core", "scene", "soft"},
    "lecture": {"core", "io", "soft", "scene", "gl"},
}
CODE_EXT = (".cpp", ".h", ".hpp", ".inl")
# Folders with code that is not a layer's: front ends, tests, fuzzers, benchmarks.
OUTSIDE = ["apps", "tests", "fuzz", "bench", "web/src"]
TIER_USERS = ("tests", "fuzz")  # who may link a private tier
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)
CMAKE_CALL = re.compile(r"\b(target_include_directories|include_directories|target_link_libraries)"
                        r"\s*\(([^)]*)\)", re.S)


def code_files(root, top):
    for here, dirs, files in os.walk(os.path.join(root, top)):
        dirs[:] = sorted(d for d in dirs if d not in ("data", "node_modules"))
        for f in sorted(files):
            if f.endswith(CODE_EXT):
                yield os.path.join(here, f)


def cmake_files(root):
    for here, dirs, files in os.walk(root):
        rel = os.path.relpath(here, root)
        dirs[:] = sorted(d for d in dirs if not (rel == "." and (d.startswith("build") or
                                                                   d.startswith("."))) and
                         d not in ("node_modules", "data"))
        for f in sorted(files):
            if f == "CMakeLists.txt" or f.endswith(".cmake"):
                yield os.path.join(here, f)


def check(root):
    errors = []
    rel = lambda p: os.path.relpath(p, root)

    def own_layer(path):
        parts = rel(path).split(os.sep)
        if parts[0] == "src" and len(parts) > 2 and parts[1] in ALLOWED:
            return parts[1], "src"
        if parts[:2] == ["include", "llum"] and len(parts) > 3 and parts[2] in ALLOWED:
            return parts[2], "include"
        return None, None

    def scan(path):
        layer, tier = own_layer(path)
        top = rel(path).split(os.sep)[0]
        text = open(path, encoding="utf-8", errors="replace").read()
        for n, line in enumerate(text.splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            spelled = m.group(1)
            where = f"{rel(path)}:{n}"
            pub = re.fullmatch(r"llum/([a-z]+)/[A-Za-z0-9_]+\.h", spelled)
            if spelled.startswith("llum/"):
                if not pub or not os.path.isfile(os.path.join(root, "include", spelled)):
                    errors.append(f"{where}: \"{spelled}\" is no public header of a layer "
                                  f"(include/llum/<layer>/; scripts/dev/layer-headers.py moves "
                                  f"the flat ones)")
                    continue
                used = pub.group(1)
                if layer is not None and used != layer and used not in ALLOWED[layer]:
                    errors.append(f"{where}: layer {layer} includes \"{spelled}\": {used} is "
                                  f"not below {layer}")
                continue
            here = os.path.dirname(path)
            if os.path.isfile(os.path.join(here, spelled)):
                if layer is not None and tier == "include" and "/" not in spelled:
                    continue  # a public header beside it
                if os.path.normpath(os.path.join(here, spelled)).startswith(
                        os.path.join(root, "src") + os.sep) and layer is None:
                    errors.append(f"{where}: \"{spelled}\" reaches into src/ by a relative path")
                continue
            if top == "tests" and os.path.isfile(os.path.join(root, "tests", spelled)):
                continue  # the tests' own helpers (tests/ is their include path)
            priv = re.fullmatch(r"([a-z]+)/([A-Za-z0-9_]+\.h)", spelled)
            if priv and priv.group(1) in ALLOWED and \
                    os.path.isfile(os.path.join(root, "src", spelled)):
                owner = priv.group(1)
                if layer == owner:
                    errors.append(f"{where}: \"{spelled}\": spell the layer's own header "
                                  f"\"{priv.group(2)}\"")
                elif top not in TIER_USERS:
                    errors.append(f"{where}: \"{spelled}\" is private to {owner} "
                                  f"(src/{owner}/): only {owner}'s tests and fuzzers see it")
                continue
            found = [l for l in ALLOWED if os.path.isfile(os.path.join(root, "src", l, spelled))]
            if found and layer not in found:
                errors.append(f"{where}: \"{spelled}\" is private to {found[0]} "
                              f"(src/{found[0]}/) and reached by an include path from outside")

    for layer in ALLOWED:
        for top in (f"src/{layer}", f"include/llum/{layer}"):
            for path in code_files(root, top):
                scan(path)
    for top in OUTSIDE:
        for path in code_files(root, top):
            scan(path)

    for path in cmake_files(root):
        where = rel(path)
        text = re.sub(r"#[^\n]*", "", open(path, encoding="utf-8").read())
        top = where.split(os.sep)[0]
        sets = dict(re.findall(r"\bset\s*\(\s*(\w+)\s+(\S+)\s*\)", text))
        for m in re.finditer(r"\b(add_executable|add_library|target_sources|llum_add_layer)"
                             r"\s*\(([^)]*)\)", text, re.S):
            line = text[:m.start()].count("\n") + 1
            for a in m.group(2).split():
                full = re.sub(r"\$\{(\w+)\}", lambda v: sets.get(v.group(1), v.group(0)), a)
                src = re.search(r"(?:^|[/}])src/([a-z]+)/[^/]+\.cpp$", full)
                if src and src.group(1) in ALLOWED and \
                        where != os.path.join("src", src.group(1), "CMakeLists.txt"):
                    errors.append(f"{where}:{line}: {m.group(1)} compiles {a}, a source of "
                                  f"{src.group(1)}: link llum_{src.group(1)}")
        for m in CMAKE_CALL.finditer(text):
            call, args = m.group(1), m.group(2).split()
            line = text[:m.start()].count("\n") + 1
            if call != "target_link_libraries":
                if where == os.path.join("cmake", "LlumLibrary.cmake"):
                    continue
                for a in args:
                    full = re.sub(r"\$\{(\w+)\}", lambda v: sets.get(v.group(1), v.group(0)), a)
                    if not full.startswith("/") and \
                            re.search(r"(^|[/}])(src|include)(/[a-z]+)?/?$", full):
                        errors.append(f"{where}:{line}: {call} adds {a}: the layers' include "
                                      f"roots come from llum_add_layer alone")
                continue
            target, libs = args[0], args[1:]
            for lib in libs:
                name = lib.replace("llum::", "llum_") if lib.startswith("llum::llum_") else lib
                tier = re.fullmatch(r"llum_([a-z]+)_private", name)
                if tier and top not in TIER_USERS:
                    errors.append(f"{where}:{line}: {target} links {lib}: a private tier is for "
                                  f"its layer's tests and fuzzers")
                if lib in ("llum::llum", "llum") and top in ("tests", "fuzz", "bench"):
                    errors.append(f"{where}:{line}: {target} links the umbrella {lib}: link "
                                  f"the layers it tests")
                used = re.fullmatch(r"llum_([a-z]+)", name)
                owner = re.fullmatch(r"llum_([a-z]+)", target)
                if used and owner and owner.group(1) in ALLOWED and used.group(1) in ALLOWED:
                    a, b = owner.group(1), used.group(1)
                    if a != b and b not in ALLOWED[a]:
                        errors.append(f"{where}:{line}: {target} links {lib}: {b} is not "
                                      f"below {a}")
    return errors


def selftest():
    """A small tree with one breach of each rule, and a clean one: all found, nothing else."""
    tmp = tempfile.mkdtemp(prefix="check-layers-")
    try:
        def write(path, text):
            full = os.path.join(tmp, path)
            os.makedirs(os.path.dirname(full), exist_ok=True)
            open(full, "w").write(text)

        write("include/llum/core/Mesh.h", "#pragma once\n")
        write("include/llum/gl/Program.h", '#include "llum/core/Mesh.h"\n')
        write("include/llum/check/Check.h", '#include "llum/core/Mesh.h"\n')
        write("src/core/Hash.h", "\n")
        write("src/core/Mesh.cpp", '#include "Hash.h"\n#include "llum/core/Mesh.h"\n')
        write("src/check/CheckInternal.h", "\n")
        write("src/core/CMakeLists.txt", "target_link_libraries(llum_core PUBLIC glm::glm)\n")
        write("tests/unit/MeshTest.cpp", '#include "core/Hash.h"\n#include "llum/core/Mesh.h"\n')
        write("tests/CMakeLists.txt", "target_link_libraries(MeshTest PRIVATE llum_core_private)\n")
        clean = check(tmp)
        if clean:
            print("check-layers selftest: the clean tree has breaches:\n  " + "\n  ".join(clean))
            return 1

        breaches = {
            "src/core/Bad.cpp": ('#include "llum/gl/Program.h"\n', "gl is not below core"),
            "src/gl/Flat.cpp": ('#include "llum/Mesh.h"\n', "no public header of a layer"),
            "src/gl/Peek.cpp": ('#include "core/Hash.h"\n', "private to core"),
            "apps/viewer/Peek.cpp": ('#include "CheckInternal.h"\n', "private to check"),
            "src/gl/CMakeLists.txt": ("target_include_directories(llum_gl PRIVATE "
                                      "${PROJECT_SOURCE_DIR}/src)\n", "adds ${PROJECT_SOURCE_DIR}/src"),
            "src/soft/CMakeLists.txt": ("target_link_libraries(llum_soft PRIVATE llum_check)\n",
                                        "check is not below soft"),
            "apps/llum/CMakeLists.txt": ("target_link_libraries(llum_cli PRIVATE "
                                         "llum_check_private)\n", "a private tier is for"),
            "bench/CMakeLists.txt": ("target_link_libraries(b PRIVATE llum::llum)\n",
                                     "links the umbrella"),
            "web/CMakeLists.txt": ("set(C ${PROJECT_SOURCE_DIR}/src/check)\n"
                                   "add_executable(w a.cpp ${C}/Interface.cpp)\n",
                                   "a source of check"),
        }
        failed = 0
        for path, (text, expected) in breaches.items():
            write(path, text)
            found = check(tmp)
            os.remove(os.path.join(tmp, path))
            hits = [e for e in found if e.startswith(path) and expected in e]
            if len(found) != 1 or not hits:
                print(f"check-layers selftest: {path} ({expected!r}) gave: {found}")
                failed += 1
        print(f"check-layers selftest: {len(breaches) - failed} of {len(breaches)} breaches found")
        return 1 if failed else 0
    finally:
        shutil.rmtree(tmp)


def main():
    args = sys.argv[1:]
    if args == ["--selftest"]:
        return selftest()
    root = os.path.abspath(args[0]) if args else \
        os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    errors = check(root)
    for e in errors:
        print(e)
    if errors:
        print(f"check-layers: {len(errors)} breach(es) of the layering (docs/architecture.md)",
              file=sys.stderr)
        return 1
    print("check-layers: the layering holds")
    return 0


if __name__ == "__main__":
    sys.exit(main())
