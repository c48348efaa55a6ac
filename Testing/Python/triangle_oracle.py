"""An independent self-intersection oracle for the tests (numpy only, no code of the project).

Two triangles that share no vertex intersect when an edge of one meets the other (segment-
triangle tests, Moller-Trumbore, both ways, boundaries included, so touching counts); coplanar
overlaps are not counted. The project's count is the other way round (coplanar overlaps with some
area count, touching within rounding does not), so the two differ only on exactly touching or
coplanar configurations; a valid segmentation has neither count above zero."""
import numpy as np


def _segments_cross_triangles(p0, p1, a, b, c, eps=1e-12):
    d = p1 - p0
    e1, e2 = b - a, c - a
    h = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(det) > eps
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = p0 - a
    u = inv * np.einsum("ij,ij->i", s, h)
    q = np.cross(s, e1)
    v = inv * np.einsum("ij,ij->i", d, q)
    t = inv * np.einsum("ij,ij->i", e2, q)
    return ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0) & (t <= 1)


def intersecting_pairs(vertices, faces, candidates=None):
    """Pairs (f, g), f < g, of faces sharing no vertex that intersect. `candidates`: faces to test
    against all (default all)."""
    tri = vertices[faces]
    lo, hi = tri.min(1), tri.max(1)
    n = len(faces)
    rows = np.arange(n) if candidates is None else np.asarray(candidates)
    # Rows in order of their boxes' lower x, so that a chunk's partners lie in a narrow band of
    # the faces sorted the same way (all faces whose box starts before the chunk's ends).
    rows = rows[np.argsort(lo[rows, 0], kind="stable")]
    by_x = np.argsort(lo[:, 0], kind="stable")
    sorted_lo_x = lo[by_x, 0]
    pairs = []
    for start in range(0, len(rows), 256):
        f = rows[start:start + 256]
        band = by_x[:np.searchsorted(sorted_lo_x, hi[f, 0].max(), side="right")]
        band = band[hi[band, 0] >= lo[f, 0].min()]
        overlap = np.all((lo[f, None, :] <= hi[None, band, :]) & (lo[None, band, :] <= hi[f, None, :]), axis=2)
        fi, gi = np.nonzero(overlap)
        fi, gi = f[fi], band[gi]
        keep = fi != gi
        fi, gi = fi[keep], gi[keep]
        shared = (faces[fi][:, :, None] == faces[gi][:, None, :]).any(axis=(1, 2))
        fi, gi = fi[~shared], gi[~shared]
        hit = np.zeros(len(fi), dtype=bool)
        for first, second in ((fi, gi), (gi, fi)):
            for e in range(3):
                p0 = vertices[faces[first, e]]
                p1 = vertices[faces[first, (e + 1) % 3]]
                a, b, c = (vertices[faces[second, k]] for k in range(3))
                hit |= _segments_cross_triangles(p0, p1, a, b, c)
        pairs.extend(zip(np.minimum(fi[hit], gi[hit]), np.maximum(fi[hit], gi[hit])))
    return sorted(set(pairs))
