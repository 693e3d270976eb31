"""Stage 2: rest samples -> relational critical regions (occupancy, components, mixtures).

Per ordered type pair (LAMP Sec. 3.1, Def. 2):

1. **Occupancy** on a sparse grid: a cell's occupancy is the fraction of successful demos with a
   rest sample in it (each demo counted once per cell). Cells are keys in a hash table, never a
   dense 6-D array. Cell sizes: ``position_resolution`` metres, coarsened per axis to a quarter of
   the primary's extent (or the secondary's size): a can anywhere on a 0.9 m table is one slab,
   not 2,000 sparsely visited cells. Rotation cells are
   ``rotation_resolution`` in rotation-feature units.
2. **Critical cells**: occupancy >= ``cell_threshold`` and at least ``min_demos`` demos (for an
   object on fixed scenery, ``min_demos`` counts per component instead: see ``RegionConfig``).
3. **Connected components** of critical cells (cells touching in every coordinate, 3^d
   neighbourhood, same grasp channel) -- the paper labels a 2-D OpenCV image; the grid here is 6-
   to 10-D, so the same labelling is done on the sparse cell graph with SciPy.
4. Components visited by at least ``region_threshold`` of the successful demos become regions;
   each gets a **Gaussian mixture** (scikit-learn ``GaussianMixture``, component count by BIC up to
   ``max_mixture_components``) fitted to the component's samples, and a log-likelihood threshold
   (the ``membership_quantile`` of its own samples minus ``membership_slack``).

Regions of a pair are numbered 1.. in a deterministic order: by channel, then by the rounded
centroid of their samples.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from lamp_pddl.learn.objects import MOVABLE, ROBOT, STATIC, LearnerObject
from lamp_pddl.learn.samples import TypePair


@dataclass(frozen=True)
class RegionConfig:
    position_resolution: float = 0.02
    coarse_fraction: float = 0.25
    rotation_resolution: float = 0.25
    cell_threshold: float = 0.03
    min_demos: int = 3
    """Demos a region needs, however few were learned from: per cell (a density), except for an
    object resting on fixed scenery, where it counts per connected component (a mass). A
    demonstrator spreads its placements over a whole counter or table: 9 of 20 Cafe demos put
    the can on the 1.5 m counter, each at its own spot, and no quarter-counter cell saw 3 of them,
    so a per-cell count left no counter region at all. A robot part's dwell poses (reach poses
    relative to the base) are just as spread, but they are not relations worth a name (see
    ``robot_robot_threshold``), and a relation between two movable bodies is a precise one. From
    about 67 successful demos on, ``cell_threshold`` asks for 3 per cell anyway."""
    region_threshold: float = 0.05
    robot_static_threshold: float = 0.5
    """Region threshold for a robot part against static scenery (where the robot itself dwells)."""
    robot_robot_threshold: float = 0.3
    """Region threshold for a robot part against another (an arm pose relative to the base): only
    configurations the robot holds in many demos (tucked, carrying) are worth a name; the reach
    poses of single grasps and placements already come with their object relation, and naming
    each one splits every action that passes through it into variants."""
    holding_other_regions: bool = False
    """Learn gripper regions of channel 2 (an object's pose while the gripper holds *another* one)?
    Off by default: such a region is the held object's relation to that object seen through the
    gripper, already a relation of its own, and it multiplies the invented actions."""
    locality_margin: float = 0.03
    """A region of two bodies must lie within their bounding radii plus this (robot parts excepted)."""
    max_mixture_components: int = 4
    reg_covar: float = 1e-7
    """Variance floor in feature units: 0.3 mm in position, so a sampled placement rests within
    the support tolerance instead of floating or sinking by a few millimetres."""
    membership_quantile: float = 0.01
    membership_slack: float = 3.0
    max_fit_samples: int = 4000
    seed: int = 0


@dataclass(frozen=True, eq=False)
class Region:
    """One relational critical region: a Gaussian mixture over pair features, plus its grasp channel."""

    types: TypePair
    channel: int
    weights: np.ndarray
    means: np.ndarray
    covariances: np.ndarray
    threshold: float
    support: float
    """Fraction of successful demos that visit the region."""
    n_samples: int
    centroid: np.ndarray
    samples: np.ndarray
    """Up to 64 member features kept for free-volume tests and plots."""

    def log_likelihood(self, feats: np.ndarray) -> np.ndarray:
        return mixture_logpdf(feats, self.weights, self.means, self.covariances, self._cholesky)

    @cached_property
    def _cholesky(self) -> np.ndarray:
        """The covariances' Cholesky factors, once: a refiner classifies a state per candidate
        pose, and every call factored every region's covariances again (3% of a learned Cafe
        state's classification)."""
        return np.linalg.cholesky(self.covariances)

    def score(self, feats: np.ndarray) -> np.ndarray:
        """Log-likelihood above the membership threshold (member iff >= 0)."""
        return self.log_likelihood(feats) - self.threshold

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        comp = rng.choice(len(self.weights), size=n, p=self.weights / self.weights.sum())
        out = np.empty((n, self.means.shape[1]))
        for c in range(len(self.weights)):
            sel = comp == c
            if sel.any():
                out[sel] = rng.multivariate_normal(self.means[c], self.covariances[c], int(sel.sum()),
                                                   method="cholesky")
        return out


def mixture_logpdf(x: np.ndarray, weights: np.ndarray, means: np.ndarray, covs: np.ndarray,
                   chol: np.ndarray | None = None) -> np.ndarray:
    """Log density of a full-covariance Gaussian mixture, vectorised over rows of ``x``
    (``chol``: the covariances' Cholesky factors, if known)."""
    x = np.atleast_2d(x)
    d = x.shape[1]
    if chol is None:
        chol = np.linalg.cholesky(covs)
    logs = []
    for w, m, L in zip(weights, means, chol):
        z = np.linalg.solve(L, (x - m).T)
        maha = np.sum(z * z, axis=0)
        logdet = 2.0 * np.sum(np.log(np.diag(L)))
        logs.append(np.log(w) - 0.5 * (maha + logdet + d * np.log(2 * np.pi)))
    return np.logaddexp.reduce(np.stack(logs), axis=0)


def cell_sizes(primary: LearnerObject, secondary: LearnerObject, dim: int, cfg: RegionConfig) -> np.ndarray:
    """Cell edge per feature: positions coarsened per axis to ``coarse_fraction`` of the bodies' extent."""
    other = 2.0 * max(secondary.half_extents)
    sizes = np.full(dim, cfg.rotation_resolution)
    for i in range(3):
        sizes[i] = max(cfg.position_resolution, cfg.coarse_fraction * max(2.0 * primary.half_extents[i], other))
    return sizes


def _components(cells: np.ndarray) -> np.ndarray:
    """Connected-component label per cell (cells adjacent iff they differ by <= 1 in every coordinate)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from sklearn.neighbors import NearestNeighbors

    n = len(cells)
    if n == 1:
        return np.zeros(1, np.int64)
    nn = NearestNeighbors(radius=1.0, metric="chebyshev").fit(cells)
    graph = nn.radius_neighbors_graph(cells, mode="connectivity")
    _, labels = connected_components(coo_matrix(graph), directed=False)
    return labels


def _fit_mixture(x: np.ndarray, cfg: RegionConfig):
    """Mixture with the component count (1..max) of lowest BIC; never more components than distinct rows."""
    import warnings

    from sklearn.exceptions import ConvergenceWarning
    from sklearn.mixture import GaussianMixture

    distinct = len(np.unique(np.round(x, 9), axis=0))
    best, best_bic = None, np.inf
    for k in range(1, min(cfg.max_mixture_components, distinct) + 1):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            gm = GaussianMixture(k, covariance_type="full", reg_covar=cfg.reg_covar, random_state=cfg.seed,
                                 n_init=1, max_iter=200).fit(x)
        bic = gm.bic(x)
        if bic < best_bic - 1e-9:
            best, best_bic = gm, bic
    return best


def learn_regions(types: TypePair, primary: LearnerObject, secondary: LearnerObject, features: np.ndarray,
                  demos: np.ndarray, channels: np.ndarray, n_demos: int, cfg: RegionConfig = RegionConfig()
                  ) -> list[Region]:
    """Regions of one type pair from its rest samples (see the module docstring)."""
    if len(features) == 0 or n_demos == 0:
        return []
    sizes = cell_sizes(primary, secondary, features.shape[1], cfg)
    keys = np.floor(features / sizes + 0.5).astype(np.int64)  # cells centred on round values (0, +-1)
    keyed = np.concatenate([channels[:, None].astype(np.int64), keys], axis=1)
    cells, inverse = np.unique(keyed, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    visits = np.unique(np.stack([inverse, demos], axis=1), axis=0)
    counts = np.bincount(visits[:, 0], minlength=len(cells))
    placement = primary.role == STATIC and secondary.role == MOVABLE
    critical = counts / n_demos >= cfg.cell_threshold
    if not placement:
        critical &= counts >= cfg.min_demos
    regions: list[Region] = []
    threshold = cfg.region_threshold
    if primary.role == ROBOT and secondary.role == STATIC:
        threshold = cfg.robot_static_threshold
    elif primary.role == ROBOT and secondary.role == ROBOT:
        threshold = cfg.robot_robot_threshold
    reach = None
    if primary.role != ROBOT:
        reach = float(np.linalg.norm(primary.half_extents) + np.linalg.norm(secondary.half_extents)
                      + cfg.locality_margin)
    rng = np.random.default_rng(cfg.seed)
    if not cfg.holding_other_regions:
        critical &= cells[:, 0] != 2
    for channel in np.unique(cells[critical, 0]):
        idx = np.flatnonzero(critical & (cells[:, 0] == channel))
        labels = _components(cells[idx, 1:].astype(float))
        for lab in np.unique(labels):
            member_cells = idx[labels == lab]
            mask = np.isin(inverse, member_cells)
            visitors = len(np.unique(demos[mask]))
            support = visitors / n_demos
            x = features[mask]
            far = reach is not None and np.linalg.norm(x[:, :3].mean(axis=0)) > reach
            if support < threshold or visitors < cfg.min_demos or far:
                continue
            if len(x) > cfg.max_fit_samples:
                x = x[np.sort(rng.choice(len(x), cfg.max_fit_samples, replace=False))]
            gm = _fit_mixture(x, cfg)
            ll = mixture_logpdf(x, gm.weights_, gm.means_, gm.covariances_)
            thr = float(np.quantile(ll, cfg.membership_quantile) - cfg.membership_slack)
            keep = x[np.sort(rng.choice(len(x), min(64, len(x)), replace=False))]
            regions.append(Region(types, int(channel), gm.weights_.copy(), gm.means_.copy(),
                                  gm.covariances_.copy(), thr, float(support), int(mask.sum()),
                                  x.mean(axis=0), keep))
    regions.sort(key=lambda r: (r.channel, tuple(np.round(r.centroid, 3))))
    return regions
