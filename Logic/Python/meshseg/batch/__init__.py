"""Recorded work over many studies on Dask (docs/batch.md).

    import meshseg.batch
    report = meshseg.batch.run("cohort.json", "results/")            # a local cluster on this machine
    report = meshseg.batch.run("cohort.json", "results/", client=c)  # an existing distributed.Client

The command line is `meshseg batch MANIFEST.json --out DIR` (python3 -m meshseg.batch).
"""

from .manifest import ManifestError, load
from .runner import run

__all__ = ["ManifestError", "load", "run"]
