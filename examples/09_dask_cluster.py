"""Solves a batch of problems on a Dask cluster and checks the results against solve_many.

    pip install 'omnitraj[dask]'
    python examples/09_dask_cluster.py [--workers N] [--problems M]

omnitraj's data classes pickle, so a process pool, Dask or Ray can ship problems to workers and
results back. Here a LocalCluster of worker processes stands in for a real cluster: to use one,
pass its scheduler's address to Client instead. On one machine, solve_many (C++ threads, no
pickling) is the faster choice; a cluster pays off when one machine's cores are not enough.
"""

import argparse
import time

import numpy as np
import omnitraj
from dask.distributed import Client, LocalCluster


def batch(count, seed=2026):
    """Paper-like problems from (0, 0) to (1, 1): six random obstacles each, degrees 4 to 9."""
    rng = np.random.default_rng(seed)
    problems = []
    while len(problems) < count:
        centres = rng.uniform(0.1, 0.9, size=(6, 2))
        radii = rng.uniform(0.03, 0.1, size=6)
        if np.all(np.hypot(*centres.T) > radii + 0.01) and np.all(np.hypot(*(centres - 1).T) > radii + 0.01):
            problems.append(omnitraj.Problem(goal=(1, 1), tf=3.0, obstacles=np.c_[centres, radii], vmax=1.0, amax=1.5,
                                             degree=int(rng.integers(4, 10))))
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--problems", type=int, default=24)
    args = parser.parse_args()
    problems = batch(args.problems)

    started = time.perf_counter()
    local = omnitraj.solve_many(problems)
    local_seconds = time.perf_counter() - started

    with LocalCluster(n_workers=args.workers, threads_per_worker=1, dashboard_address=None) as cluster, Client(cluster) as client:
        started = time.perf_counter()
        futures = client.map(omnitraj.solve, problems, pure=False)
        remote = client.gather(futures)
        cluster_seconds = time.perf_counter() - started

    same = [a.to_dict() | {"solve_time": 0} == b.to_dict() | {"solve_time": 0} for a, b in zip(local, remote)]
    print(f"{len(problems)} problems: solve_many {local_seconds:.2f} s, Dask ({args.workers} workers) {cluster_seconds:.2f} s")
    print(f"solved: {sum(r.success for r in remote)}/{len(remote)}; identical to solve_many: {sum(same)}/{len(same)}")
    return 0 if all(same) else 1


if __name__ == "__main__":
    raise SystemExit(main())
