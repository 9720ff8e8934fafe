"""Conformal maps against answers known in closed form, measured again in NumPy."""
import math

import numpy as np
import pytest

import smap
from helpers import boundary_vertices, corner_angles, triangle_areas


def planar(points_2d):
    return np.column_stack([points_2d, np.zeros(len(points_2d))])


@pytest.mark.parametrize("method", [smap.ConformalMethod.DISK_FAST, smap.ConformalMethod.DISK_DOUBLE_COVER])
def test_disk_map_of_a_planar_disk_is_the_scaling_by_one_over_the_radius(method):
    disk = smap.Mesh.primitive(smap.Primitive.DISK, 32, 2.0)
    xyz = disk.vertices
    uv, report = smap.disk_map(disk, method=method)
    assert report.method == method and report.converged == 1 and report.distortion.bijective == 1
    # The marker (the centre) goes to 0; the exact map is z / 2 up to the turn of the normalization.
    assert np.hypot(*uv[report.marker]) < 1e-12
    far = np.argmax(np.hypot(xyz[:, 0], xyz[:, 1]))
    turn = math.atan2(uv[far, 1], uv[far, 0]) - math.atan2(xyz[far, 1], xyz[far, 0])
    rotation = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
    expected = 0.5 * xyz[:, :2] @ rotation.T
    # Resolution 32, as in the C suite: 8.2e-4 (fast) and 4.0e-3 (double cover) measured.
    assert np.abs(uv - expected).max() < (1.6e-3 if method == smap.ConformalMethod.DISK_FAST else 8e-3)
    # Conformal: angles kept (measured here from both point sets), areas scaled by 1 / 4.
    change = np.abs(corner_angles(planar(uv), disk.triangles) - corner_angles(xyz, disk.triangles))
    assert change.max() < 0.02
    assert abs(report.distortion.max_angle_error - change.max()) < 1e-6
    ratio = triangle_areas(uv, disk.triangles).sum() / triangle_areas(xyz, disk.triangles).sum()
    assert ratio == pytest.approx(0.25, rel=2e-3)
    boundary = boundary_vertices(disk.triangles)
    np.testing.assert_allclose(np.hypot(uv[boundary, 0], uv[boundary, 1]), 1.0, atol=1e-12)


def test_identity_of_a_planar_disk_has_no_distortion():
    disk = smap.Mesh.primitive(smap.Primitive.DISK, 24, 1.0)
    d = disk.image_distortion(disk.vertices[:, :2])
    assert d.mean_dilatation == pytest.approx(1.0, abs=1e-12)
    assert d.max_angle_error < 1e-12 and d.flipped_count == 0 and d.bijective == 1
    flipped = disk.image_distortion(disk.vertices[:, :2] * [1, -1])  # a mirror turns every face over
    assert flipped.flipped_count == disk.triangle_count and flipped.bijective == 0


@pytest.mark.parametrize("method", [smap.ConformalMethod.SPHERE_AUTO, smap.ConformalMethod.SPHERE_FAST,
                                    smap.ConformalMethod.SPHERE_HEAT_FLOW])
def test_sphere_map_puts_every_vertex_on_the_unit_sphere_without_folds(method):
    ellipsoid = smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 24, 1.0, 1.5, 2.0)
    xyz, report = smap.sphere_map(ellipsoid, method=method)
    np.testing.assert_allclose(np.linalg.norm(xyz, axis=1), 1.0, atol=1e-12)
    t = ellipsoid.triangles
    # Every image triangle turns the same way as the sphere's outward normal: no fold.
    orientation = np.einsum("ij,ij->i", xyz[t[:, 0]], np.cross(xyz[t[:, 1]], xyz[t[:, 2]]))
    assert (orientation > 0).all()
    assert report.distortion.bijective == 1 and report.distortion.flipped_count == 0
    # Balanced: the area-weighted centre of the image lies at the origin.
    centroids = xyz[t].mean(axis=1)
    areas = triangle_areas(xyz, t)
    assert np.linalg.norm(areas @ centroids / areas.sum()) < 1e-3


def test_heat_flow_cut_short_raises_not_converged_with_its_best_result():
    ellipsoid = smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 24, 1.0, 1.5, 2.0)
    with pytest.raises(smap.NotConverged) as caught:
        smap.sphere_map(ellipsoid, method=smap.ConformalMethod.SPHERE_HEAT_FLOW, max_iterations=1)
    xyz, report = caught.value.result
    assert report.converged == 0 and report.residual > 1e-6
    np.testing.assert_allclose(np.linalg.norm(xyz, axis=1), 1.0, atol=1e-12)


def test_annulus_modulus_of_a_planar_annulus_is_the_ratio_of_its_radii():
    r1, r2 = 1.0, 3.0
    annulus = smap.Mesh.primitive(smap.Primitive.ANNULUS, 128, r1, r2)
    uv, report = smap.annulus_map(annulus)
    # {r1 <= |z| <= r2} is conformally {1 <= |w| <= R} with R = r2 / r1: conformal modulus
    # ln(R) / (2 pi) = ln(r2 / r1) / (2 pi).
    assert math.log(report.modulus) / (2 * math.pi) == pytest.approx(math.log(r2 / r1) / (2 * math.pi), rel=1e-3)
    # The map itself is z / r1 up to a turn: radii scale exactly.
    radius = np.hypot(annulus.vertices[:, 0], annulus.vertices[:, 1])
    np.testing.assert_allclose(np.hypot(uv[:, 0], uv[:, 1]), radius / r1, rtol=3e-3)
    assert abs(uv[report.marker, 1]) < 1e-12 and uv[report.marker, 0] > 0  # marker on the positive real axis
    assert report.distortion.bijective == 1


def test_harmonic_map_onto_a_square_keeps_the_boundary_on_its_sides():
    disk = smap.Mesh.primitive(smap.Primitive.DISK, 24, 1.0)
    xyz = disk.vertices
    boundary = boundary_vertices(disk.triangles)
    # Four boundary vertices in counter-clockwise order (by angle), to the square's corners.
    by_angle = boundary[np.argsort(np.arctan2(xyz[boundary, 1], xyz[boundary, 0]))]
    corners = by_angle[:: len(by_angle) // 4][:4]
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    uv, report = smap.harmonic_map(disk, corners=corners, corner_positions=square)
    np.testing.assert_allclose(uv[corners], square, atol=1e-12)
    on_side = np.minimum.reduce([np.abs(uv[boundary, 0]), np.abs(uv[boundary, 0] - 1),
                                 np.abs(uv[boundary, 1]), np.abs(uv[boundary, 1] - 1)])
    assert on_side.max() < 1e-12
    interior = np.setdiff1d(np.arange(len(uv)), boundary)
    assert ((uv[interior] > 0) & (uv[interior] < 1)).all()
    assert report.distortion.flipped_count == 0


def test_refined_sphere_map_of_an_icosphere_is_the_mesh_itself():
    ico = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 2, 1.0)
    xyz, _ = smap.sphere_map(ico)
    surface, image, report = smap.sphere_map_refined(ico)
    assert surface.vertex_count == ico.vertex_count
    np.testing.assert_array_equal(image.vertices, xyz)
    assert report.distortion.bijective == 1


def test_wrong_topology_names_what_was_found():
    torus = smap.Mesh.primitive(smap.Primitive.TORUS, 24, 2.0, 0.5)
    with pytest.raises(smap.WrongTopology, match="got genus 1, 0 boundary loops, 1 component"):
        smap.sphere_map(torus)
    disk = smap.Mesh.primitive(smap.Primitive.DISK, 16, 1.0)
    with pytest.raises(smap.WrongTopology):
        smap.annulus_map(disk)
    with pytest.raises(smap.InvalidArgument, match="method"):
        smap.disk_map(disk, method=77)
    with pytest.raises(TypeError, match="no field 'colour'"):
        smap.disk_map(disk, colour=1)
