"""The Dask client: a scheduler address, or a local cluster of worker processes."""

import sys

from . import runner


#: Seconds a client of a running scheduler waits for its first worker.
WAIT_FOR_WORKERS = 30.0


def connect(scheduler, workers):
    """A Client of `scheduler` (host:port or tcp://...), or of a new local
    cluster of `workers` single-threaded worker processes. Checks that every
    worker has `armc` on its PATH and says which do not."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler if "://" in scheduler else f"tcp://{scheduler}", timeout=30)
        # Workers started beside the scheduler may still be connecting.
        try:
            client.wait_for_workers(1, timeout=WAIT_FOR_WORKERS)
        except Exception:  # a timeout: reported below as a scheduler without workers
            pass
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    found = client.run(runner.armc_path)
    missing = [w for w, p in found.items() if p is None]
    if not found:
        client.close()
        sys.exit(f"armc_dask: the scheduler has no workers (waited {WAIT_FOR_WORKERS:g} s for one)")
    if missing:
        client.close()
        sys.exit("armc_dask: no `armc` on the PATH of worker(s) " + ", ".join(missing) +
                 ": start each worker with the directory of the armc binary (target/release) on its PATH, "
                 "e.g. PATH=$PWD/target/release:$PATH dask worker ADDR")
    return client
