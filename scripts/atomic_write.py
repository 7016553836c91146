"""Atomic text output for the suite's Python scripts: write a temporary beside
the target, then rename, so no file is ever half-written under its name."""
import os


def write_atomically(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
