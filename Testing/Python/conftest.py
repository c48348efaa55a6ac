import os
import pathlib

import pytest

import meshseg


@pytest.fixture(scope="session")
def demo():
    """Folder of the generated demo data (CTest fixture demo_data)."""
    folder = pathlib.Path(os.environ["MESHSEG_DEMO_DATA"])
    assert (folder / "MANIFEST.txt").is_file(), "run the demo_data_generate test first"
    return folder


@pytest.fixture
def setup(demo):
    """The demo MR and a sphere on its tumour, active in a logic; axial slice 27 is at
    z = -47 + 2 * 27 = 7 mm, where the sphere's cut is a circle of radius sqrt(81 - 1) about (0, 36)."""
    scene = meshseg.Scene()
    vol = scene.add_volume_from_file(str(demo / "mr_brain.nrrd"))
    mesh = scene.add_icosphere(center=(0.0, 36.0, 8.0), radius=9.0, subdivisions=4)
    logic = meshseg.Logic(scene)
    logic.set_active(mesh, vol)
    return scene, vol, mesh, logic
