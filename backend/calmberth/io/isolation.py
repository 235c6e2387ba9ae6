"""Run a function in a child process within a memory and a time bound (for reading untrusted files).

The child is forked from a small server process that has the readers imported
(multiprocessing's *forkserver*: no thread or lock of the caller is inherited, and a fork starts
in milliseconds); its address space is limited with ``RLIMIT_AS`` and its CPU time with
``RLIMIT_CPU``, and the caller kills it when the wall-clock limit passes.  Whatever a hostile
input does to that process -- exhausting its memory, spinning -- the caller only sees
:class:`IsolationLimit`.  Linux/macOS (``resource``, forkserver).

Depends on: the standard library; :mod:`calmberth.io.exchange` is preloaded in the server.
"""

from __future__ import annotations

import errno
import multiprocessing
import resource
import zlib
from xml.parsers import expat
from collections.abc import Callable
from typing import Any, Literal, TypeVar

T = TypeVar("T")

#: expat's code for an allocation it was refused (the XML readers of .xlsx files raise it as
#: ``xml.etree.ElementTree.ParseError`` or ``ExpatError`` "out of memory", not as MemoryError).
_EXPAT_NO_MEMORY = expat.errors.codes[expat.errors.XML_ERROR_NO_MEMORY]

_ctx = multiprocessing.get_context("forkserver")
# The server imports the readers once, so a child starts with them (~30 ms).  multiprocessing also
# runs the caller's main *script* again in each child (not a ``python -m`` module): the
# ``calmberth`` command's script is two lines, so serving with it costs nothing extra.
_ctx.set_forkserver_preload(["calmberth.io.isolation", "calmberth.io.exchange"])


class IsolationLimit(Exception):
    """The child ran out of memory (``kind`` 'memory') or time ('time')."""

    def __init__(self, kind: Literal["memory", "time"], limit: float) -> None:
        super().__init__(f"{kind} limit {limit:g} reached")
        self.kind = kind
        self.limit = limit


def refused_allocation(e: BaseException) -> bool:
    """Whether ``e`` is an allocation the memory bound refused, however the library reports it:
    MemoryError, zlib's Z_MEM_ERROR (-4), expat's "out of memory" (ParseError or ExpatError,
    code 1: the XML readers of .xlsx files) or an OSError ENOMEM (an mmap, a thread)."""
    if isinstance(e, MemoryError):
        return True
    if isinstance(e, zlib.error):
        return "Error -4" in str(e)
    if isinstance(e, (SyntaxError, expat.ExpatError)):
        return getattr(e, "code", None) == _EXPAT_NO_MEMORY
    if isinstance(e, OSError):
        return e.errno == errno.ENOMEM
    return False


def _child(conn: Any, fn: Callable[..., Any], args: tuple[Any, ...], kwargs: dict[str, Any],
           memory_bytes: int, cpu_s: int) -> None:
    """In the child: limit it, run ``fn``, send back ("ok", result) or ("raised", exception)."""
    try:
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
        resource.setrlimit(resource.RLIMIT_CPU, (cpu_s, cpu_s + 1))
        conn.send(("ok", fn(*args, **kwargs)))
    except Exception as e:  # noqa: BLE001 - handed to the caller, who decides
        if refused_allocation(e):
            conn.send(("memory", None))
            return
        try:
            conn.send(("raised", e))
        except Exception:  # noqa: BLE001 - an exception that does not pickle
            conn.send(("raised", RuntimeError(f"{e.__class__.__name__}: {e}")))
    finally:
        conn.close()


def run_isolated(fn: Callable[..., T], *args: Any, memory_mb: int, timeout_s: float, **kwargs: Any) -> T:
    """``fn(*args, **kwargs)`` in a limited child process: its result, or its exception re-raised,
    or :class:`IsolationLimit`.  ``fn``, the arguments and the result must pickle.  Blocking."""
    receive, send = _ctx.Pipe(duplex=False)
    proc = _ctx.Process(target=_child, daemon=True,
                        args=(send, fn, args, kwargs, memory_mb * 2**20, int(timeout_s) + 1))
    proc.start()
    send.close()
    try:
        if not receive.poll(timeout_s):
            proc.kill()
            raise IsolationLimit("time", timeout_s)
        try:
            kind, value = receive.recv()
        except EOFError:  # died without an answer: killed for its memory or CPU time
            kind, value = "memory", None
    finally:
        receive.close()
        proc.join(5)
        if proc.is_alive():
            proc.kill()
            proc.join()
    if kind == "ok":
        return value
    if kind == "memory":
        raise IsolationLimit("memory", memory_mb)
    raise value
