"""Errors: bad input raises :class:`InputError`, a :class:`ValueError`.

Its message is the C++ readers' one line ``"<json path>: <problem>"``, e.g.
``"obstacles[2].motion[1].duration: must be > 0"``; a file's errors start
with the file name (``"maze.json: robot.vmax: must be > 0"``), kept apart in
``.file``.
"""
from __future__ import annotations

import contextlib
import os
from typing import Iterator

from . import _core

InputError = _core.InputError
InputError.__doc__ = ("Bad input, a ValueError. str(): '[<file>: ]<json path>: <problem>'; "
                      ".file, .path (the JSON path or option name) and .problem hold the parts")
InputError.file = None


def _parts(err: BaseException) -> tuple[str, str]:
    text = str(err)
    file = getattr(err, "file", None)
    if file and text.startswith(file + ": "):
        text = text[len(file) + 2:]
    path, sep, problem = text.partition(": ")
    return (path, problem) if sep else ("", text)


InputError.path = property(lambda self: _parts(self)[0],
                           doc="The JSON path (or keyword argument) the problem is at")
InputError.problem = property(lambda self: _parts(self)[1], doc="What is wrong there")


def fail(path: str, problem: str) -> InputError:
    """An InputError for the field or keyword argument `path`."""
    return InputError(f"{path}: {problem}")


@contextlib.contextmanager
def reading(file: str | os.PathLike) -> Iterator[None]:
    """Marks the InputErrors raised inside as errors of `file` (sets .file)."""
    try:
        yield
    except InputError as e:
        e.file = os.fspath(file)
        raise
