"""Room ranking: greedy packing of the region's samples on bitsets, as a pass per probe would."""
import numpy as np

from lamp_pddl.solve.room import room_counts


def _room_naive(probes, occupied, candidates, clear, tall):
    """The packing as first written: one numpy pass per probe."""
    def apart(p, q):
        return (np.linalg.norm(p[:, :2] - q[None, :2], axis=1) >= clear) | (np.abs(p[:, 2] - q[2]) >= tall)

    base_free = np.ones(len(probes), dtype=bool)
    for o in occupied:
        base_free &= apart(probes, o)
    out = []
    for c in candidates:
        free, count = base_free & apart(probes, c), 0
        for i in np.flatnonzero(free):
            if free[i]:
                count += 1
                free &= apart(probes, probes[i])
        out.append(count)
    return out


def test_room_counts_pack_probes_in_order_as_one_pass_per_probe_does():
    rng = np.random.default_rng(3)
    for n_probes, n_occ in ((192, 0), (192, 5), (70, 2), (1, 0), (9, 40)):
        probes = rng.uniform(-0.3, 0.3, (n_probes, 3)) * (1, 1, 0.1)
        occupied = rng.uniform(-0.3, 0.3, (n_occ, 3)) * (1, 1, 0.1)
        cands = rng.uniform(-0.3, 0.3, (50, 3)) * (1, 1, 0.1)
        got = room_counts(probes, occupied, cands, 0.066, 0.02)
        assert got == _room_naive(probes, occupied, cands, 0.066, 0.02)
        assert max(got) > 1 or n_probes < 2 or n_occ > 10
    assert room_counts(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((2, 3)), 0.1, 0.1) == [0, 0]
