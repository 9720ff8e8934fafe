"""Loops and uniformization: homology and Gauss-Bonnet, checked from the arrays the library returns."""
import math

import numpy as np
import pytest

import smap
from helpers import triangle_areas, undirected_edges


def check_closed_edge_paths(mesh, loop_set):
    edges = undirected_edges(mesh.triangles)
    positions = mesh.vertices
    for i, loop in enumerate(loop_set):
        assert loop[0] == loop[-1]
        steps = list(zip(loop[:-1].tolist(), loop[1:].tolist()))
        assert all(tuple(sorted(s)) in edges for s in steps)
        length = np.linalg.norm(positions[loop[1:]] - positions[loop[:-1]], axis=1).sum()
        assert loop_set.length(i) == pytest.approx(length, rel=1e-12)


@pytest.mark.parametrize("genus", [1, 2])
def test_homology_basis_has_2g_loops_with_a_symplectic_intersection_form(genus):
    mesh = (smap.Mesh.primitive(smap.Primitive.TORUS, 24, 2.0, 0.5) if genus == 1
            else smap.Mesh.primitive(smap.Primitive.GENUS_G, 16, genus))
    with smap.loops(mesh, smap.LoopsKind.HOMOLOGY) as basis:
        assert (len(basis), basis.genus) == (2 * genus, genus)
        assert all(basis.role(i) == smap.LoopRole.HOMOLOGY for i in range(len(basis)))
        check_closed_edge_paths(basis.mesh(), basis)
        form = np.array([[basis.intersection(i, j) for j in range(2 * genus)] for i in range(2 * genus)])
        assert (form == -form.T).all()
        # A basis of H_1 has a unimodular intersection form.
        assert round(abs(np.linalg.det(form))) == 1
        # The free function agrees with the loop set's own.
        assert smap.intersection_number(mesh, basis[0], basis[1]) == form[0, 1]


def test_system_of_loops_cuts_a_genus_2_surface_into_one_octagon():
    mesh = smap.Mesh.primitive(smap.Primitive.GENUS_G, 16, 2)
    with smap.loops(mesh, smap.LoopsKind.SYSTEM) as system:
        assert len(system) == 4
        check_closed_edge_paths(system.mesh(), system)
        disk = system.cut_to_disk()
        info = disk.topology()
        assert (info.genus, info.boundary_loop_count, info.euler_characteristic) == (0, 1, 1)
        assert len(system.cut_array(smap.CutArray.CORNERS)) == 8
        sides = system.cut_array(smap.CutArray.SIDE_PARTNER)
        assert (sides[sides] == np.arange(8)).all()  # gluing sides is an involution


def test_handle_and_tunnel_loops_pair_up():
    torus = smap.Mesh.primitive(smap.Primitive.TORUS, 24, 2.0, 0.5)
    with smap.loops(torus, smap.LoopsKind.HANDLE_TUNNEL) as pair:
        assert [pair.role(i) for i in range(len(pair))] == [smap.LoopRole.HANDLE, smap.LoopRole.TUNNEL]
        assert abs(pair.intersection(0, 1)) == 1
        # The handle loop goes round the tube (length about 2 pi r), the tunnel round the hole.
        assert pair.length(0) == pytest.approx(2 * math.pi * 0.5, rel=0.05)
        assert pair.length(1) > 2 * math.pi * 1.5 * 0.95


def test_sphere_has_no_loops():
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 2, 1.0)
    assert len(smap.loops(sphere)) == 0


def test_uniformize_of_a_torus_is_flat_with_translations_for_gluings():
    torus = smap.Mesh.primitive(smap.Primitive.TORUS, 24, 2.0, 0.5)
    with smap.uniformize(torus) as layout:
        info = layout.info()
        assert (info.genus, info.geometry, info.side_count, info.converged) == (1, smap.Geometry.FLAT, 4, 1)
        positions, faces = layout.surface()
        # Flat metric of vertex scaling normalized to keep the area.
        assert info.total_area == pytest.approx(triangle_areas(positions, faces).sum(), rel=1e-9)
        corners, partners, deck = layout.sides()
        assert (partners[partners] == np.arange(4)).all()
        a, c, d = deck[:, 0] + 1j * deck[:, 1], deck[:, 4] + 1j * deck[:, 5], deck[:, 6] + 1j * deck[:, 7]
        np.testing.assert_allclose(c, 0, atol=1e-12)  # z -> z + b: translations
        np.testing.assert_allclose(a * d, 1, atol=1e-12)
        assert info.max_gluing_error < 1e-6
        # Laid-out triangles have the metric's edge lengths.
        uv = layout.corner_positions()
        _, lengths = layout.metric()
        laid = np.linalg.norm(np.roll(uv, -1, axis=1) - uv, axis=2)
        np.testing.assert_allclose(laid, lengths, rtol=1e-6)
        np.testing.assert_allclose(layout.locate(0, [1, 0, 0]), uv[0, 0], atol=1e-12)
        assert layout.edge_sides().shape == faces.shape


def test_genus_2_metric_is_hyperbolic_with_area_4_pi_and_angle_sums_2_pi():
    mesh = smap.Mesh.primitive(smap.Primitive.GENUS_G, 16, 2)
    u, lengths, info = smap.uniformization_metric(mesh)
    assert info.geometry == smap.Geometry.HYPERBOLIC and info.converged == 1
    assert info.total_area == pytest.approx(4 * math.pi, rel=1e-9)  # Gauss-Bonnet: 4 pi (g - 1)
    # Angle sums from the lengths alone (hyperbolic law of cosines): 2 pi at every vertex.
    a, b, c = lengths[:, 0], lengths[:, 1], lengths[:, 2]  # edges k -> k+1 opposite corner k+2
    angles = np.empty_like(lengths)
    for k, (opposite, left, right) in enumerate([(b, a, c), (c, b, a), (a, c, b)]):
        cos = (np.cosh(left) * np.cosh(right) - np.cosh(opposite)) / (np.sinh(left) * np.sinh(right))
        angles[:, k] = np.arccos(np.clip(cos, -1, 1))
    sums = np.bincount(mesh.triangles.ravel(), weights=angles.ravel(), minlength=mesh.vertex_count)
    np.testing.assert_allclose(sums, 2 * math.pi, atol=1e-8)
    assert len(u) == mesh.vertex_count


def test_uniformize_of_a_genus_2_surface_lays_out_an_octagon_in_the_disk():
    mesh = smap.Mesh.primitive(smap.Primitive.GENUS_G, 16, 2)
    layout = smap.uniformize(mesh)
    info = layout.info()
    assert (info.genus, info.geometry, info.side_count) == (2, smap.Geometry.HYPERBOLIC, 8)
    assert (np.linalg.norm(layout.corner_positions(), axis=2) < 1).all()  # inside the Poincare disk
    layout.close()
    with pytest.raises(smap.InvalidHandle):
        layout.info()


def test_uniformize_refuses_a_sphere():
    with pytest.raises(smap.WrongTopology, match="sphere"):
        smap.uniformize(smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 2, 1.0))
