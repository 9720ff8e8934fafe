"""Every smap_status but SMAP_OK as a Python exception carrying the library's message."""
from __future__ import annotations

from typing import Any

from ._lib import lib


class Error(Exception):
    """A failed smap_* call: ``status`` is the C status code, ``message`` smap_last_error's text."""

    status: int = -1

    def __init__(self, message: str, status: int | None = None):
        super().__init__(message)
        self.message = message
        if status is not None:
            self.status = status
        #: What the call still produced, where the C ABI promises a best result (NotConverged).
        self.result: Any = None


class InvalidArgument(Error, ValueError):
    status = 1


class InvalidHandle(Error, ValueError):
    status = 2


class BufferTooSmall(Error):
    status = 3


class Cancelled(Error):
    status = 4


class OutOfMemory(Error, MemoryError):
    status = 5


class IOFailure(Error, OSError):
    status = 10

    def __init__(self, message: str, status: int | None = None):
        Error.__init__(self, message, status)

    def __str__(self) -> str:
        return self.message


class UnsupportedFormat(Error):
    status = 11


class ParseError(Error):
    status = 12


class Truncated(Error):
    status = 13


class MeshError(Error, ValueError):
    """Input that mesh validation refused (status 20 to 28)."""


class EmptyMesh(MeshError):
    status = 20


class IndexOutOfRange(MeshError):
    status = 21


class NonFiniteCoordinate(MeshError):
    status = 22


class DegenerateFace(MeshError):
    status = 23


class DuplicateFace(MeshError):
    status = 24


class NonManifoldEdge(MeshError):
    status = 25


class NonManifoldVertex(MeshError):
    status = 26


class InconsistentOrientation(MeshError):
    status = 27


class NonOrientable(MeshError):
    status = 28


class WrongTopology(Error):
    status = 40


class NotConverged(Error):
    status = 41


class Numerical(Error):
    status = 42


class RankDeficient(Error):
    status = 43


class SizeMismatch(Error):
    status = 44


class BadGeometry(Error):
    status = 45


class NotBijective(Error):
    status = 46


class Internal(Error):
    status = 99


ERRORS: dict[int, type[Error]] = {
    cls.status: cls
    for cls in (InvalidArgument, InvalidHandle, BufferTooSmall, Cancelled, OutOfMemory, IOFailure,
                UnsupportedFormat, ParseError, Truncated, EmptyMesh, IndexOutOfRange, NonFiniteCoordinate,
                DegenerateFace, DuplicateFace, NonManifoldEdge, NonManifoldVertex, InconsistentOrientation,
                NonOrientable, WrongTopology, NotConverged, Numerical, RankDeficient, SizeMismatch,
                BadGeometry, NotBijective, Internal)
}


def status_string(status: int) -> str:
    return lib.smap_status_string(status).decode()


def error_for(status: int) -> Error:
    """The exception of a failed call; read at once, before another smap_* call on this thread."""
    message = lib.smap_last_error().decode() or status_string(status)
    cls = ERRORS.get(status, Error)
    return cls(message, status)


def check(status: int) -> None:
    if status != 0:
        raise error_for(status)
