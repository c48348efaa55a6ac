#!/usr/bin/env python3
"""The README's picture: a structure of the real MRI segmented with the tool, shown in MeshStudio.

The evaluation's simulated user (Testing/Evaluation/simulated_user.py) segments the compact
structure 98 of the NeuroMaps atlas on its crop of the INIA19 T1 MRI with 40 simple drags from the
start sphere; the mesh is saved, and MeshStudio opens the whole shared MRI with it (the mesh is in
physical millimetres, so it lands on the structure) and saves a screenshot under xvfb-run.

    PYTHONPATH=build/python xvfb-run -a -s "-screen 0 1600x1000x24" /usr/bin/python3 \\
        docs/examples/readme_picture.py build/bin/MeshStudio ../shared/data/inia19-t1-brain.nii.gz OUT.png
"""
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "Testing" / "Evaluation"))
import meshseg  # noqa: E402
import simulated_user  # noqa: E402


def main():
    meshstudio, mri, picture = sys.argv[1:4]
    run = simulated_user.segment("inia19_98", "simple", False, keep_mesh=True)
    print(f"Dice {run['dice'][0]:.3f} at the start, {run['final_dice']:.3f} after {len(run['dice']) - 1} drags; "
          f"self-intersections {run['self_intersections']}, closed {run['closed']}, manifold {run['manifold']}")
    scene = meshseg.Scene()
    mesh = scene.add_icosphere(center=(0, 0, 0), radius=1, subdivisions=5)
    mesh.set_vertices(run["vertices"])
    if not (mesh.faces == run["faces_array"]).all():
        raise SystemExit("the segmented mesh changed its topology; save it from the run's scene instead")
    folder = Path(tempfile.mkdtemp())
    segmented = folder / "structure_98.obj"
    mesh.save(str(segmented))
    subprocess.run([meshstudio, mri, str(segmented), "--screenshot", picture, "--size", "1400x900"], check=True)


if __name__ == "__main__":
    main()
