"""Script a 4D segmentation scene on the demo data (see README, "Scripting").

usage: demo_scene.py DEMO_DATA_DIR OUTPUT_DIR
"""
import pathlib
import sys

import meshseg


def main(data: pathlib.Path, out: pathlib.Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    scene = meshseg.Scene()
    cine = scene.add_volume_sequence_from_file(str(data / "lv_cine.nrrd"), kind="time")
    sphere = scene.add_mesh_from_file(str(data / "lv_cine_start_sphere.obj"))
    # One start mesh for a 4D data set goes into every volume (thesis sec. 4.15.1).
    scene.set_sequence_mesh(cine, sphere, item=0)
    print(f"{len(cine)} time points of {cine[0].shape} voxels, spacing {cine[0].spacing} mm")
    print(f"start mesh: {sphere.n_vertices} vertices, {sphere.n_faces} triangles, {'closed' if sphere.check()['closed'] else 'open'}")
    scene_file = out / "lv_cine.mseg"
    scene.save(str(scene_file))
    again = meshseg.Scene.load(str(scene_file))
    print(f"saved {scene_file} ({len(scene)} nodes) and loaded it again ({len(again)} nodes)")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]))
