"""Plumbing shared by the wrappers: handles, progress callbacks, arrays, options and records."""
from __future__ import annotations

import ctypes
import os
import signal
import threading
import weakref
from collections import namedtuple
from typing import Any, Callable, Optional

import numpy as np

from . import errors
from ._lib import PROGRESS, lib

ProgressFunction = Callable[[float], Optional[bool]]


class Handle:
    """An owned C handle, destroyed by close(), the context manager, or the garbage collector."""

    _destroy: str = ""

    def __init__(self, pointer: ctypes.c_void_p):
        if not pointer.value:
            raise errors.Internal("the library returned a NULL handle without an error")
        self._pointer = ctypes.c_void_p(pointer.value)
        self._finalizer = weakref.finalize(self, getattr(lib, self._destroy), self._pointer.value)

    @property
    def _as_parameter_(self) -> ctypes.c_void_p:
        # A closed handle is passed as NULL: the library's INVALID_HANDLE, with its message.
        return self._pointer if self._finalizer.alive else ctypes.c_void_p(None)

    @property
    def closed(self) -> bool:
        return not self._finalizer.alive

    def close(self) -> None:
        self._finalizer()

    def __enter__(self):
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def new_handle() -> ctypes.c_void_p:
    return ctypes.c_void_p(None)


class Progress:
    """Runs one long call: forwards the fraction to a Python function and cancels the call when
    that function returns True, when it raises, or when SIGINT arrives (Ctrl-C).

    The C callback cannot raise into the library, so an exception is kept and raised after the
    call returns SMAP_ERROR_CANCELLED. SIGINT is caught by a handler that only sets a flag during
    the call (main thread only; elsewhere Python delivers no signals anyway), because a
    KeyboardInterrupt raised inside a ctypes callback would be printed and swallowed.
    """

    def __init__(self, function: ProgressFunction | None):
        self.function = function
        self.exception: BaseException | None = None
        self.interrupted = False
        self.c_function = PROGRESS(self._called)
        self._previous_handler: Any = None

    def _called(self, _user: int, fraction: float) -> int:
        if self.interrupted or self.exception is not None:
            return 1
        if self.function is None:
            return 0
        try:
            return 1 if self.function(fraction) else 0
        except BaseException as exception:  # noqa: B902 - re-raised by finish()
            self.exception = exception
            return 1

    def _on_sigint(self, _signum: int, _frame: object) -> None:
        self.interrupted = True

    def __enter__(self) -> "Progress":
        if threading.current_thread() is threading.main_thread():
            try:
                self._previous_handler = signal.signal(signal.SIGINT, self._on_sigint)
            except ValueError:  # not the main interpreter
                self._previous_handler = None
        return self

    def __exit__(self, *exc: object) -> None:
        if self._previous_handler is not None:
            signal.signal(signal.SIGINT, self._previous_handler)
            self._previous_handler = None

    def finish(self, status: int) -> None:
        """Raises what stopped the call, else the call's own error, if any."""
        if status == errors.Cancelled.status:
            if self.exception is not None:
                raise self.exception
            if self.interrupted:
                raise KeyboardInterrupt
        elif self.interrupted:
            # The call ended before it asked for progress again: the interrupt still counts.
            raise KeyboardInterrupt
        errors.check(status)


def call(function: Callable[..., int], *args: Any) -> None:
    errors.check(function(*args))


def count(function: Callable[..., int], *args: Any) -> int:
    value = ctypes.c_size_t(0)
    errors.check(function(*args, ctypes.byref(value)))
    return value.value


def int_out(function: Callable[..., int], *args: Any) -> int:
    value = ctypes.c_int32(0)
    errors.check(function(*args, ctypes.byref(value)))
    return value.value


def text(function: Callable[..., int], *args: Any) -> str:
    value = ctypes.c_char_p()
    errors.check(function(*args, ctypes.byref(value)))
    return (value.value or b"").decode()


def sized_bytes(function: Callable[..., int], *args: Any) -> bytes:
    """A product copied out with a size query first (GLB, PNG, PLY)."""
    size = ctypes.c_size_t(0)
    errors.check(function(*args, None, 0, ctypes.byref(size)))
    buffer = ctypes.create_string_buffer(size.value)
    errors.check(function(*args, buffer, size.value, ctypes.byref(size)))
    return buffer.raw[: size.value]


def _rows(result: np.ndarray, columns: int | None, name: str, what: str) -> np.ndarray:
    """result shaped (n, columns) when columns is given."""
    if columns is None:
        return result
    if result.size % columns:
        raise ValueError(f"{name}: {result.size} values are not a whole number of {columns}-{what}")
    return result.reshape(-1, columns)


def doubles(array: Any, columns: int | None = None, name: str = "array") -> np.ndarray:
    """A C-contiguous float64 copy-or-view of array; with columns, shaped (n, columns)."""
    return _rows(np.ascontiguousarray(array, dtype=np.float64), columns, name, "vectors")


def ints(array: Any, columns: int | None = None, name: str = "array") -> np.ndarray:
    source = np.asarray(array)
    if source.size and not np.issubdtype(source.dtype, np.integer):
        if not np.all(np.equal(np.mod(source, 1), 0)):
            raise ValueError(f"{name}: indices must be integers")
    if source.size and (source.max() > np.iinfo(np.int32).max or source.min() < np.iinfo(np.int32).min):
        raise ValueError(f"{name}: indices do not fit in int32")
    return _rows(np.ascontiguousarray(source, dtype=np.int32), columns, name, "tuples")


def polyline(points: Any, name: str = "points") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A closed curve as the C ABI takes it: per point the vertex a, the edge's other end b (-1
    for the vertex itself) and t. points are vertex indices, {"vertex": v} or {"edge": (a, b),
    "t": t} (CURVES.json's two forms), mixed as needed."""
    a, b, t = [], [], []
    for i, p in enumerate(points):
        if isinstance(p, dict) and "edge" in p:
            edge = tuple(p["edge"])
            if len(edge) != 2 or "t" not in p:
                raise ValueError(f"{name}: point {i}: an edge point is {{'edge': (a, b), 't': t}}")
            a.append(edge[0])
            b.append(edge[1])
            t.append(p["t"])
        else:
            if isinstance(p, dict) and "vertex" not in p:
                raise ValueError(f"{name}: point {i}: a point is a vertex, {{'vertex': v}} or {{'edge': (a, b), 't': t}}")
            a.append(p["vertex"] if isinstance(p, dict) else p)
            b.append(-1)
            t.append(0.0)
    return ints(a, name=name).ravel(), ints(b, name=name).ravel(), doubles(t, name=name).ravel()


def ptr(array: np.ndarray, ctype: type) -> Any:
    return array.ctypes.data_as(ctypes.POINTER(ctype))


def empty_doubles(*shape: int) -> np.ndarray:
    return np.empty(shape, dtype=np.float64)


def empty_ints(*shape: int) -> np.ndarray:
    return np.empty(shape, dtype=np.int32)


def options(struct: type, default_name: str, given: dict[str, Any], skip: tuple[str, ...] = ()) -> Any:
    """An options struct filled by the library's defaults, then with the given fields (C names)."""
    # The _sized call writes the struct as this package declares it, however long a later
    # library's is (the library accepts the sizes of earlier headers).
    value = struct()
    errors.check(getattr(lib, default_name + "_sized")(ctypes.byref(value), ctypes.sizeof(struct)))
    settable = {name for name, _ in struct._fields_} - {"struct_size", *skip}
    for name, field_value in given.items():
        if name not in settable:
            raise TypeError(f"{struct.__name__} has no field '{name}' (fields: {', '.join(sorted(settable))})")
        if field_value is None:
            continue
        current = getattr(value, name)
        if isinstance(current, ctypes.Array):
            items = list(np.asarray(field_value).ravel())
            if len(items) != len(current):
                raise ValueError(f"{name}: expected {len(current)} values, got {len(items)}")
            for index, item in enumerate(items):
                current[index] = item
        else:
            setattr(value, name, field_value)
    return value


_RECORD_TYPES: dict[type, type] = {}


def record(struct: ctypes.Structure) -> Any:
    """An output struct as an immutable named tuple (nested structs too); _asdict() gives JSON."""
    cls = type(struct)
    if cls not in _RECORD_TYPES:
        _RECORD_TYPES[cls] = namedtuple(cls.__name__, [name for name, _ in cls._fields_])
    values = []
    for name, _ in cls._fields_:
        value = getattr(struct, name)
        if isinstance(value, ctypes.Structure):
            value = record(value)
        elif isinstance(value, ctypes.Array):
            value = tuple(value)
        values.append(value)
    return _RECORD_TYPES[cls](*values)


def as_dict(value: Any) -> Any:
    """A record (nested) as plain dicts, for JSON."""
    if hasattr(value, "_asdict"):
        return {key: as_dict(item) for key, item in value._asdict().items()}
    return value


def path_bytes(path: Any) -> bytes:
    return os.fsencode(path)
