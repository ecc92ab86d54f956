"""Problems, options and results cross process boundaries: a process pool and a two-worker Dask
cluster return exactly what solve_many returns on one machine."""

import concurrent.futures

import numpy as np
import omnitraj as ot
import pytest
from generators import unit_square_problem


def problems():
    rng = np.random.default_rng(31)
    return [unit_square_problem(rng, 6, degree=(4, 10)) for _ in range(8)]


def same(a, b):
    """Equal results but for the wall time."""
    return a.to_dict() | {"solve_time": 0.0} == b.to_dict() | {"solve_time": 0.0}


def test_process_pool_returns_what_solve_many_returns():
    batch = problems()
    options = ot.Options(minima_per_constraint=3)
    expected = ot.solve_many(batch, options)
    with concurrent.futures.ProcessPoolExecutor(max_workers=2) as pool:
        got = list(pool.map(ot.solve, batch, [None] * len(batch), [options] * len(batch)))
    assert all(same(a, b) for a, b in zip(expected, got))


def test_dask_cluster_returns_what_solve_many_returns():
    distributed = pytest.importorskip("distributed")
    batch = problems()
    expected = ot.solve_many(batch)
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    with cluster, distributed.Client(cluster) as client:
        got = client.gather(client.map(ot.solve, batch, pure=False))
    assert len(got) == len(batch) and all(same(a, b) for a, b in zip(expected, got))
    assert sum(r.success for r in got) >= 6
