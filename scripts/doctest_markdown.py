#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Runs the ```python blocks of a Markdown page as one doctest session, in order.

usage: doctest_markdown.py PAGE.md SOURCE_DIR [NAME=PATH ...]

A page's sessions are transcripts: each `>>>` line is run and what follows it until the next
prompt or the end of the block is the output it must print. The blocks share one namespace,
as a reader's interpreter would. They run in a scratch folder where `data` is SOURCE_DIR/data
(and each NAME is PATH, e.g. build=BUILD_DIR), so paths read as from the source tree and what
the examples write goes nowhere else. Exits 1
naming every example whose output differs.
"""
import doctest
import os
import re
import sys
import tempfile


def blocks(text):
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def main():
    if len(sys.argv) < 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    page = os.path.abspath(sys.argv[1])
    with open(page, encoding="utf-8") as f:
        text = f.read()
    scratch = tempfile.TemporaryDirectory(prefix="asmplan_doctest_")
    os.symlink(os.path.join(os.path.abspath(sys.argv[2]), "data"), os.path.join(scratch.name, "data"))
    for link in sys.argv[3:]:
        name, _, path = link.partition("=")
        os.symlink(os.path.abspath(path), os.path.join(scratch.name, name))
    os.chdir(scratch.name)
    session = "\n".join(block for block in blocks(text) if ">>>" in block)
    parser = doctest.DocTestParser()
    test = parser.get_doctest(session, {}, os.path.basename(page), page, 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    failed, attempted = runner.summarize(verbose=False)
    print(f"{page}: {attempted - failed} of {attempted} examples print what the page shows")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
