"""Write teleomap.pyi (type stubs) from the built module's pybind11 signatures and docstrings, so
the stubs cannot drift from the module. Run by the build: make_stubs.py OUT_DIR (the module must
be importable)."""
import re
import sys

import teleomap

TYPE_FIXES = [
    (re.compile(r"numpy\.ndarray\[([\w.]+)(\[[^\]]*\])?\]"), r"numpy.typing.NDArray[\1]"),
    (re.compile(r"\b(str|int|float)\[\d+\]"), r"\1"),
    (re.compile(r"\bteleomap\."), ""),
    (re.compile(r"= <[^>]*>"), "= ..."),
    (re.compile(r"\bhandle\b"), "numpy.typing.NDArray[numpy.float64]"),  # update_into's buffers
    (re.compile(r"NDArray\[bool\]"), "NDArray[numpy.bool_]"),
]


def clean(text):
    for pattern, repl in TYPE_FIXES:
        text = pattern.sub(repl, text)
    return text


def split_doc(obj):
    """pybind11 docstring: 'name(args) -> ret' lines, a blank line, the description."""
    doc = obj.__doc__ or ""
    lines = doc.strip("\n").split("\n")
    sig = lines[0] if lines else ""
    body = "\n".join(lines[1:]).strip()
    return sig, body


def quote(body, indent):
    if not body:
        return ""
    body = body.replace('"""', "'''").replace("\\", "\\\\")
    return f'{indent}"""{body}"""\n'


def function(name, obj, indent=""):
    sig, body = split_doc(obj)
    m = re.match(r"^\w+\((.*)\)( -> .*)?$", sig)
    if not m:
        return f"{indent}def {name}(*args, **kwargs): ...\n"
    args, ret = m.group(1), m.group(2) or " -> None"
    args = re.sub(r"^self: [\w.]+", "self", args)
    return f"{indent}def {name}({clean(args)}){clean(ret)}:\n{quote(body, indent + '    ')}{indent}    ...\n"


def prop(name, obj, indent):
    fget = obj.fget
    sig = (fget.__doc__ or "").strip().split("\n")[0] if fget else ""
    m = re.search(r"-> (.*)$", sig)
    ret = clean(m.group(1)) if m else "object"
    doc = obj.__doc__ if obj.__doc__ and obj.__doc__ != fget.__doc__ else ""
    return f"{indent}@property\n{indent}def {name}(self) -> {ret}:\n{quote(doc or '', indent + '    ')}{indent}    ...\n"


def klass(name, cls):
    out = [f"class {name}:\n", quote(cls.__doc__ if cls.__doc__ and "Members:" not in cls.__doc__ else
                                     (cls.__doc__ or "").split("Members:")[0].strip(), "    ")]
    if hasattr(cls, "__members__"):  # a pybind11 enum: named constants, usable as int
        for member in cls.__members__:
            out.append(f"    {member}: ClassVar[{name}]\n")
        out.append("    def __int__(self) -> int: ...\n    def __and__(self, other: int) -> int: ...\n"
                   "    def __rand__(self, other: int) -> int: ...\n    @property\n    def name(self) -> str: ...\n")
        return "".join(out)
    for attr, obj in cls.__dict__.items():
        if attr.startswith("_") and attr not in ("__init__", "__len__"):
            continue
        if isinstance(obj, property):
            out.append(prop(attr, obj, "    "))
        elif callable(obj):
            out.append(function(attr, obj, "    "))
    return "".join(out)


def main(out_dir):
    parts = ['"""Type stubs of the teleomap module, generated from it by python/make_stubs.py."""\n',
             "from typing import ClassVar, Dict, List, Optional, Tuple\n\nimport numpy\nimport numpy.typing\n\n",
             "__version__: str\n\n"]
    for name in sorted(n for n in dir(teleomap) if not n.startswith("_")):
        obj = getattr(teleomap, name)
        if isinstance(obj, type) and issubclass(obj, BaseException):
            parts.append(f"class {name}(ValueError): ...\n\n")
        elif isinstance(obj, type):
            parts.append(klass(name, obj) + "\n")
        elif callable(obj):
            parts.append(function(name, obj) + "\n")
    with open(f"{out_dir}/teleomap.pyi", "w") as f:
        f.write("".join(parts))


if __name__ == "__main__":
    main(sys.argv[1])
