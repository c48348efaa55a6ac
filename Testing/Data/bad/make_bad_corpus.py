#!/usr/bin/env python3
"""The bad-input corpus: broken and hostile meshes, volumes, scene files and operation lists.

    make_bad_corpus.py OUT_DIR

writes OUT_DIR/<kind>/<case>.<ext> and OUT_DIR/MANIFEST.json, {"<kind>/<file>": expected}, where
expected is the documented outcome: "DataError" (content that is not valid), "OSError" (a file
that cannot be read), "ValueError" (an invalid operation), or "warning: <text>" (read, with that
warning in the reader's report). Files that would be large (absurd but honest sizes) are
generated, never stored; Testing/Python/test_bad_corpus.py generates the whole corpus into a
temporary folder. The script uses only the standard library, so that what it writes does not
depend on the code under test.
"""
import gzip
import json
import struct
import sys
from pathlib import Path

TETRA_V = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
TETRA_F = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"


def obj_cases():
    yield "empty.obj", "", "DataError"
    yield "garbage.obj", "\x00\xff\x10garbage\n" * 20, "DataError"
    yield "vertices_only.obj", TETRA_V, "DataError"
    yield "nan_coordinate.obj", TETRA_V.replace("v 1 0 0", "v nan 0 0") + TETRA_F, "DataError"
    yield "inf_coordinate.obj", TETRA_V.replace("v 1 0 0", "v 1 inf 0") + TETRA_F, "DataError"
    yield "huge_coordinate.obj", TETRA_V.replace("v 1 0 0", "v 1e999 0 0") + TETRA_F, "DataError"
    yield "index_out_of_range.obj", TETRA_V + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 99\n", "DataError"
    yield "index_zero.obj", TETRA_V + "f 0 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n", "DataError"
    yield "index_not_a_number.obj", TETRA_V + "f 1 3 x\nf 1 2 4\nf 1 4 3\nf 2 3 4\n", "DataError"
    yield "index_huge.obj", TETRA_V + "f 1 3 99999999999999999999\n" + TETRA_F, "DataError"
    yield "duplicate_face.obj", TETRA_V + TETRA_F + "f 2 3 4\n", "DataError"
    yield "non_manifold_edge.obj", TETRA_V + "v 1 1 1\n" + TETRA_F + "f 2 3 5\n", "DataError"
    yield "inconsistent_orientation.obj", TETRA_V + "f 1 2 3\nf 1 2 4\nf 1 4 3\nf 2 3 4\n", "DataError"
    yield "degenerate_face.obj", TETRA_V + TETRA_F + "f 1 1 2\n", "warning: with a repeated vertex were dropped"
    yield "open.obj", TETRA_V + "f 1 3 2\nf 1 2 4\nf 1 4 3\n", "warning: the mesh is open"
    second = "".join(f"v {5 + x} {y} {z}\n" for x, y, z in ((0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)))
    yield "two_components.obj", TETRA_V + second + TETRA_F + TETRA_F.replace("1", "5").replace("2", "6").replace(
        "3", "7").replace("4", "8"), "accepted"
    yield "unused_vertex.obj", TETRA_V + "v 9 9 9\n" + TETRA_F, "warning: used by no triangle were dropped"


def off_cases():
    tetra = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
    yield "empty.off", "", "DataError"
    yield "no_counts.off", "OFF\n", "DataError"
    yield "shorter_than_declared.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n", "DataError"
    yield "absurd_counts.off", "OFF\n1000000000000 1000000000000 0\n0 0 0\n", "DataError"
    yield "negative_counts.off", "OFF\n-4 -4 0\n" + tetra, "DataError"
    yield "index_out_of_range.off", "OFF\n4 4 0\n" + tetra.replace("3 1 2 3", "3 1 2 7"), "DataError"
    yield "negative_index.off", "OFF\n4 4 0\n" + tetra.replace("3 1 2 3", "3 1 2 -1"), "DataError"
    yield "nan_coordinate.off", "OFF\n4 4 0\n" + tetra.replace("1 0 0", "nan 0 0", 1), "DataError"
    yield "polygon_of_two.off", "OFF\n4 4 0\n" + tetra.replace("3 1 2 3", "2 1 2"), "DataError"
    yield "polygon_huge.off", "OFF\n4 4 0\n" + tetra.replace("3 1 2 3", "1000000000 1 2 3"), "DataError"


def ply_header(vertices, faces, fmt="ascii"):
    return (f"ply\nformat {fmt} 1.0\nelement vertex {vertices}\nproperty float x\nproperty float y\n"
            f"property float z\nelement face {faces}\nproperty list uchar int vertex_indices\nend_header\n")


def ply_cases():
    body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
    yield "empty.ply", "", "DataError"
    yield "garbage_header.ply", "ply\nformat what 9\nend_header\n", "DataError"
    yield "no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 4\n", "DataError"
    yield "shorter_than_declared.ply", ply_header(4, 4) + "0 0 0\n1 0 0\n", "DataError"
    yield "absurd_counts.ply", ply_header(10**12, 10**12) + body, "DataError"
    yield "absurd_counts_binary.ply", ply_header(10**12, 10**12, "binary_little_endian").encode() + b"\0" * 64, \
        "DataError"
    yield "truncated_binary.ply", ply_header(4, 4, "binary_little_endian").encode() + struct.pack("<3f", 0, 0, 0), \
        "DataError"
    yield "index_out_of_range.ply", ply_header(4, 4) + body.replace("3 1 2 3", "3 1 2 9"), "DataError"
    yield "nan_coordinate.ply", ply_header(4, 4) + body.replace("1 0 0", "nan 0 0", 1), "DataError"


def stl_cases():
    tri = struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)
    yield "empty.stl", b"", "DataError"
    yield "header_only.stl", b"\0" * 80, "DataError"
    yield "count_beyond_data.stl", b"\0" * 80 + struct.pack("<I", 4_000_000_000) + tri, "DataError"
    yield "garbage_binary.stl", bytes((i * 7919 + 13) % 256 for i in range(3000)), "DataError"
    yield "ascii_truncated.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "DataError"
    yield "ascii_nan.stl", ("solid x\n" + "".join(
        f"facet normal 0 0 1\nouter loop\nvertex {a}\nvertex {b}\nvertex {c}\nendloop\nendfacet\n"
        for a, b, c in (("nan 0 0", "1 0 0", "0 1 0"), ("0 0 0", "0 0 1", "1 0 0"))) + "endsolid x\n"), "DataError"
    yield "single_triangle.stl", b"\0" * 80 + struct.pack("<I", 1) + tri, "warning: the mesh is open"


def vtk_cases():
    head = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
    yield "empty.vtk", "", "DataError"
    yield "garbage_header.vtk", "# vtk DataFile Version 3.0\nx\nNEITHER\nDATASET\n", "DataError"
    yield "not_polydata.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n", \
        "DataError"
    yield "absurd_point_count.vtk", head + "POINTS 1000000000 float\n0 0 0\n", "DataError"
    yield "absurd_point_count_binary.vtk", head.replace("ASCII", "BINARY") + "POINTS 1000000000 float\n" + "\0" * 12, \
        "DataError"
    yield "shorter_than_declared.vtk", head + "POINTS 3 float\n0 0 0 1 0 0\nPOLYGONS 1 4\n3 0 1 2\n", "DataError"
    yield "absurd_polygon_count.vtk", head + "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 1000000000 4000000000\n" \
        "3 0 2 1\n", "DataError"
    yield "absurd_polygon_count_binary.vtk", head.replace("ASCII", "BINARY") + "POINTS 4 float\n" + "\0" * 48 + \
        "\nPOLYGONS 2000000000 8000000000\n" + "\0" * 16, "DataError"
    yield "absurd_line_count_after_point_data.vtk", head + "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n" \
        "POLYGONS 4 16\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\nLINES 1000000000 3000000000\n2 0 1\n", "DataError"
    yield "index_out_of_range.vtk", head + "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 4 16\n3 0 2 1\n" \
        "3 0 1 3\n3 0 3 2\n3 1 2 9\n", "DataError"
    yield "nan_coordinate.vtk", head + "POINTS 4 float\n0 0 0 nan 0 0 0 1 0 0 0 1\nPOLYGONS 4 16\n3 0 2 1\n" \
        "3 0 1 3\n3 0 3 2\n3 1 2 3\n", "DataError"
    yield "no_polygons.vtk", head + "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n", "DataError"


def vtp_cases():
    def vtp(points, polys, coords, connectivity, offsets):
        return ("<?xml version='1.0'?><VTKFile type='PolyData' version='0.1'><PolyData>"
                f"<Piece NumberOfPoints='{points}' NumberOfPolys='{polys}'><Points>"
                f"<DataArray type='Float32' NumberOfComponents='3' format='ascii'>{coords}</DataArray></Points>"
                f"<Polys><DataArray type='Int64' Name='connectivity' format='ascii'>{connectivity}</DataArray>"
                f"<DataArray type='Int64' Name='offsets' format='ascii'>{offsets}</DataArray></Polys>"
                "</Piece></PolyData></VTKFile>")
    coords = "0 0 0 1 0 0 0 1 0 0 0 1"
    connectivity = "0 2 1 0 1 3 0 3 2 1 2 3"
    yield "empty.vtp", "", "DataError"
    yield "truncated.vtp", "<VTKFile type='PolyData'><PolyData><Piece NumberOfPoints='3'>", "DataError"
    yield "not_polydata.vtp", "<VTKFile type='ImageData'><ImageData/></VTKFile>", "DataError"
    yield "absurd_point_count.vtp", vtp(10**9, 1, "0 0 0", "0 0 0", "3"), "DataError"
    yield "absurd_point_count_appended.vtp", (
        "<?xml version='1.0'?><VTKFile type='PolyData' version='0.1' header_type='UInt64'><PolyData>"
        "<Piece NumberOfPoints='1000000000' NumberOfPolys='0'><Points><DataArray type='Float32' "
        "NumberOfComponents='3' format='appended' offset='0'/></Points></Piece></PolyData>"
        "<AppendedData encoding='raw'>_" + "\0" * 16 + "</AppendedData></VTKFile>"), "DataError"
    yield "index_out_of_range.vtp", vtp(4, 4, coords, connectivity.replace("1 2 3", "1 2 9"), "3 6 9 12"), "DataError"
    yield "offsets_beyond_connectivity.vtp", vtp(4, 4, coords, connectivity, "3 6 9 120"), "DataError"
    yield "nan_coordinate.vtp", vtp(4, 4, coords.replace("1 0 0", "nan 0 0", 1), connectivity, "3 6 9 12"), "DataError"
    yield "deeply_nested.vtp", "<VTKFile type='PolyData'>" + "<a>" * 100000 + "</a>" * 100000 + "</VTKFile>", \
        "DataError"


def nrrd(sizes, body=b"", dimension=3, spacings="1 1 1", extra="", type_="float", encoding="raw"):
    header = (f"NRRD0004\ntype: {type_}\ndimension: {dimension}\nsizes: {sizes}\n" +
              (f"spacings: {spacings}\n" if spacings else "") + f"encoding: {encoding}\nendian: little\n{extra}\n")
    return header.encode() + body


def floats(values):
    return struct.pack(f"<{len(values)}f", *values)


def volume_cases():
    good = floats([1.0] * 8)
    yield "empty.nrrd", b"", "DataError"
    yield "garbage_header.nrrd", b"NRRD0004\nwhat is this\n\n" + good, "DataError"
    yield "wrong_dimension_count.nrrd", nrrd("2 2", good), "DataError"
    yield "two_dimensional.nrrd", nrrd("2 2", floats([1.0] * 4), dimension=2, spacings="1 1"), "DataError"
    yield "five_dimensional.nrrd", nrrd("2 2 2 2 2", floats([1.0] * 32), dimension=5, spacings="1 1 1 1 1"), \
        "DataError"
    yield "shorter_than_declared.nrrd", nrrd("4 4 4", good), "DataError"
    yield "absurd_size.nrrd", nrrd("100000 100000 100000", good), "DataError"
    yield "zero_size.nrrd", nrrd("0 2 2", b""), "DataError"
    yield "zero_spacing.nrrd", nrrd("2 2 2", good, spacings="0 1 1"), "DataError"
    # NRRD's "nan" spacing means "unknown" and NIfTI's zero pixdim "not given": ITK reads both as
    # 1 mm, so they are refused (docs/reliability.md).
    yield "nan_spacing.nrrd", nrrd("2 2 2", good, spacings="nan 1 1"), "DataError"
    yield "nan_spacing_of_the_third_axis.nrrd", nrrd("2 2 2", good, spacings="1 1 NaN"), "DataError"
    yield "inf_spacing.nrrd", nrrd("2 2 2", good, spacings="inf 1 1"), "DataError"
    yield "degenerate_direction.nrrd", nrrd("2 2 2", good, spacings="", extra="space: left-posterior-superior\n"
                                            "space directions: (1,0,0) (1,0,0) (0,0,1)\n"), "DataError"
    yield "nan_direction.nrrd", nrrd("2 2 2", good, spacings="", extra="space: left-posterior-superior\n"
                                     "space directions: (nan,0,0) (0,1,0) (0,0,1)\n"), "DataError"
    yield "nan_voxel.nrrd", nrrd("2 2 2", floats([1.0] * 7 + [float("nan")])), "DataError"
    yield "inf_voxel.nrrd", nrrd("2 2 2", floats([float("inf")] + [1.0] * 7)), "DataError"
    yield "bad_gzip.nrrd", nrrd("2 2 2", b"\x1f\x8b\x08\x00garbage", encoding="gzip"), "DataError"
    yield "missing_data_file.nhdr", (b"NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                                     b"data file: ./does_not_exist.raw\n\n"), "DataError"
    nifti = bytearray(352)
    struct.pack_into("<i", nifti, 0, 348)
    struct.pack_into("<8h", nifti, 40, 3, 2, 2, 2, 1, 1, 1, 1)
    struct.pack_into("<h", nifti, 70, 16)   # float32
    struct.pack_into("<h", nifti, 72, 32)
    struct.pack_into("<8f", nifti, 76, 1, 0, 1, 1, 1, 1, 1, 1)  # pixdim: x spacing 0
    struct.pack_into("<f", nifti, 108, 352)
    nifti[344:348] = b"n+1\0"
    yield "zero_spacing.nii", bytes(nifti) + good, "DataError"
    yield "zero_spacing.nii.gz", gzip.compress(bytes(nifti) + good, mtime=0), "DataError"
    nan_pixdim = bytearray(nifti)
    struct.pack_into("<8f", nan_pixdim, 76, 1, 1, float("nan"), 1, 1, 1, 1, 1)
    yield "nan_spacing.nii", bytes(nan_pixdim) + good, "DataError"
    yield "truncated.nii", bytes(nifti[:200]), "DataError"
    yield "truncated.nii.gz", gzip.compress(bytes(nifti[:200]), mtime=0), "DataError"
    yield "garbage.nii.gz", b"\x1f\x8b\x08\x00\x00\x00\x00\x00garbage", "DataError"
    yield "absurd_size.mha", (b"ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\n"
                              b"ElementType = MET_FLOAT\nElementDataFile = LOCAL\n" + good), "DataError"
    yield "garbage.mha", b"ObjectType = Image\nNDims = what\n", "DataError"
    for name, spacing in (("zero_spacing.mha", b"0 1 1"), ("nan_spacing.mha", b"1 nan 1")):
        yield name, (b"ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementSpacing = " + spacing +
                     b"\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n" + good), "DataError"
    yield "not_a_volume.nrrd", b"This is a text file.\n", "DataError"


def scene_cases():
    def scene(body, version="1"):
        return f'<MeshSegScene version="{version}">{body}</MeshSegScene>'
    mesh = '<Mesh id="Mesh1" name="m" fileName="{file}"{extra}></Mesh>'
    display = '<MeshDisplay id="MeshDisplay1" name="d" color="{color}" opacity="{opacity}"></MeshDisplay>'
    yield "empty.mrml", "", "DataError"
    yield "malformed.mrml", '<MeshSegScene version="1"><Mesh id=', "DataError"
    yield "wrong_root.mrml", "<Scene/>", "DataError"
    yield "future_version.mrml", scene("", version="99"), "DataError"
    yield "version_not_a_number.mrml", scene("", version="abc"), "DataError"
    yield "unknown_node.mrml", scene('<Gizmo id="Gizmo1"/>'), "DataError"
    yield "missing_id.mrml", scene('<MeshDisplay name="d"/>'), "DataError"
    yield "duplicate_id.mrml", scene(display.format(color="1 1 1", opacity="1") * 2), "DataError"
    yield "deeply_nested.mrml", scene("<a>" * 150000 + "</a>" * 150000), "DataError"
    yield "missing_data_file.mrml", scene(mesh.format(file="s.Mesh1.vtp", extra="")), "OSError"
    yield "no_file_name.mrml", scene('<Mesh id="Mesh1" name="m"></Mesh>'), "DataError"
    yield "parent_folder.mrml", scene(mesh.format(file="../outside.vtp", extra="")), "DataError"
    yield "absolute_path.mrml", scene(mesh.format(file="/etc/passwd", extra="")), "DataError"
    yield "wrong_type_data_file.mrml", scene(mesh.format(file="wrong_type_data_file.mrml", extra="")), "OSError"
    yield "good_mesh.obj", TETRA_V + TETRA_F, "accepted"  # the data file of the next cases
    yield "missing_display.mrml", scene(mesh.format(file="good_mesh.obj", extra=' displayNodeID="MeshDisplay9"')), \
        "DataError"
    yield "display_is_a_mesh.mrml", scene(mesh.format(file="good_mesh.obj", extra="") + mesh.format(
        file="good_mesh.obj", extra=' displayNodeID="Mesh1"').replace("Mesh1\"", "Mesh2\"", 1)), "DataError"
    yield "good.mrml", scene(display.format(color="1 1 1", opacity="1") +
                             mesh.format(file="good_mesh.obj", extra=' displayNodeID="MeshDisplay1"')), "accepted"
    yield "bad_opacity.mrml", scene(display.format(color="1 1 1", opacity="abc")), "DataError"
    yield "bad_colour.mrml", scene(display.format(color="nan inf -5", opacity="1")), "DataError"
    yield "colour_out_of_range.mrml", scene(display.format(color="1 1 7", opacity="1")), "DataError"
    yield "sequence_without_items.mrml", scene('<VolumeSequence id="VolumeSequence1" kind="time"/>'), "DataError"
    yield "sequence_missing_volume.mrml", scene('<VolumeSequence id="VolumeSequence1" kind="time" currentItem="0">'
                                                '<Item volumeID="Volume7"/></VolumeSequence>'), "DataError"
    yield "sequence_bad_current_item.mrml", scene('<VolumeSequence id="VolumeSequence1" kind="time" '
                                                  'currentItem="abc"><Item volumeID="Volume7"/></VolumeSequence>'), \
        "DataError"
    yield "sequence_bad_kind.mrml", scene('<VolumeSequence id="VolumeSequence1" kind="colour" currentItem="0">'
                                          '<Item volumeID="Volume7"/></VolumeSequence>'), "DataError"


def ops_cases():
    deform = {"type": "deform", "slice_axis": 2, "slice_index": 20, "press": [0, 0, 0], "release": [1, 0, 0],
              "kernel_size": 5.0, "method": "simple", "attenuation": "gauss"}
    yield "not_json.json", "this is not json", "ValueError"
    yield "empty.json", "", "ValueError"
    yield "object_not_list.json", json.dumps(deform), "ValueError"
    yield "list_of_numbers.json", "[1, 2, 3]", "ValueError"
    yield "unknown_type.json", json.dumps([{"type": "explode"}]), "ValueError"
    yield "missing_type.json", json.dumps([{"vector": [1, 0, 0]}]), "ValueError"
    yield "kernel_is_a_string.json", json.dumps([dict(deform, kernel_size="big")]), "ValueError"
    yield "point_of_two.json", json.dumps([{"type": "translate", "vector": [1, 0]}]), "ValueError"
    yield "point_of_strings.json", json.dumps([{"type": "translate", "vector": ["a", "b", "c"]}]), "ValueError"
    yield "infinite_number.json", '[{"type": "translate", "vector": [1e999, 0, 0]}]', "ValueError"
    yield "deeply_nested.json", "[" * 60000 + "]" * 60000, "ValueError"
    yield "nested_in_a_field.json", '[{"type": "translate", "vector": ' + "[" * 100 + "]" * 100 + "}]", "ValueError"
    yield "negative_kernel.json", json.dumps([dict(deform, kernel_size=-5.0)]), "ValueError"
    yield "axis_out_of_range.json", json.dumps([dict(deform, slice_axis=7)]), "ValueError"
    yield "slice_out_of_range.json", json.dumps([dict(deform, slice_index=100000)]), "ValueError"
    yield "unknown_method.json", json.dumps([dict(deform, method="magic")]), "ValueError"
    yield "scale_zero.json", json.dumps([{"type": "scale", "factor": 0.0}]), "ValueError"
    yield "rotate_zero_axis.json", json.dumps([{"type": "rotate", "axis": [0, 0, 0], "angle_degrees": 10}]), \
        "ValueError"
    # Vertex numbers belong to one mesh: propagated to another item's mesh, the operation is skipped
    # there with the reason (`meshseg replay` on the mesh itself refuses it).
    yield "smooth_vertex_out_of_range.json", json.dumps([{"type": "smooth", "smoothing": "umbrella", "iterations": 1,
                                                          "vertices": [10**9]}]), \
        "warning: its vertex or face numbers do not exist in this mesh"
    yield "subdivide_face_out_of_range.json", json.dumps([{"type": "subdivide", "faces": [-3]}]), "ValueError"
    yield "iterations_huge.json", json.dumps([{"type": "smooth", "smoothing": "umbrella", "iterations": 10**9}]), \
        "ValueError"


def seg_nrrd(keys, sizes="4 4 4", body=None, type_="unsigned char", kinds="domain domain domain",
             directions="(1,0,0) (0,1,0) (0,0,1)", dimension=3):
    """A .seg.nrrd (3D Slicer's segmentation file): a 4 x 4 x 4 labelmap whose centre 2 x 2 x 2
    voxels hold label 1, and the given segment and segmentation fields."""
    if body is None:
        voxels = bytearray(64)
        for k in (1, 2):
            for j in (1, 2):
                for i in (1, 2):
                    voxels[i + 4 * j + 16 * k] = 1
        body = bytes(voxels)
    fields = {"Segmentation_MasterRepresentation": "Binary labelmap",
              "Segmentation_ReferenceImageExtentOffset": "0 0 0", "Segment0_ID": "Segment_1",
              "Segment0_Name": "One", "Segment0_Color": "1 0 0", "Segment0_LabelValue": "1", "Segment0_Layer": "0",
              "Segment0_Extent": "1 2 1 2 1 2"}
    for key, value in keys.items():
        if value is None:
            fields.pop(key, None)
        else:
            fields[key] = value
    header = (f"NRRD0004\ntype: {type_}\ndimension: {dimension}\nspace: left-posterior-superior\nsizes: {sizes}\n"
              f"space directions: {directions}\nkinds: {kinds}\nendian: little\nencoding: raw\nspace origin: (0,0,0)\n" +
              "".join(f"{k}:={v}\n" for k, v in sorted(fields.items())) + "\n")
    return header.encode() + body


def segmentation_cases():
    yield "valid.seg.nrrd", seg_nrrd({}), "accepted"
    yield "missing_id.seg.nrrd", seg_nrrd({"Segment1_Name": "Two", "Segment1_LabelValue": "2"}), "DataError"
    yield "gap_in_numbers.seg.nrrd", seg_nrrd({"Segment2_ID": "Segment_3"}), "DataError"
    yield "duplicate_id.seg.nrrd", seg_nrrd({"Segment1_ID": "Segment_1", "Segment1_LabelValue": "2",
                                             "Segment1_Layer": "0"}), "DataError"
    yield "duplicate_label_in_layer.seg.nrrd", seg_nrrd({"Segment1_ID": "Segment_2", "Segment1_LabelValue": "1",
                                                         "Segment1_Layer": "0"}), "DataError"
    yield "layer_out_of_range.seg.nrrd", seg_nrrd({"Segment0_Layer": "3"}), "DataError"
    yield "layer_not_a_number.seg.nrrd", seg_nrrd({"Segment0_Layer": "first"}), "DataError"
    yield "label_zero.seg.nrrd", seg_nrrd({"Segment0_LabelValue": "0"}), "DataError"
    yield "label_not_a_number.seg.nrrd", seg_nrrd({"Segment0_LabelValue": "one"}), "DataError"
    yield "label_huge.seg.nrrd", seg_nrrd({"Segment0_LabelValue": "99999999999999999999"}), "DataError"
    yield "label_not_in_image.seg.nrrd", seg_nrrd({"Segment0_LabelValue": "7"}), "DataError"
    yield "extent_outside.seg.nrrd", seg_nrrd({"Segment0_Extent": "1 2 1 2 1 9"}), "DataError"
    yield "extent_negative.seg.nrrd", seg_nrrd({"Segment0_Extent": "-3 2 1 2 1 2"}), "DataError"
    yield "extent_five_numbers.seg.nrrd", seg_nrrd({"Segment0_Extent": "1 2 1 2 1"}), "DataError"
    yield "color_out_of_range.seg.nrrd", seg_nrrd({"Segment0_Color": "2 0 0"}), "DataError"
    yield "color_nan.seg.nrrd", seg_nrrd({"Segment0_Color": "nan 0 0"}), "DataError"
    yield "color_two_numbers.seg.nrrd", seg_nrrd({"Segment0_Color": "1 0"}), "DataError"
    yield "auto_flag_not_binary.seg.nrrd", seg_nrrd({"Segment0_NameAutoGenerated": "yes"}), "DataError"
    yield "offset_not_numbers.seg.nrrd", seg_nrrd({"Segmentation_ReferenceImageExtentOffset": "a b c"}), "DataError"
    yield "closed_surface_source.seg.nrrd", seg_nrrd({"Segmentation_MasterRepresentation": "Closed surface"}), \
        "DataError"
    yield "fractional_source.seg.nrrd", seg_nrrd({"Segmentation_SourceRepresentation": "Fractional labelmap"}), \
        "DataError"
    yield "wrong_sizes.seg.nrrd", seg_nrrd({}, sizes="8 8 8"), "DataError"
    yield "not_whole_labels.seg.nrrd", seg_nrrd({}, type_="float", body=struct.pack("<64f", *([0.5] * 64))), \
        "DataError"
    yield "negative_labels.seg.nrrd", seg_nrrd({}, type_="signed char", body=bytes([255]) * 64), "DataError"
    yield "layer_beyond_the_list_axis.seg.nrrd", seg_nrrd({"Segment0_Layer": "2"}, sizes="2 4 4 4", dimension=4,
                                                          kinds="list domain domain domain",
                                                          directions="none (1,0,0) (0,1,0) (0,0,1)",
                                                          body=bytes(128)), "DataError"
    yield "all_empty.seg.nrrd", seg_nrrd({}, body=bytes(64)), "DataError"
    yield "only_header.seg.nrrd", seg_nrrd({}, body=b""), "DataError"
    yield "garbage.seg.nrrd", b"NRRD0004\nSegment0_ID:=x\n\x00\xff", "DataError"


KINDS = {"mesh": [obj_cases, off_cases, ply_cases, stl_cases, vtk_cases, vtp_cases], "volume": [volume_cases],
         "scene": [scene_cases], "operations": [ops_cases], "segmentation": [segmentation_cases]}


def write(out):
    out = Path(out)
    manifest = {}
    for kind, makers in KINDS.items():
        (out / kind).mkdir(parents=True, exist_ok=True)
        for make in makers:
            for name, content, expected in make():
                path = out / kind / name
                path.write_bytes(content if isinstance(content, bytes) else content.encode("utf-8", "surrogateescape"))
                manifest[f"{kind}/{name}"] = expected
    (out / "MANIFEST.json").write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    return manifest


if __name__ == "__main__":
    print(len(write(sys.argv[1] if len(sys.argv) > 1 else "bad-corpus")), "cases")
