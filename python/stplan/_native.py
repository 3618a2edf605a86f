"""The base of Scenario and Plan: a Python object over a C++ one that the
io library writes as a stplan JSON file."""
from __future__ import annotations

import os
from typing import Any

from ._errors import reading


class NativeFile:
    _native: Any

    def to_json(self) -> str:
        """The stplan JSON text, byte for byte what the CLI writes."""
        return self._native.to_json()

    def save(self, path: str | os.PathLike) -> None:
        """Writes the file atomically (creates missing folders)."""
        with reading(path):
            self._native.save(os.fspath(path))
