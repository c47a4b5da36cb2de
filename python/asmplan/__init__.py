# SPDX-License-Identifier: Apache-2.0
"""asmplan: robotic assembly planning — tools, sequences, robot programs.

The planning API of asmplan for notebooks and scripts: load or build a product, check it,
solve it with any algorithm of ``algorithms()`` under any objective of ``objectives()``,
compare algorithms over seeded runs, choose tools with the CLIPS rules, and plan the whole
pipeline to robot programs and a cycle time. Results are dicts with the keys of the command
line's ``--json`` output; errors are the exceptions below, with the command line's messages.
See docs/python.md.
"""
import functools as _functools
import os as _os

from . import _asmplan
from ._asmplan import *  # noqa: F401,F403 (the module's API is this package's)
from ._asmplan import __version__, cad_available  # noqa: F401

# A wheel carries the rules and data inside the package; an installed tree (cmake --install)
# keeps them in PREFIX/share/asmplan, which the module finds by itself.
_share = _os.path.join(_os.path.dirname(__file__), "share")
if _os.path.isdir(_os.path.join(_share, "data")) and _os.path.isdir(_os.path.join(_share, "rules")):
    _asmplan._set_share_dir(_share)

# Classes and exceptions say they are asmplan's, as a user imports them.
for _name in dir(_asmplan):
    _value = getattr(_asmplan, _name)
    if isinstance(_value, type):
        try:
            _value.__module__ = "asmplan"
        except (AttributeError, TypeError):
            pass
del _name, _value


# pybind11 refuses an argument of the wrong type with a TypeError that lists the C++ signature
# ("incompatible function arguments ..."). Each call of the module is wrapped so that the error
# is asmplan's ArgumentTypeError (an asmplan.Error and a TypeError) naming the argument, as the
# command line names an option: "solve: time_limit: expected float, got str 'abc'"; an integer
# of the right type that its C++ parameter cannot hold (a negative seed) is a UsageError.
def _split_top(text, separator=","):
    """`text` split at each `separator` outside brackets and quotes."""
    parts, depth, quote, current = [], 0, None, ""
    for c in text:
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "[({":
            depth += 1
        elif c in "])}":
            depth -= 1
        if c == separator and depth == 0 and not quote:
            parts.append(current.strip())
            current = ""
        else:
            current += c
    if current.strip():
        parts.append(current.strip())
    return parts


def _matches(value, type_text):
    """True, False, or "range" for an integer pybind11 refused by its size or sign."""
    type_text = type_text.strip()
    alternatives = _split_top(type_text, "|")
    if type_text.startswith("Union[") and type_text.endswith("]"):
        alternatives = _split_top(type_text[6:-1])
    if len(alternatives) > 1:
        results = [_matches(value, t) for t in alternatives]
        return True if True in results else ("range" if "range" in results else False)
    if type_text.startswith("Optional["):
        return value is None or _matches(value, type_text[9:-1])
    if type_text in ("object", "Any"):
        return True
    if type_text == "None":
        return value is None
    if type_text == "str":
        return isinstance(value, str)
    if type_text == "bool":
        return isinstance(value, bool)
    if type_text == "float":
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if type_text == "int":
        return "range" if isinstance(value, int) and not isinstance(value, bool) else False
    if type_text.startswith("os.PathLike"):
        return isinstance(value, _os.PathLike)
    if type_text.startswith(("List[", "list[")):
        inner = type_text[5:-1]
        return isinstance(value, (list, tuple)) and all(_matches(v, inner) is True for v in value)
    if type_text.startswith(("Dict[", "dict[")):
        return isinstance(value, dict)
    if type_text.startswith("Callable"):
        return callable(value)
    if type_text.startswith("asmplan."):
        return type(value).__name__ == type_text.rsplit(".", 1)[1]
    return True


def _shown(value):
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _argument_error(name, error, args, kwargs):
    lines = str(error).splitlines()
    if not lines or "incompatible function arguments" not in lines[0] or len(lines) < 2 or "(" not in lines[1]:
        return None
    signature = lines[1].split("(", 1)[1].rsplit(")", 1)[0]
    params = []
    for part in _split_top(signature):
        declaration = part.split("=", 1)[0]
        if ":" in declaration:
            param, type_text = declaration.split(":", 1)
            params.append((param.strip(), type_text.strip()))
    bound = list(zip([p for p, _ in params], args))
    if len(args) > len(params):
        return ArgumentTypeError, f"{name}: takes at most {len(params)} arguments, {len(args)} given"
    names = {p for p, _ in params}
    for keyword, value in kwargs.items():
        if keyword not in names:
            return ArgumentTypeError, f"{name}: no argument '{keyword}' (it takes {', '.join(p for p, _ in params if p != 'self')})"
        bound.append((keyword, value))
    types = dict(params)
    for param, value in bound:
        verdict = _matches(value, types[param])
        if verdict == "range":
            # The right type with a value its C++ integer cannot hold (a negative seed): a ValueError.
            return UsageError, f"{name}: {param}: {_shown(value)} does not fit this argument's integer type"
        if verdict is False:
            wanted = types[param].replace("asmplan._asmplan.", "asmplan.")
            return ArgumentTypeError, f"{name}: {param}: expected {wanted}, got {type(value).__name__} {_shown(value)}"
    return ArgumentTypeError, f"{name}: the arguments do not match {name}({signature.replace('asmplan._asmplan.', 'asmplan.')})"


def _typed(function, name):
    @_functools.wraps(function)
    def call(*args, **kwargs):
        try:
            return function(*args, **kwargs)
        except TypeError as error:
            if isinstance(error, Error):
                raise
            found = _argument_error(name, error, args, kwargs)
            if found is None:
                raise
            raise found[0](found[1]) from None
    return call


for _name in dir(_asmplan):
    _value = getattr(_asmplan, _name)
    if _name.startswith("_") or isinstance(_value, type) and issubclass(_value, BaseException):
        continue
    if isinstance(_value, type):
        for _member, _attribute in list(vars(_value).items()):
            if callable(_attribute) and not isinstance(_attribute, type) and (not _member.startswith("__") or _member == "__init__"):
                setattr(_value, _member, _typed(_attribute, f"{_name}.{_member}"))
    elif callable(_value):
        globals()[_name] = _typed(_value, _name)
del _name, _value
