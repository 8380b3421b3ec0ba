#!/usr/bin/env python3
"""Rename every plugin-private identifier hk_NAME to hkp_NAME, so that hk_ means the SDK.

    python3 scripts/dev/rename-private.py [--dry-run] [--list] [ROOT]

ROOT is the checkout (default: the one this script is in). What it does:

1. Collects the identifiers that start with lowercase ``hk_`` in the C/C++ sources under
   plugins/ (code only: comments, string and character literals and #include lines are
   skipped by a small C lexer).
2. Drops every name that also occurs in the SDK (sdk/, including its headers
   sdk/include/hanimkit/*.h and the template), in the host (host/) or in the frozen 1.0 headers
   (tests/core/abi_1_0/): those are the ABI's or the host's names and stay as they are.
3. Refuses to run (exit 1, nothing written) when a new name hkp_NAME already exists anywhere in
   plugins/, tests/, bench/, host/ or sdk/, since the rename would merge two names.
4. Rewrites those identifiers in the C/C++ sources (.c .h .cpp .cc .hpp .inc) under plugins/,
   tests/ and bench/ (not tests/core/abi_1_0/, which is never edited): in code and in comments
   (where a name is followed by a file extension, as in "hk_fair.c", it is a file name and is
   left alone), never inside string or character literals or #include lines. File names are
   unchanged.
5. Build scripts that put a C symbol into generated code get the same rename: the generator
   scripts *.cmake under plugins/ (e.g. embed_tables.cmake writes hk_map_builtin_text) and the
   ``-DNAME=symbol`` arguments in CMakeLists.txt (embed.cmake's array names). CMake target and
   variable names are left alone.

--dry-run writes nothing and prints what would change; --list prints the renamed names.
The summary (files and replacements per top folder) goes to stdout. Running it twice is
harmless: the second run finds nothing to rename.
"""
import argparse
import os
import re
import sys

C_EXT = (".c", ".h", ".cpp", ".cc", ".hpp", ".inc")
IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
FILE_EXT_AFTER = re.compile(r"\.(c|h|cpp|cc|hpp|inc|so|a|o|py|sh|txt|cmake|md)\b")


def c_files(root, sub, skip=()):
    base = os.path.join(root, sub)
    out = []
    for d, dirs, files in os.walk(base):
        dirs[:] = sorted(x for x in dirs if not x.startswith(".")
                         and os.path.relpath(os.path.join(d, x), root) not in skip)
        for f in sorted(files):
            if f.endswith(C_EXT):
                out.append(os.path.join(d, f))
    return out


def lex(text):
    """Yields (kind, start, end): kind is 'code', 'comment', 'string', 'include'."""
    i, n = 0, len(text)
    start = 0
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c in " \t":
            i += 1
            continue
        if line_start and c == "#":
            m = re.match(r"#\s*include\b[^\n]*", text[i:])
            if m:
                if start < i:
                    yield ("code", start, i)
                yield ("include", i, i + m.end())
                i += m.end()
                start = i
                continue
        line_start = False
        if c == "\n":
            line_start = True
            i += 1
        elif text.startswith("//", i):
            if start < i:
                yield ("code", start, i)
            j = text.find("\n", i)
            j = n if j < 0 else j
            yield ("comment", i, j)
            i = start = j
        elif text.startswith("/*", i):
            if start < i:
                yield ("code", start, i)
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            yield ("comment", i, j)
            i = start = j
        elif c in "\"'":
            # C++ raw strings are not used in this tree; a prefix letter (u8, L) stays in code.
            if start < i:
                yield ("code", start, i)
            j = i + 1
            while j < n and text[j] != c:
                if text[j] == "\\":
                    j += 1
                elif text[j] == "\n":
                    break
                j += 1
            j = min(j + 1, n)
            yield ("string", i, j)
            i = start = j
        else:
            i += 1
    if start < n:
        yield ("code", start, n)


def idents_in_code(text):
    names = set()
    for kind, a, b in lex(text):
        if kind == "code":
            names.update(IDENT.findall(text[a:b]))
    return names


def all_tokens(text):
    return set(IDENT.findall(text))


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def rename_span(s, mapping, comment):
    def sub(m):
        name = m.group(0)
        new = mapping.get(name)
        if new is None:
            return name
        if comment and FILE_EXT_AFTER.match(s, m.end()):
            return name
        return new
    return IDENT.sub(sub, s)


def rewrite_c(text, mapping):
    parts, count = [], 0
    for kind, a, b in lex(text):
        s = text[a:b]
        if kind in ("code", "comment"):
            r = rename_span(s, mapping, kind == "comment")
            if r != s:
                count += sum(1 for x, y in zip(IDENT.findall(s), IDENT.findall(r)) if x != y)
            s = r
        parts.append(s)
    return "".join(parts), count


def rewrite_generator(text, mapping):
    """A *.cmake script writing C: every collected name, wherever it stands."""
    r = rename_span(text, mapping, True)
    return r, sum(1 for x, y in zip(IDENT.findall(text), IDENT.findall(r)) if x != y)


DNAME = re.compile(r"(-DNAME=)([A-Za-z_][A-Za-z0-9_]*)")


def rewrite_cmakelists(text, mapping):
    count = 0

    def sub(m):
        nonlocal count
        new = mapping.get(m.group(2))
        if new is None:
            return m.group(0)
        count += 1
        return m.group(1) + new
    return DNAME.sub(sub, text), count


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("root", nargs="?",
                    default=os.path.normpath(os.path.join(os.path.dirname(__file__), "../..")))
    ap.add_argument("--dry-run", action="store_true")
    ap.add_argument("--list", action="store_true")
    a = ap.parse_args()
    root = os.path.abspath(a.root)
    for sub in ("plugins", "tests", "bench", "host", "sdk"):
        if not os.path.isdir(os.path.join(root, sub)):
            sys.exit(f"rename-private: {root} has no {sub}/ (not a hanimkit checkout?)")
    frozen = os.path.join("tests", "core", "abi_1_0")

    plugin_src = c_files(root, "plugins")
    names = set()
    for p in plugin_src:
        names |= {x for x in idents_in_code(read(p)) if x.startswith("hk_")}

    reserved = set()
    for p in c_files(root, "sdk") + c_files(root, "host") + c_files(root, frozen):
        reserved |= idents_in_code(read(p))
    kept = sorted(names & reserved)
    names -= reserved
    mapping = {x: "hkp_" + x[3:] for x in sorted(names)}

    targets = (c_files(root, "plugins") + c_files(root, "tests", skip=(frozen,)) +
               c_files(root, "bench"))
    existing = set()
    for p in targets + c_files(root, "host") + c_files(root, "sdk"):
        existing |= all_tokens(read(p))
    clash = sorted(n for n in mapping.values() if n in existing)
    if clash:
        print("rename-private: these new names exist already; rename them apart first:",
              file=sys.stderr)
        for n in clash:
            print(f"  hk_{n[4:]} -> {n}", file=sys.stderr)
        return 1

    gens = []
    for d, dirs, files in os.walk(os.path.join(root, "plugins")):
        dirs.sort()
        gens += [os.path.join(d, f) for f in sorted(files) if f.endswith(".cmake")]
    lists = []
    for sub in ("plugins", "tests", "bench"):
        for d, dirs, files in os.walk(os.path.join(root, sub)):
            dirs.sort()
            if "CMakeLists.txt" in files:
                lists.append(os.path.join(d, "CMakeLists.txt"))

    per_dir = {}
    changed = []
    jobs = ([(p, rewrite_c) for p in targets] + [(p, rewrite_generator) for p in gens] +
            [(p, rewrite_cmakelists) for p in lists])
    for path, fn in jobs:
        text = read(path)
        new, count = fn(text, mapping)
        if new == text:
            continue
        rel = os.path.relpath(path, root)
        changed.append((rel, count))
        top = rel.split(os.sep)[0]
        f, c = per_dir.get(top, (0, 0))
        per_dir[top] = (f + 1, c + count)
        if not a.dry_run:
            with open(path, "w", encoding="utf-8") as f:
                f.write(new)

    if a.list:
        for old, new in mapping.items():
            print(f"{old} -> {new}")
        for name in kept:
            print(f"{name} kept")
    if a.dry_run:
        for rel, count in changed:
            print(f"would change {rel} ({count})")
    print(f"rename-private: {len(mapping)} names hk_* -> hkp_*; "
          f"{len(kept)} hk_* names in plugins/ kept (SDK or host names)")
    for top in sorted(per_dir):
        f, c = per_dir[top]
        print(f"  {top}/: {f} files, {c} replacements")
    if a.dry_run:
        print("  (dry run: nothing written)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
