"""Independent measurements of meshes for the segmentation tests (numpy only, no code of the
project): closed and manifold, connected parts, the voxels whose centres lie inside a mesh (ray
parity along the I rows), and the distance of vertices to a labelmap's voxel boundary."""
import numpy as np


def to_index(volume, points):
    """Physical (x, y, z) points to continuous (i, j, k) indices of the volume's grid."""
    direction = np.asarray(volume.direction, dtype=float)
    spacing = np.asarray(volume.spacing, dtype=float)
    origin = np.asarray(volume.origin, dtype=float)
    matrix = direction * spacing[None, :]
    return np.linalg.solve(matrix, (np.asarray(points, dtype=float) - origin).T).T


def manifold_report(vertices, faces):
    """dict(closed, manifold_edges, oriented, manifold_vertices, finite, euler, parts)."""
    faces = np.asarray(faces, dtype=np.int64)
    directed = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    undirected = np.sort(directed, axis=1)
    _, counts = np.unique(undirected, axis=0, return_counts=True)
    _, directed_counts = np.unique(directed, axis=0, return_counts=True)
    # Each vertex's faces must form one fan: the faces around it joined through shared edges.
    around = [[] for _ in range(len(vertices))]
    for f, face in enumerate(faces):
        for v in face:
            around[v].append(f)
    fans_ok = True
    for v, incident in enumerate(around):
        if not incident:
            continue
        edges_of = {}
        for f in incident:
            for w in faces[f]:
                if w != v:
                    edges_of.setdefault(w, []).append(f)
        parent = {f: f for f in incident}

        def find(x):
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x
        for pair in edges_of.values():
            for other in pair[1:]:
                parent[find(other)] = find(pair[0])
        if len({find(f) for f in incident}) != 1:
            fans_ok = False
            break
    used = np.unique(faces)
    edges = len(counts)
    return dict(closed=bool(np.all(counts == 2)), oriented=bool(np.all(directed_counts == 1)),
                manifold_vertices=fans_ok, finite=bool(np.isfinite(vertices).all()),
                euler=int(len(used) - edges + len(faces)), parts=connected_parts(len(vertices), faces))


def connected_parts(vertex_count, faces):
    parent = np.arange(vertex_count)

    def find(x):
        root = x
        while parent[root] != root:
            root = parent[root]
        while parent[x] != root:
            parent[x], x = root, parent[x]
        return root
    for a, b, c in faces:
        ra, rb, rc = find(a), find(b), find(c)
        parent[rb] = ra
        parent[find(rc)] = ra
    return len({find(v) for v in np.unique(faces)})


def inside_mask(volume, vertices, faces):
    """The (nz, ny, nx) mask of voxel centres inside the closed mesh: along each I row (j, k),
    slightly off the grid so that no row passes exactly through a vertex or an edge, the crossings
    with every triangle, and parity."""
    nz, ny, nx = volume.shape
    p = to_index(volume, vertices)[np.asarray(faces)]
    jitter = np.array([1.3e-6, 2.7e-6])
    mask = np.zeros((nz, ny, nx), dtype=bool)
    lo = np.ceil(p[:, :, 1:].min(axis=1) - jitter).astype(int)
    hi = np.floor(p[:, :, 1:].max(axis=1) - jitter).astype(int)
    crossings = {}
    for t in range(len(p)):
        a, b, c = p[t]
        for j in range(max(lo[t, 0], 0), min(hi[t, 0], ny - 1) + 1):
            for k in range(max(lo[t, 1], 0), min(hi[t, 1], nz - 1) + 1):
                y, z = j + jitter[0], k + jitter[1]
                # Barycentric coordinates of (y, z) in the triangle's projection onto (j, k).
                d = (b[1] - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (b[2] - a[2])
                if d == 0:
                    continue
                u = ((y - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (z - a[2])) / d
                v = ((b[1] - a[1]) * (z - a[2]) - (y - a[1]) * (b[2] - a[2])) / d
                if u >= 0 and v >= 0 and u + v <= 1:
                    crossings.setdefault((j, k), []).append(a[0] + u * (b[0] - a[0]) + v * (c[0] - a[0]))
    i = np.arange(nx)
    for (j, k), xs in crossings.items():
        xs = np.sort(xs)
        mask[k, j, :] = (np.searchsorted(xs, i) % 2) == 1
    return mask


def distance_to_voxel_boundary(volume, mask, vertices):
    """mm from each vertex to the nearest centre of a voxel face between a voxel of the mask and
    one outside it (the face centres lie on the half-integer index positions)."""
    index = to_index(volume, vertices)
    padded = np.pad(mask, 1)
    matrix = np.asarray(volume.direction, dtype=float) * np.asarray(volume.spacing, dtype=float)[None, :]
    best = np.full(len(vertices), np.inf)
    base = np.floor(index).astype(int)
    for axis in range(3):
        step = np.zeros(3, dtype=int)
        step[axis] = 1
        for offset in np.ndindex(3, 3, 3):
            cell = base + np.array(offset) - 1           # the voxel below the face along the axis
            other = cell + step
            ci, cj, ck = (cell + 1).T                    # indices into the padded mask (k, j, i)
            oi, oj, ok = (other + 1).T
            valid = ((cell >= -1) & (other <= np.array([mask.shape[2], mask.shape[1], mask.shape[0]]))).all(axis=1)
            ci, cj, ck, oi, oj, ok = (np.clip(x, 0, s - 1) for x, s in
                                      zip((ci, cj, ck, oi, oj, ok), (padded.shape[2], padded.shape[1], padded.shape[0]) * 2))
            boundary = valid & (padded[ck, cj, ci] != padded[ok, oj, oi])
            centre = cell + 0.5 * step
            distance = np.linalg.norm((centre - index) @ matrix.T, axis=1)
            best = np.where(boundary, np.minimum(best, distance), best)
    return best
