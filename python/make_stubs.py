#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Writes the type stubs of the asmplan package from the built module's own signatures.

usage: make_stubs.py PACKAGE_PARENT_DIR OUT.pyi

pybind11 puts each function's signature on the first line of its docstring
("solve(product: asmplan._asmplan.Product, algorithm: str = 'auto', ...) -> dict"); the stub
repeats it with defaults as `...`, so the stubs can never drift from the module.
"""
import inspect
import sys


def split_top(text):
    """A signature's parameters, split at its top-level commas: the package's own splitter,
    which reads the same pybind11 signatures when it names a wrong argument."""
    import asmplan
    return asmplan._split_top(text)


def clean(type_text):
    return type_text.replace("asmplan._asmplan.", "").replace("numpy.ndarray", "Any")


# What the module takes where its signature says "object" (a py::object it checks itself, to
# refuse the wrong kind with a message that names the parameter rather than pybind11's TypeError).
TAKES = {
    "params": "Dict[str, object]",
    "progress": "Optional[Callable[..., object]]",
    "comparison": "Optional[Dict[str, Any]]",
    "names": "Optional[List[str]]",
}
# product_from_arrays: matrices as lists of lists or numpy arrays, or None.
TAKES.update({name: "Any" for name in ("precedence", "tools", "directions", "base", "stability", "interference",
                                        "contact", "transition_cost")})


def typed(head):
    """A parameter "name: type" with the type the module takes when pybind11 says "object"."""
    name, _, type_text = head.partition(": ")
    if type_text == "object" and name in TAKES:
        return f"{name}: {TAKES[name]}"
    return head


def signature(doc, name):
    """The (parameters, return type) of a pybind11 docstring's first line, or None."""
    first = (doc or "").splitlines()[0] if doc else ""
    if not first.startswith(name + "("):
        return None
    inside = first[len(name) + 1:]
    depth, end = 1, 0
    for end, c in enumerate(inside):
        depth += c == "("
        depth -= c == ")"
        if depth == 0:
            break
    params = []
    for p in split_top(inside[:end]):
        head, _, default = p.partition(" = ")
        params.append(typed(clean(head)) + (" = ..." if default else ""))
    returns = inside[end + 1:].strip()
    returns = clean(returns[2:].strip()) if returns.startswith("->") else "None"
    return params, returns


def summary(doc):
    """The docstring after its signature line."""
    lines = (doc or "").splitlines()[1:]
    while lines and not lines[0].strip():
        lines.pop(0)
    while lines and not lines[-1].strip():
        lines.pop()
    return inspect.cleandoc("\n".join(lines)).replace('"""', "'''") if lines else ""


def docstring(doc, indent):
    """A docstring block for the stub, on one line or several."""
    if "\n" not in doc:
        return f'{indent}"""{doc}"""'
    body = "\n".join((indent + line) if line else "" for line in doc.splitlines())
    return f'{indent}"""\n{body}\n{indent}"""'


def function_stub(name, obj, indent=""):
    sig = signature(obj.__doc__, name)
    if sig is None:
        return f"{indent}def {name}(*args: Any, **kwargs: Any) -> Any: ...\n"
    params, returns = sig
    text = f"{indent}def {name}({', '.join(params)}) -> {returns}:"
    doc = summary(obj.__doc__)
    return text + ("\n" + docstring(doc, indent + "    ") + "\n" if doc else " ...\n")


def main():
    sys.path.insert(0, sys.argv[1])
    import asmplan
    module = asmplan._asmplan
    out = ["# The type stubs of asmplan, written from the module's own signatures (python/make_stubs.py).",
           "import os", "from typing import Any, Callable, Dict, List, Optional, Tuple", "",
           "__version__: str", "cad_available: bool", ""]
    for name, value in sorted(vars(module).items()):
        if name.startswith("_"):
            continue
        if isinstance(value, type) and issubclass(value, BaseException):
            bases = ", ".join(base.__name__ for base in value.__bases__)
            out.append(f"class {name}({bases}): ...\n")
        elif isinstance(value, type):
            out.append(f"class {name}:")
            doc = summary("x\n" + (value.__doc__ or ""))
            if doc:
                out.append(docstring(doc, "    "))
            for member, attribute in sorted(vars(value).items()):
                if isinstance(attribute, property):
                    getter = attribute.fget
                    sig = signature(getter.__doc__, "(self") if getter else None
                    returns = "Any"
                    first = (getter.__doc__ or "").splitlines()[0] if getter and getter.__doc__ else ""
                    if "->" in first:
                        returns = clean(first.split("->", 1)[1].strip())
                    out.append(f"    @property\n    def {member}(self) -> {returns}: ...")
                elif callable(attribute) and (not member.startswith("_") or member in ("__len__", "__repr__")):
                    out.append(function_stub(member, attribute, "    ").rstrip("\n"))
            out.append("")
        elif callable(value):
            out.append(function_stub(name, value))
    with open(sys.argv[2], "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
