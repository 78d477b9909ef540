#!/usr/bin/env python3
"""Checks the include graph of include/ and src/ against the stage order in docs/architecture.md.

Usage: check_stages.py ROOT [DOC]   (DOC defaults to ROOT/docs/architecture.md)
Exit 0: every include goes to the same or a lower stage; 1: violations (listed as FILE:LINE);
2: the doc's order or the tree cannot be read. Standard library only.
"""
import os
import re
import sys

ORDER_BEGIN = "<!-- stage-order"
ORDER_END = "<!-- end stage-order -->"
ITEM = re.compile(r"^\s*\d+\.\s+`([A-Za-z_][A-Za-z0-9_]*)`")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')
TOP = ("include", "src")  # the trees checked, each laid out as TOP/teleomap/<stage>/...


class CheckError(Exception):
    """The doc or the tree is not as the check needs it (exit 2)."""


def read_order(doc):
    """The stages of the doc's numbered list between the stage-order markers, lowest first."""
    try:
        with open(doc, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise CheckError(f"{doc}: cannot read: {e.strerror}")
    begin = next((i for i, l in enumerate(lines) if l.strip().startswith(ORDER_BEGIN)), None)
    if begin is None:
        raise CheckError(f"{doc}: no '{ORDER_BEGIN} ...' marker before the stage list")
    end = next((i for i in range(begin + 1, len(lines)) if lines[i].strip() == ORDER_END), None)
    if end is None:
        raise CheckError(f"{doc}:{begin + 1}: the stage list has no '{ORDER_END}' after it")
    order = []
    for i in range(begin + 1, end):
        m = ITEM.match(lines[i])
        if not m:
            continue
        if m.group(1) in order:
            raise CheckError(f"{doc}:{i + 1}: stage '{m.group(1)}' is listed twice")
        order.append(m.group(1))
    if not order:
        raise CheckError(f"{doc}:{begin + 1}: the stage list is empty")
    return order


def stage_of(path, root):
    """The stage of a file under ROOT/{include,src}/teleomap/<stage>/, else None."""
    rel = os.path.relpath(os.path.normpath(path), root).split(os.sep)
    if len(rel) >= 4 and rel[0] in TOP and rel[1] == "teleomap":
        return rel[2]
    return None


def included_stage(target, including_file, root):
    """The stage an include names: `teleomap/<stage>/...`, or a relative path that lands in a stage."""
    parts = target.split("/")
    if len(parts) >= 3 and parts[0] == "teleomap":
        return parts[1]
    if "/" in target or os.path.exists(os.path.join(os.path.dirname(including_file), target)):
        return stage_of(os.path.join(os.path.dirname(including_file), target), root)
    return None  # a system or third-party header


def check(root, doc):
    """Returns the violations (strings FILE:LINE: ...) of the tree at ROOT against DOC's order."""
    order = read_order(doc)
    rank = {s: i for i, s in enumerate(order)}
    problems = []
    seen_stages = set()
    for top in TOP:
        base = os.path.join(root, top, "teleomap")
        if not os.path.isdir(base):
            continue
        for stage in sorted(os.listdir(base)):
            if not os.path.isdir(os.path.join(base, stage)):
                continue
            seen_stages.add(stage)
            if stage not in rank:
                problems.append(f"{os.path.join(top, 'teleomap', stage)}: stage folder '{stage}' is not in the "
                                f"stage order of {os.path.relpath(doc, root)}")
    if not seen_stages:
        raise CheckError(f"{root}: no include/teleomap/<stage>/ or src/teleomap/<stage>/ folder")
    for stage in order:
        if stage not in seen_stages:
            problems.append(f"{os.path.relpath(doc, root)}: stage '{stage}' has no folder under include/teleomap or src/teleomap")
    for top in TOP:
        for dirpath, _, files in os.walk(os.path.join(root, top, "teleomap")):
            for name in sorted(files):
                if not name.endswith((".hpp", ".h", ".cpp", ".cc", ".ipp")):
                    continue
                path = os.path.join(dirpath, name)
                own = stage_of(path, root)
                if own not in rank:
                    continue  # reported above as an unlisted folder
                with open(path, encoding="utf-8", errors="replace") as f:
                    for n, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        other = included_stage(m.group(1), path, root)
                        if other is None or other == own:
                            continue
                        where = f"{os.path.relpath(path, root)}:{n}"
                        if other not in rank:
                            problems.append(f"{where}: includes \"{m.group(1)}\" of stage '{other}', "
                                            "which the stage order does not list")
                        elif rank[other] > rank[own]:
                            problems.append(f"{where}: stage '{own}' includes \"{m.group(1)}\" of the higher "
                                            f"stage '{other}' (order: {' < '.join(order)})")
    return problems


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = os.path.abspath(argv[1])
    doc = os.path.abspath(argv[2]) if len(argv) == 3 else os.path.join(root, "docs", "architecture.md")
    try:
        problems = check(root, doc)
    except CheckError as e:
        print(f"check_stages: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"check_stages: {len(problems)} include(s) against the stage order", file=sys.stderr)
        return 1
    print(f"check_stages: every include of include/ and src/ keeps the stage order of {os.path.relpath(doc, root)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
