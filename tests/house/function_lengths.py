#!/usr/bin/env python3
"""Lists the functions (and lambdas) of the project's C++ sources longer than a limit, measured by clang.

    tests/house/function_lengths.py [--limit 80] [--build build/default] [--allow FILE]

Every translation unit of compile_commands.json outside tests/, bench/ and fuzz/ is parsed with libclang
(python3-clang-14) with its own flags; a function's length is the lines of its extent, from its declaration to its closing brace.
Headers are measured where a translation unit includes them. The allow file names the functions that may stay
long ("path:function  reason" per line: a numerical kernel kept whole). Exits 1 when a function not allowed is
over the limit.
"""
import argparse
import json
import multiprocessing
import os
import shlex
import sys

import clang.cindex as ci

ci.Config.set_library_file("/usr/lib/llvm-14/lib/libclang.so.1")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SKIP = ("tests/", "bench/", "fuzz/", "build/")
KINDS = {ci.CursorKind.FUNCTION_DECL, ci.CursorKind.CXX_METHOD, ci.CursorKind.CONSTRUCTOR,
         ci.CursorKind.DESTRUCTOR, ci.CursorKind.FUNCTION_TEMPLATE, ci.CursorKind.LAMBDA_EXPR,
         ci.CursorKind.CONVERSION_FUNCTION}


def ours(path):
    rel = os.path.relpath(path, ROOT)
    return not rel.startswith("..") and not rel.startswith(SKIP), rel


def measure(tu, found):
    def walk(c):
        for ch in c.get_children():
            f = ch.location.file
            if f is None:
                continue
            mine, rel = ours(f.name)
            if not mine:
                continue
            if ch.kind in KINDS and ch.is_definition() or ch.kind == ci.CursorKind.LAMBDA_EXPR:
                lines = ch.extent.end.line - ch.extent.start.line + 1
                name = ch.spelling or "lambda"
                if ch.kind == ci.CursorKind.LAMBDA_EXPR:
                    name = f"lambda@{ch.extent.start.line}"
                sp = ch.semantic_parent
                parent = sp.spelling if sp is not None and sp.kind != ci.CursorKind.TRANSLATION_UNIT else ""
                key = (rel, ch.extent.start.line, f"{parent}::{name}" if parent and ch.kind != ci.CursorKind.LAMBDA_EXPR else name)
                found[key] = max(found.get(key, 0), lines)
            walk(ch)
    walk(tu.cursor)


def clang_args(c):
    """The unit's compile flags without the output, the input, OpenMP and warnings."""
    args = shlex.split(c["command"])[1:]
    keep, skip = [], False
    for x in args:
        if skip:
            skip = False
            continue
        if x in ("-o", "-c", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if x == c["file"] or x.startswith("-fopenmp") or x.startswith("-W"):
            continue
        keep.append(x)
    return keep + ["-Wno-everything"]


def measure_unit(c):
    found = {}
    measure(ci.Index.create().parse(c["file"], args=clang_args(c)), found)
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--limit", type=int, default=80)
    ap.add_argument("--build", default=os.path.join(ROOT, "build/default"))
    ap.add_argument("--allow", default=os.path.join(ROOT, "tests/house/long_functions_allowed.txt"))
    a = ap.parse_args()
    allowed = {}
    if os.path.exists(a.allow):
        for line in open(a.allow):
            line = line.strip()
            if line and not line.startswith("#"):
                key, _, why = line.partition(" ")
                allowed[key] = why.strip()
    cmds = [c for c in json.load(open(os.path.join(a.build, "compile_commands.json"))) if ours(c["file"])[0]]
    found = {}
    with multiprocessing.Pool(os.cpu_count()) as pool:
        for part in pool.imap_unordered(measure_unit, cmds):
            for k, n in part.items():
                found[k] = max(found.get(k, 0), n)
    over = [(n, k) for k, n in found.items() if n > a.limit]
    bad = 0
    for n, (rel, line, name) in sorted(over, reverse=True):
        tag = f"{rel}:{name}"
        ok = tag in allowed
        bad += not ok
        print(f"{n:5d}  {rel}:{line}  {name}" + (f"  (allowed: {allowed[tag]})" if ok else ""))
    print(f"{len(found)} functions measured; {len(over)} over {a.limit} lines, {bad} not allowed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
