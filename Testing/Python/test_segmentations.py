"""Segmentations in and out (docs/scripting-api.md): labelmaps to valid meshes and back, and the
comparison of two segmentations. Validity, Dice and distances are measured by independent code
(independent_geometry.py, triangle_oracle.py), on the real MRI's atlas and on synthetic labelmaps
of the cases automatic segmentations bring (several parts, holes, one voxel thin, 5 mm slices, an
oblique grid, the volume's border)."""
import os
import pathlib

import numpy as np
import pytest

import meshseg
from independent_geometry import distance_to_voxel_boundary, inside_mask, manifold_report, to_index
from triangle_oracle import intersecting_pairs

ATLAS = pathlib.Path(os.environ["MESHSEG_SHARED_DATA"]) / "inia19-NeuroMaps.nii.gz"

# Labels of the shared atlas of different shapes and sizes (0.5 mm voxels): the largest
# structures (4.3 and 2.6 cm^3), compact, elongated and irregular ones, a thin flat slab (180),
# a small compact one (497).
ATLAS_LABELS = [55, 2, 54, 1001, 196, 58, 45, 180, 497, 215, 98, 82]


def assert_valid(mesh):
    vertices, faces = mesh.vertices, mesh.faces
    report = manifold_report(vertices, faces)
    assert report["finite"] and report["closed"] and report["oriented"] and report["manifold_vertices"], report
    assert intersecting_pairs(vertices, faces) == []
    return report


def dice(a, b):
    return 2.0 * np.logical_and(a, b).sum() / (a.sum() + b.sum())


@pytest.fixture(scope="module")
def atlas():
    scene = meshseg.Scene()
    return scene, scene.add_volume_from_file(str(ATLAS))


def test_every_atlas_structure_goes_to_a_valid_mesh_and_back(atlas):
    scene, labels = atlas
    array = labels.array
    spacing = min(labels.spacing)
    for label in ATLAS_LABELS:
        truth = array == label
        mesh = meshseg.labelmap.to_mesh(labels, label)
        assert_valid(mesh)
        assert mesh.n_faces <= 20000
        back = inside_mask(labels, mesh.vertices, mesh.faces)
        assert dice(back, truth) >= 0.97, label
        distances = distance_to_voxel_boundary(labels, truth, mesh.vertices)
        assert distances.mean() <= 0.5 * spacing, (label, distances.mean())
        # The project's own rasteriser agrees with the independent one.
        ours = meshseg.labelmap.from_meshes([mesh], labels).array != 0
        assert dice(ours, back) >= 0.999, label


def test_several_labels_in_one_labelmap_come_back_in_one_labelmap(atlas):
    scene, labels = atlas
    meshes = [meshseg.labelmap.to_mesh(labels, label) for label in (98, 82, 215)]
    multi = meshseg.labelmap.from_meshes(meshes, labels, values=[98, 82, 215])
    assert multi.component_type == "unsigned_char"
    got = multi.array
    for label in (98, 82, 215):
        assert dice(got == label, labels.array == label) >= 0.97


def ball(shape, centre, radius):
    k, j, i = np.indices(shape)
    return (i - centre[0]) ** 2 + (j - centre[1]) ** 2 + (k - centre[2]) ** 2 <= radius ** 2


def test_parts_holes_and_thin_structures_stay_closed_and_separate():
    scene = meshseg.Scene()
    shape = (40, 48, 56)
    labels = np.zeros(shape, dtype=np.uint8)
    labels[ball(shape, (14, 20, 20), 7)] = 1
    labels[ball(shape, (40, 20, 20), 7)] = 1                  # a second part of label 1
    k, j, i = np.indices(shape)
    ring = np.hypot(i - 28, j - 30)
    labels[(np.abs(ring - 10) <= 3) & (np.abs(k - 30) <= 2)] = 2  # a torus: a hole through it
    labels[5:35, 40:44, 5] = 3                                # a plate one voxel thin
    labels[36, 2:45, 50] = 4                                  # a line one voxel thin
    volume = scene.add_volume_from_array(labels, spacing=(0.8, 0.8, 0.8), name="cases")
    meshes = meshseg.labelmap.to_meshes(volume)
    assert sorted(meshes) == [1, 2, 3, 4]
    euler = {}
    for label, mesh in meshes.items():
        report = assert_valid(mesh)
        euler[label] = (report["parts"], report["euler"])
        back = inside_mask(volume, mesh.vertices, mesh.faces)
        assert dice(back, labels == label) >= 0.95, label
    assert euler[1] == (2, 4)   # two spheres
    assert euler[2] == (1, 0)   # a torus
    assert euler[3] == (1, 2) and euler[4] == (1, 2)


def test_anisotropic_oblique_grid_and_the_volume_border():
    scene = meshseg.Scene()
    shape = (12, 40, 40)                                      # 5 mm slices
    labels = np.zeros(shape, dtype=np.int16)
    k, j, i = np.indices(shape)
    labels[((i - 20) ** 2 + (j - 20) ** 2 <= 64) & (k >= 0) & (k <= 7)] = 7   # touches the first slice
    labels[:, :5, :] = 9                                      # touches three faces of the volume
    angle = np.radians(30)
    direction = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])
    volume = scene.add_volume_from_array(labels, spacing=(0.5, 0.5, 5.0), origin=(10, -20, 5),
                                         direction=direction, name="oblique")
    for label in (7, 9):
        mesh = meshseg.labelmap.to_mesh(volume, label)
        assert_valid(mesh)
        truth = labels == label
        assert dice(inside_mask(volume, mesh.vertices, mesh.faces), truth) >= 0.95
        # In the labelmap's physical space: within half a voxel of the label's voxels' box, and the
        # smoothing's constraint (0.3 voxel along each index axis) beyond.
        index = to_index(volume, mesh.vertices)
        kk, jj, ii = np.nonzero(truth)
        lower = np.array([ii.min(), jj.min(), kk.min()]) - 0.8 - 1e-9
        upper = np.array([ii.max(), jj.max(), kk.max()]) + 0.8 + 1e-9
        assert (index >= lower).all() and (index <= upper).all()
        # Closed at the border: the surface reaches the volume's border face there (-0.5, within
        # the constraint).
        lowest = index[:, 2].min() if label == 7 else index[:, 1].min()
        assert -0.8 - 1e-9 <= lowest <= -0.2, (label, lowest)


def test_the_target_size_is_met_and_bad_arguments_are_refused():
    scene = meshseg.Scene()
    shape = (64, 64, 64)
    volume = scene.add_volume_from_array(ball(shape, (32, 32, 32), 26).astype(np.uint8), name="big")
    full = meshseg.labelmap.to_mesh(volume, 1, target_faces=0)
    small = meshseg.labelmap.to_mesh(volume, 1, target_faces=4000)
    assert full.n_faces > 4000 >= small.n_faces > 1000
    assert_valid(small)
    coarse = meshseg.labelmap.to_mesh(volume, 1, target_edge_mm=3.0)
    edges = np.linalg.norm(coarse.vertices[coarse.faces] - coarse.vertices[np.roll(coarse.faces, 1, axis=1)], axis=2)
    assert 1.5 < edges.mean() < 4.5
    assert_valid(coarse)
    with pytest.raises(ValueError, match="label 5"):
        meshseg.labelmap.to_mesh(volume, 5)
    for bad in (dict(target_faces=-1), dict(smoothing_iterations=-2), dict(target_edge_mm=float("nan"))):
        with pytest.raises(ValueError):
            meshseg.labelmap.to_mesh(volume, 1, **bad)
    empty = scene.add_volume_from_array(np.zeros((4, 4, 4)), name="empty")
    with pytest.raises(ValueError, match="no label"):
        meshseg.labelmap.to_meshes(empty)
    with pytest.raises(ValueError):
        scene.add_volume_from_array(np.full((4, 4, 4), np.nan))
    nodes = len(scene)
    with pytest.raises(ValueError):
        meshseg.labelmap.from_meshes([full], volume, values=[1, 2])
    assert len(scene) == nodes


def test_a_labelmap_replaces_the_active_mesh_in_one_undo_step():
    scene = meshseg.Scene()
    shape = (30, 30, 30)
    volume = scene.add_volume_from_array(ball(shape, (15, 15, 15), 8).astype(np.uint8) * 3, name="seg")
    sphere = scene.add_icosphere(center=(15, 15, 15), radius=5, subdivisions=3)
    logic = meshseg.Logic(scene)
    logic.set_active(sphere, volume)
    before = sphere.vertices.copy()
    history = logic.history()
    with pytest.raises(ValueError):
        logic.set_mesh_from_labelmap(volume, 1)               # no voxel of label 1
    assert logic.history() == history and np.array_equal(sphere.vertices, before)
    label = logic.set_mesh_from_labelmap(volume, 3)
    assert "label 3" in label and logic.history() == history + [label]
    assert_valid(sphere)
    assert dice(inside_mask(volume, sphere.vertices, sphere.faces), volume.array == 3) >= 0.97
    logic.undo()
    assert np.array_equal(sphere.vertices, before)


def icosphere(scene, centre, radius):
    return scene.add_icosphere(center=centre, radius=radius, subdivisions=5)


def test_compare_measures_known_distances():
    scene = meshseg.Scene()
    inner, outer = icosphere(scene, (0, 0, 0), 10), icosphere(scene, (0, 0, 0), 12)
    c = meshseg.metrics.compare(inner, outer, tolerance=1.0)
    for key in ("mean_a_to_b", "mean_b_to_a", "assd", "hausdorff", "hd95"):
        assert c[key] == pytest.approx(2.0, abs=0.03), key
    assert c["normal_deviation_deg"] < 0.5
    assert c["surface_dice"] == 0.0
    assert meshseg.metrics.compare(inner, outer, tolerance=2.5)["surface_dice"] == 1.0
    assert c["volume_a"] == pytest.approx(4 / 3 * np.pi * 1000, rel=0.005)
    assert c["volume_difference"] == pytest.approx(1.728 - 1.0, rel=0.01)
    assert c["dice"] == pytest.approx(2 * 1000 / (1000 + 1728), abs=0.005)
    shifted = icosphere(scene, (3, 0, 0), 10)
    s = meshseg.metrics.compare(inner, shifted)
    assert s["hausdorff"] == pytest.approx(3.0, abs=0.03)
    same = meshseg.metrics.compare(inner, inner, tolerance=0.0)
    assert same["hausdorff"] < 1e-9 and same["surface_dice"] == 1.0 and same["dice"] == 1.0
    with pytest.raises(ValueError):
        meshseg.metrics.compare(inner, scene.add_volume_from_array(np.ones((3, 3, 3))))


def cube(angle_degrees=0.0, scale=1.0):
    """A 10 mm cube of 12 triangles, turned about z."""
    corners = scale * np.array([[x, y, z] for x in (-5, 5) for y in (-5, 5) for z in (-5, 5)], dtype=float)
    a = np.radians(angle_degrees)
    rotation = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    faces = [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
    return corners @ rotation.T, np.array(faces)


def write_obj(path, vertices, faces):
    with open(path, "w") as out:
        for p in vertices:
            out.write("v %.17g %.17g %.17g\n" % tuple(p))
        for f in faces:
            out.write("f %d %d %d\n" % tuple(np.asarray(f) + 1))


def closest_point_on_triangle(p, a, b, c):
    """Ericson, Real-Time Collision Detection, 5.1.5."""
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = ab @ ap, ac @ ap
    if d1 <= 0 and d2 <= 0:
        return a
    bp = p - b
    d3, d4 = ab @ bp, ac @ bp
    if d3 >= 0 and d4 <= d3:
        return b
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        return a + d1 / (d1 - d3) * ab
    cp = p - c
    d5, d6 = ab @ cp, ac @ cp
    if d6 >= 0 and d5 <= d6:
        return c
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        return a + d2 / (d2 - d6) * ac
    va = d3 * d6 - d5 * d4
    if va <= 0 and d4 - d3 >= 0 and d5 - d6 >= 0:
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b)
    return a + ab * vb / (va + vb + vc) + ac * vc / (va + vb + vc)


def normal_deviation_by_brute_force(first, second, per_edge):
    """The area-weighted mean, both ways, of the angle between a sample's face normal and the
    normals of the other mesh's triangles nearest to it (the smallest when several are), sampled
    at the centroids of per_edge^2 equal sub-triangles of every face."""
    def normals(vertices, faces):
        n = np.cross(vertices[faces[:, 1]] - vertices[faces[:, 0]], vertices[faces[:, 2]] - vertices[faces[:, 0]])
        return n / np.linalg.norm(n, axis=1)[:, None]
    total = weight = 0.0
    for (va, fa), (vb, fb) in ((first, second), (second, first)):
        na, nb = normals(va, fa), normals(vb, fb)
        k = per_edge
        bary = [((i + 1 / 3) / k, (j + 1 / 3) / k) for i in range(k) for j in range(k - i)]
        bary += [((i + 2 / 3) / k, (j + 2 / 3) / k) for i in range(k) for j in range(k - i - 1)]
        for f, face in enumerate(fa):
            a, b, c = va[face]
            for u, v in bary:
                p = a + u * (b - a) + v * (c - a)
                d = np.array([np.linalg.norm(p - closest_point_on_triangle(p, *vb[g])) for g in fb])
                nearest = np.nonzero(d <= d.min() + 1e-9)[0]
                total += np.degrees(np.arccos(np.clip(nb[nearest] @ na[f], -1, 1))).min()
                weight += 1
    return total / weight


def test_compare_measures_the_normals_of_a_cube(tmp_path):
    scene = meshseg.Scene()
    meshes = {}
    for name, (angle, scale) in dict(cube=(0, 1), larger=(0, 1.05), turned=(2, 1)).items():
        write_obj(tmp_path / (name + ".obj"), *cube(angle, scale))
        meshes[name] = scene.add_mesh_from_file(str(tmp_path / (name + ".obj")))
    assert_valid(meshes["cube"])
    # A larger cube has the same normals everywhere, also where the nearest point is an edge.
    assert meshseg.metrics.compare(meshes["cube"], meshes["larger"])["normal_deviation_deg"] < 1e-6
    # A cube turned by 2 degrees about z: its sides turn by 2 degrees, top and bottom not, and near
    # the vertical edges the nearest face is the neighbouring side (the sampling of 16 per mm^2
    # cuts each 50 mm^2 triangle into 29^2).
    expected = normal_deviation_by_brute_force(cube(0), cube(2), 29)
    assert 4 / 6 * 2.0 < expected
    assert meshseg.metrics.compare(meshes["cube"], meshes["turned"])["normal_deviation_deg"] == \
        pytest.approx(expected, abs=0.01)


def test_compare_labelmaps_of_one_grid():
    scene = meshseg.Scene()
    shape = (30, 30, 30)
    a, b = ball(shape, (15, 15, 15), 8), ball(shape, (17, 15, 15), 8)
    first = scene.add_volume_from_array(a.astype(np.uint8), spacing=(0.5, 0.5, 0.5))
    second = scene.add_volume_from_array(b.astype(np.uint8) * 4, spacing=(0.5, 0.5, 0.5))
    c = meshseg.metrics.compare(first, second)
    assert c["dice"] == pytest.approx(dice(a, b))
    assert c["volume_a"] == pytest.approx(a.sum() * 0.125)
    assert c["hausdorff"] == pytest.approx(1.0, abs=0.26)       # the shift, within half a voxel
    other = scene.add_volume_from_array(a.astype(np.uint8), spacing=(0.6, 0.5, 0.5))
    with pytest.raises(ValueError, match="grid"):
        meshseg.metrics.compare(first, other)
