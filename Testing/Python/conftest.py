import os
import pathlib

import pytest


@pytest.fixture(scope="session")
def demo():
    """Folder of the generated demo data (CTest fixture demo_data)."""
    folder = pathlib.Path(os.environ["MESHSEG_DEMO_DATA"])
    assert (folder / "MANIFEST.txt").is_file(), "run the demo_data_generate test first"
    return folder
