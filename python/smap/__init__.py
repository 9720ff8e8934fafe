"""smap for Python: the shape-mapping library's C ABI (libsmap.so) through ctypes, NumPy in and out.

    import smap
    with smap.Mesh.primitive(smap.Primitive.DISK, 32, 1.0) as disk:
        uv, report = smap.disk_map(disk)

Every failed call raises a subclass of smap.Error carrying the library's message. Handles close
with ``with``, close(), or when garbage-collected. Long calls take ``progress=f``, called with
the fraction done; f returning True, f raising, or Ctrl-C cancels the call.
"""
from ._lib import PACKAGE_VERSION, lib as _library
from .conformal import (ConformalMethod, annulus_map, annulus_map_refined, disk_map, disk_map_refined,
                        harmonic_map, sphere_map, sphere_map_refined)
from .errors import (ERRORS, Error, MeshError, InvalidArgument, InvalidHandle, BufferTooSmall, Cancelled,
                     OutOfMemory, IOFailure, UnsupportedFormat, ParseError, Truncated, EmptyMesh,
                     IndexOutOfRange, NonFiniteCoordinate, DegenerateFace, DuplicateFace, NonManifoldEdge,
                     NonManifoldVertex, InconsistentOrientation, NonOrientable, WrongTopology, NotConverged,
                     Numerical, RankDeficient, SizeMismatch, BadGeometry, NotBijective, Internal,
                     status_string)
from .mesh import Mesh, Primitive, Repair
from .pants import CycleKind, Decomposition
from .signature import (Representation, Signature, SignatureMetric, assignment, match_curves, shape_distance,
                        signature_distance)
from .surface_map import InitialMap, MapMethod, SurfaceMap
from .topology import CutArray, LoopRole, Loops, LoopsKind, intersection_number, loops
from .uniformization import FlipPolicy, Geometry, Layout, MetricSolver, uniformization_metric, uniformize
from .volume import Placement, Quantity, VolumeMap, VolumeMethod

__version__ = "%d.%d.%d" % PACKAGE_VERSION

__all__ = [
    "__version__", "library_version", "library_path",
    "Mesh", "Primitive", "Repair",
    "ConformalMethod", "disk_map", "sphere_map", "annulus_map", "harmonic_map",
    "disk_map_refined", "sphere_map_refined", "annulus_map_refined",
    "Loops", "LoopsKind", "LoopRole", "CutArray", "loops", "intersection_number",
    "Layout", "MetricSolver", "Geometry", "FlipPolicy", "uniformize", "uniformization_metric",
    "SurfaceMap", "MapMethod", "InitialMap", "Decomposition", "CycleKind",
    "Representation", "Signature", "SignatureMetric", "signature_distance", "match_curves", "assignment", "shape_distance",
    "VolumeMap", "Placement", "VolumeMethod", "Quantity",
    "ERRORS", "status_string", "Error", "MeshError",
] + [error.__name__ for error in ERRORS.values()]


def library_version() -> tuple[int, int, int]:
    """smap_version of the loaded library as (major, minor, patch)."""
    number = _library.smap_version()
    return number // 10000, number // 100 % 100, number % 100


def library_path() -> str:
    """The file the library was loaded from."""
    return _library._name
