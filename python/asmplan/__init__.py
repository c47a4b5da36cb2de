# SPDX-License-Identifier: Apache-2.0
"""asmplan: robotic assembly planning — tools, sequences, robot programs.

The planning API of asmplan for notebooks and scripts: load or build a product, check it,
solve it with any algorithm of ``algorithms()`` under any objective of ``objectives()``,
compare algorithms over seeded runs, choose tools with the CLIPS rules, and plan the whole
pipeline to robot programs and a cycle time. Results are dicts with the keys of the command
line's ``--json`` output; errors are the exceptions below, with the command line's messages.
See docs/python.md.
"""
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
