"""MeshSegmentation: deformation-based segmentation of 3D and 4D medical images.

The scene, the logic, metrics and labelmap come from the compiled module (meshseg._core,
docs/scripting-api.md); meshseg.batch runs recorded work over many studies on Dask
(docs/batch.md) and is imported only when asked for.
"""

import sys as _sys

from . import _core
from ._core import *  # noqa: F401,F403 (the module's public names are the package's)
from ._core import labelmap, metrics

__doc__ = _core.__doc__ + "\n\n" + __doc__
# `import meshseg.metrics` and `from meshseg.labelmap import to_mesh` work as for any package.
_sys.modules[__name__ + ".metrics"] = metrics
_sys.modules[__name__ + ".labelmap"] = labelmap
