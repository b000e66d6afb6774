# SPDX-License-Identifier: MIT
"""quatcalc on dask: blockwise() on chunked arrays, and a distributed.LocalCluster of two
worker processes rotating and composing 1e7 rotations, equal bit for bit to the same calls in
this process (compared through a SHA-256 digest of every block)."""
import hashlib
import pickle

import numpy as np
import pytest

import quatcalc as qc
from quatcalc import _runtime

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("distributed")
pytestmark = pytest.mark.skipif(_runtime.ext is None, reason="quatcalc._ext not built")

N = 10**7
CHUNK = N // 4


def normalized(b):
    return b / np.linalg.norm(b, axis=-1, keepdims=True)


def inputs(n, chunk):
    rs = da.random.RandomState(20261217)  # uniform: cheaper than normal, enough for the test
    Q = rs.uniform(-1, 1, size=(n, 4), chunks=(chunk, 4)).map_blocks(normalized, dtype=np.float64)
    P = rs.uniform(-1, 1, size=(n, 4), chunks=(chunk, 4)).map_blocks(normalized, dtype=np.float64)
    V = rs.uniform(-1, 1, size=(n, 3), chunks=(chunk, 3))
    return Q, P, V


def digest(b):
    return np.frombuffer(hashlib.sha256(np.ascontiguousarray(b).tobytes()).digest(),
                         dtype=np.uint8)[None, :]


def digests(x):
    nb = len(x.chunks[0])
    return x.map_blocks(digest, chunks=((1,) * nb, (32,)), dtype=np.uint8)


def test_blockwise_equals_the_whole_array_call():
    Q, P, V = inputs(1000, 128)
    q, p, v = (x.compute(scheduler="sync") for x in (Q, P, V))
    assert np.array_equal(qc.blockwise(qc.compose, Q, P).compute(), qc.compose(q, p))
    assert np.array_equal(qc.blockwise(qc.rotate, Q, V).compute(), qc.rotate(q, v))
    # broadcasting against a single element, several outputs, a predicate
    assert np.array_equal(qc.blockwise(qc.compose, Q, p[0]).compute(), qc.compose(q, p[0]))
    out, Jq, Jv = qc.blockwise(qc.boxplus_j, Q, V)
    assert np.array_equal(Jv.compute(), qc.boxplus_j(q, v)[2])
    assert qc.blockwise(qc.rotation_equal, Q, Q, 1e-12).compute().all()
    with pytest.raises(TypeError, match="not a quatcalc function"):
        qc.blockwise(np.add, Q, P)


def test_errors_come_back_from_a_block():
    Q, P, V = inputs(100, 10)
    bad = da.concatenate([Q[:50], da.zeros((50, 4), chunks=(10, 4))])
    with pytest.raises(qc.NotUnitError) as info:
        qc.blockwise(qc.logmap, bad).compute(scheduler="processes", num_workers=2)
    assert info.value.index == 0 and info.value.count == 10  # the first failing block
    assert pickle.loads(pickle.dumps(info.value)).index == 0


def test_local_cluster_of_two_processes_is_bit_for_bit_one_process():
    Q, P, V = inputs(N, CHUNK)
    C = qc.blockwise(qc.compose, Q, P)
    W = qc.blockwise(qc.rotate, Q, V)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, memory_limit="4GiB") as cluster, \
            distributed.Client(cluster) as client:
        got_c, got_w = client.compute([digests(C), digests(W)], sync=True)
    # the same blocks in this process, one quatcalc call per block
    want_c, want_w = [], []
    for i in range(N // CHUNK):
        q, p, v = (x.blocks[i].compute(scheduler="sync") for x in (Q, P, V))
        want_c.append(digest(qc.compose(q, p)))
        want_w.append(digest(qc.rotate(q, v)))
    assert np.array_equal(got_c, np.concatenate(want_c))
    assert np.array_equal(got_w, np.concatenate(want_w))
