"""Depth frames handed from the orchestrator to a grasp server on the same host through shared memory.

A 640 x 480 float32 depth is 1.2 MB; sent over the loopback socket it is copied about eight times on its way
(serialise, the kernel both ways, gRPC's slices, the message, the field) while the grasp server wakes from idle:
2.3-2.6 ms of the cluster's overhead, timed ad hoc. Through a file in a tmpfs directory it is written once and
read once (0.3 + 0.3 ms, ad hoc; ``anypart bench latency --no-shared-memory`` compares the two). Triton's system
shared memory does the same for co-located clients.

How it is kept safe:

- Opt-in, and only between the servers themselves: both are started with the same ``ANYPART_SHM_DIR`` (the
  local launcher makes a private one under ``/dev/shm`` and removes it when it stops). The public
  GraspPartRequest has no such field; only the internal grasp requests do, and the internal services take the
  orchestrator's token.
- The directory must be this user's own and closed to everyone else (mode 0700), checked at start.
- One file per call, named by 128 random bits (``secrets``), created exclusively with mode 0600, removed when
  the call returns. The reader accepts only 32-hex-digit names, opens without following links, and reads
  exactly the byte count the depth's width, height and encoding imply (anything else: INVALID_ARGUMENT).
- A grasp server that cannot see the file (another host, another directory) answers NOT_FOUND
  ``SHM_NOT_FOUND``; one started without a directory FAILED_PRECONDITION ``SHM_DISABLED``: the orchestrator
  then sends the depth inline and stops using shared memory. A full tmpfs falls back the same way.
"""
from __future__ import annotations

import logging
import os
import re
import secrets
import stat

import numpy as np

from anypart.errors import FailedPrecondition, InvalidArgument, NotFound

log = logging.getLogger(__name__)

SHM_DIR_ENV = "ANYPART_SHM_DIR"  # the shared-memory directory of this host's servers; unset: sockets only
_KEY = re.compile(r"[0-9a-f]{32}")


def shm_dir_from_env() -> str | None:
    return os.environ.get(SHM_DIR_ENV, "").strip() or None


def check_directory(path: str) -> str:
    """``path`` when it is a directory owned by this user that nobody else may enter; ValueError otherwise."""
    try:
        st = os.stat(path)
    except OSError as e:
        raise ValueError(f"{SHM_DIR_ENV}={path!r}: {e.strerror}") from None
    if not stat.S_ISDIR(st.st_mode):
        raise ValueError(f"{SHM_DIR_ENV}={path!r} is not a directory")
    if st.st_uid != os.getuid() or st.st_mode & 0o077:
        raise ValueError(f"{SHM_DIR_ENV}={path!r} must be this user's own with mode 0700 "
                         f"(owner {st.st_uid}, mode {stat.S_IMODE(st.st_mode):o})")
    return path


class SharedFrames:
    """The writer's side (the orchestrator): :meth:`put` a frame's bytes, send the key, :meth:`drop` it after."""

    def __init__(self, directory: str):
        self.directory = check_directory(directory)

    def put(self, array: np.ndarray) -> str | None:
        """Write a C-contiguous array's bytes to a new file; its key, or None when the directory is full or
        gone (the caller sends the bytes inline)."""
        key = secrets.token_hex(16)
        path = os.path.join(self.directory, key)
        view = memoryview(np.ascontiguousarray(array)).cast("B")
        try:
            fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY | os.O_NOFOLLOW | os.O_CLOEXEC, 0o600)
        except OSError as e:
            log.warning("shared memory: cannot create a frame in %s (%s); sending it inline", self.directory, e)
            return None
        try:
            done = 0
            while done < len(view):
                done += os.write(fd, view[done:])
        except OSError as e:  # ENOSPC: the tmpfs is full
            os.close(fd)
            self.drop(key)
            log.warning("shared memory: cannot write a frame (%s); sending it inline", e)
            return None
        os.close(fd)
        return key

    def drop(self, key: str) -> None:
        try:
            os.unlink(os.path.join(self.directory, key))
        except FileNotFoundError:
            pass


def read_frame(directory: str | None, key: str, nbytes: int, field: str) -> bytearray:
    """The reader's side (the grasp server): exactly ``nbytes`` from the frame named ``key`` (module docstring)."""
    if directory is None:
        raise FailedPrecondition(f"this server has no shared-memory directory ({SHM_DIR_ENV}); send the depth "
                                 "inline", reason="SHM_DISABLED")
    if not _KEY.fullmatch(key):
        raise InvalidArgument("a shared-memory key is 32 lowercase hex digits", field=field)
    try:
        fd = os.open(os.path.join(directory, key), os.O_RDONLY | os.O_NOFOLLOW | os.O_CLOEXEC)
    except FileNotFoundError:
        raise NotFound(f"no shared-memory frame {key} in this server's directory (another host?)",
                       reason="SHM_NOT_FOUND") from None
    except OSError as e:  # a link (ELOOP) or no permission
        raise InvalidArgument(f"shared-memory frame {key} cannot be opened: {e.strerror}", field=field) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode) or st.st_size != nbytes:
            raise InvalidArgument(f"shared-memory frame holds {st.st_size} bytes, the depth's size needs {nbytes}",
                                  field=field)
        buf = bytearray(nbytes)
        view, done = memoryview(buf), 0
        while done < nbytes:
            n = os.readv(fd, [view[done:]])
            if n == 0:
                raise InvalidArgument(f"shared-memory frame ended after {done} of {nbytes} bytes", field=field)
            done += n
        return buf
    finally:
        os.close(fd)
