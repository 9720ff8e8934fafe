"""smap.Mesh: arrays in and out, files and bytes, topology against counts made in NumPy."""
import numpy as np
import pytest

import smap
from helpers import ROOT, euler_characteristic, torus_grid

OCTAHEDRON_VERTICES = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
OCTAHEDRON_TRIANGLES = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                                 [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])


def test_arrays_round_trip_exactly():
    with smap.Mesh(OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES) as mesh:
        assert mesh.vertices.dtype == np.float64 and mesh.triangles.dtype == np.int32
        np.testing.assert_array_equal(mesh.vertices, OCTAHEDRON_VERTICES)
        np.testing.assert_array_equal(mesh.triangles, OCTAHEDRON_TRIANGLES)
        assert (mesh.vertex_count, mesh.edge_count, mesh.triangle_count) == (6, 12, 8)


def test_octahedron_is_a_sphere():
    info = smap.Mesh(OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES).topology()
    assert (info.euler_characteristic, info.genus, info.boundary_loop_count, info.component_count) == (2, 0, 0, 1)
    assert info.orientable == 1


def test_torus_built_in_numpy_has_genus_one():
    vertices, triangles = torus_grid(12, 8)
    info = smap.Mesh(vertices, triangles).topology()
    # V = 96, E = 288, F = 192: chi = 0, closed, genus (2 - chi) / 2 = 1.
    assert (info.vertex_count, info.edge_count, info.triangle_count) == (96, 288, 192)
    assert (info.euler_characteristic, info.genus) == (0, 1)


@pytest.mark.parametrize("genus", [1, 2, 3])
def test_genus_g_primitive_has_euler_characteristic_two_minus_two_g(genus):
    mesh = smap.Mesh.primitive(smap.Primitive.GENUS_G, 12, genus)
    chi = euler_characteristic(mesh.vertices, mesh.triangles)  # counted here, not by the library
    assert chi == 2 - 2 * genus
    info = mesh.topology()
    assert (info.euler_characteristic, info.genus, info.boundary_loop_count) == (chi, genus, 0)


def test_primitives_with_boundary_have_their_boundary_loops():
    disk = smap.Mesh.primitive(smap.Primitive.DISK, 16, 1.0).topology()
    annulus = smap.Mesh.primitive(smap.Primitive.ANNULUS, 16, 0.5, 1.0).topology()
    cylinder = smap.Mesh.primitive(smap.Primitive.CYLINDER, 16, 1.0, 2.0).topology()
    assert (disk.euler_characteristic, disk.boundary_loop_count, disk.genus) == (1, 1, 0)
    assert (annulus.euler_characteristic, annulus.boundary_loop_count) == (0, 2)
    assert (cylinder.euler_characteristic, cylinder.boundary_loop_count) == (0, 2)


@pytest.mark.parametrize("extension", ["obj", "off", "ply", "glb"])
def test_file_and_bytes_round_trip_keep_the_mesh(tmp_path, extension):
    mesh = smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 12, 1.0, 0.75, 0.5)
    path = tmp_path / f"ellipsoid.{extension}"
    mesh.save(path)
    for copy in (smap.Mesh.load(path), smap.Mesh.load_bytes(mesh.to_bytes(extension), extension)):
        np.testing.assert_allclose(copy.vertices, mesh.vertices, rtol=0, atol=1e-6)  # float32 in glb
        np.testing.assert_array_equal(copy.triangles, mesh.triangles)


def test_positions_can_be_replaced_and_clone_is_independent():
    mesh = smap.Mesh(OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES)
    copy = mesh.clone()
    mesh.vertices = 2 * OCTAHEDRON_VERTICES
    np.testing.assert_array_equal(mesh.vertices, 2 * OCTAHEDRON_VERTICES)
    np.testing.assert_array_equal(copy.vertices, OCTAHEDRON_VERTICES)
    with pytest.raises(smap.SizeMismatch):
        mesh.vertices = OCTAHEDRON_VERTICES[:5]
    with pytest.raises(smap.NonFiniteCoordinate):
        mesh.vertices = np.full((6, 3), np.nan)


def test_textured_sample_carries_uvs_and_its_png():
    mesh = smap.Mesh.load(f"{ROOT}/data/checker_sphere.glb")
    assert mesh.uvs.shape == (mesh.triangle_count, 3, 2)
    assert mesh.texture[:8] == b"\x89PNG\r\n\x1a\n"
    plain = smap.Mesh(OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES)
    assert plain.uvs is None and plain.texture is None
    plain.uvs = np.zeros((8, 3, 2))
    plain.texture = mesh.texture
    assert plain.uvs.shape == (8, 3, 2) and plain.texture == mesh.texture
    with pytest.raises(smap.UnsupportedFormat, match="neither PNG nor JPEG"):
        plain.texture = b"not an image"


def test_two_node_gltf_scene_loads_as_one_surface_with_its_jpeg_and_sampler():
    mesh = smap.Mesh.load(f"{ROOT}/data/figure_scene.glb")
    topology = mesh.topology()
    assert topology.component_count == 1 and topology.genus == 0
    assert "merged 2 primitives of 2 nodes into one surface" in mesh.load_report
    assert mesh.texture[:2] == b"\xff\xd8"  # JPEG
    assert mesh.texture_wrap == ("repeat", "repeat")


def test_repair_welds_duplicates_and_says_so():
    # Two triangles of a square with the shared corners duplicated: welding makes one edge of them.
    vertices = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [1, 1, 0], [0, 1, 0], [0, 0, 0]]
    triangles = [[0, 1, 2], [3, 4, 5]]
    strict = smap.Mesh(vertices, triangles)
    assert strict.topology().component_count == 2
    welded = smap.Mesh(vertices, triangles, repair=smap.Repair.WELD_DUPLICATES)
    assert welded.vertex_count == 4 and welded.topology().component_count == 1
    assert "weld" in welded.repair_report.lower()


def test_load_reports_warnings_and_what_the_gltf_loader_welded(tmp_path):
    obj = tmp_path / "with_material.obj"
    obj.write_text("mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    mesh = smap.Mesh.load(obj)
    assert mesh.load_info().warning_count == 1
    assert "missing.mtl" in mesh.load_warnings[0] and "missing.mtl" in mesh.load_report
    sample = smap.Mesh.load(f"{ROOT}/data/checker_sphere.glb")
    info = sample.load_info()
    # glTF splits vertices at texture seams; the loader welds them back at equal positions.
    assert info.file_vertex_count == sample.vertex_count + info.welded_vertex_count > sample.vertex_count
