"""Where a campaign runs: an embedded Dask ``LocalCluster`` or an existing scheduler.

Kept apart from :mod:`auvlib.campaign` (what runs) so that a command line can refuse an
unreachable address before it imports the simulation stack.
"""

from __future__ import annotations

from . import validate

__all__ = ["probe", "connect", "abandon"]


def probe(scheduler: str, timeout: float = 6.0) -> None:
    """Check that something listens at a scheduler address, failing fast: a refused TCP
    connection answers at once, where Dask's client would retry until its timeout.

    Parameters
    ----------
    scheduler : str
        ``tcp://HOST:PORT`` (or ``tls://``, or ``HOST:PORT``).
    timeout : float
        Seconds to wait [s], in (0, 600].

    Raises
    ------
    ValueError
        If ``scheduler`` is not such an address.
    ConnectionError
        If nothing answers within ``timeout`` (the message names the address).
    """
    timeout = validate.positive("timeout", timeout, "s", hi=600.0)
    import socket
    from urllib.parse import urlsplit

    parts = urlsplit(scheduler if "://" in scheduler else f"tcp://{scheduler}")
    try:
        host, port = parts.hostname, parts.port
    except ValueError:
        host = port = None
    if parts.scheme not in ("tcp", "tls") or not host or port is None:
        raise ValueError(
            f"scheduler must be 'local', 'in-process' or an address tcp://HOST:PORT, got "
            f"{scheduler!r}"
        )
    try:
        socket.create_connection((host, port), timeout=timeout).close()
    except OSError as exc:
        raise ConnectionError(
            f"scheduler {scheduler!r} could not be reached within {timeout:g} s ({exc})"
        ) from None


def connect(scheduler: str, timeout: float = 6.0, workers: int | None = None):
    """A Dask client for a scheduler address (``tcp://HOST:PORT``), or an embedded
    ``LocalCluster`` for ``"local"``.

    Parameters
    ----------
    scheduler : str
        "local" or an address.
    timeout : float
        Seconds to wait for an existing scheduler [s], in (0, 600] (6 s by default, so that a
        command line gives up within 10 s, imports included).
    workers : int or None
        Worker processes of a LocalCluster (one thread each), in [1, 64]; None: one per core
        this process may use (at most 8).

    Returns
    -------
    distributed.Client

    Raises
    ------
    ConnectionError
        If the scheduler cannot be reached within ``timeout`` (the message names it).
    """
    import logging

    from distributed import Client, LocalCluster

    if scheduler == "local":
        import os

        if workers is None:
            workers = max(1, min(len(os.sched_getaffinity(0)), 8))
        workers = validate.integer("workers", workers, 1, 64)
        cluster = LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=":0",  # a free port: never a clash with a running dashboard
            silence_logs=logging.ERROR,
        )
        return Client(cluster)
    if workers is not None:
        raise ValueError("workers applies to scheduler='local' only (a cluster has its own)")
    timeout = validate.positive("timeout", timeout, "s", hi=600.0)
    probe(scheduler, timeout)
    try:
        return Client(scheduler, timeout=timeout)
    except (OSError, TimeoutError, ValueError) as exc:
        raise ConnectionError(
            f"scheduler {scheduler!r} could not be reached within {timeout:g} s ({exc})"
        ) from None


def abandon(client, futures, local: bool) -> None:
    """Stop a campaign at once: cancel its tasks and, on an embedded LocalCluster, terminate the
    worker processes (a graceful close waits for their running tasks to finish: seconds).

    Parameters
    ----------
    client : distributed.Client
        The campaign's client.
    futures : list
        Its submitted tasks (cancelled, so that a real cluster stops computing them).
    local : bool
        Whether ``client`` runs an embedded LocalCluster of :func:`connect` (its workers are
        terminated; a real cluster's workers are left running).
    """
    import logging

    # the closing connections would otherwise log CommClosedError tracebacks
    logging.getLogger("distributed").setLevel(logging.CRITICAL)
    try:
        client.cancel(futures, force=True)
    except Exception:  # noqa: BLE001 - already closing; nothing more to cancel
        pass
    if not local:
        return
    for nanny in list(getattr(client.cluster, "workers", {}).values()):
        proc = getattr(getattr(nanny, "process", None), "process", None)
        if proc is not None:
            try:
                proc.terminate()
            except Exception:  # noqa: BLE001 - the process has already gone
                pass
