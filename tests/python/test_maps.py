"""Surface and volume maps: known distortions, round trips, textures, and affine maps reproduced."""
import math

import numpy as np
import pytest

import smap
from helpers import ROOT, plane_section


def points_on(mesh_vertices, mesh_triangles, triangles, barycentric):
    return np.einsum("ij,ijk->ik", barycentric, mesh_vertices[mesh_triangles[triangles]])


def test_torus_map_distortion_is_the_ratio_of_the_moduli():
    thick = smap.Mesh.primitive(smap.Primitive.TORUS, 40, 1.0, 0.5)
    thin = smap.Mesh.primitive(smap.Primitive.TORUS, 40, 1.0, 0.3)
    calls = []
    with smap.SurfaceMap.create(thick, thin, progress=calls.append) as f:
        assert calls and all(0 <= x <= 1 for x in calls)
        assert f.report()["construction"] == "flat-torus"
        # A torus of revolution R, r is conformally the flat torus of modulus r / sqrt(R^2 - r^2);
        # the optimal map between two stretches by the ratio, everywhere.
        expected = (0.5 / math.sqrt(0.75)) / (0.3 / math.sqrt(0.91))
        q = f.quality()
        assert q.bijective == 1 and q.flipped_triangles == 0
        assert q.mean_dilatation == pytest.approx(expected, rel=3e-2)
        with f.invert() as g:
            assert g.quality().mean_dilatation == pytest.approx(expected, rel=3e-2)
            assert (g.source_vertex_count, g.target_vertex_count) == (f.target_vertex_count, f.source_vertex_count)


def test_map_of_a_sphere_onto_itself_is_the_identity():
    ico = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 3, 1.0)
    f = smap.SurfaceMap.create(ico, ico)
    np.testing.assert_allclose(f.image_positions, ico.vertices, atol=1e-9)
    assert f.quality().mean_dilatation == pytest.approx(1.0, abs=1e-9)


def test_genus_0_map_tables_agree_with_positions_morph_and_round_trip():
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 3, 1.0)
    ellipsoid = smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 24, 1.4, 1.0, 0.8)
    f = smap.SurfaceMap.create(sphere, ellipsoid)
    assert f.report()["construction"] == "sphere"
    triangles, barycentric = f.forward
    assert len(triangles) == f.source_vertex_count
    assert ((0 <= triangles) & (triangles < f.target_triangle_count)).all()
    np.testing.assert_allclose(barycentric.sum(axis=1), 1.0, atol=1e-12)
    assert barycentric.min() > -1e-9
    target = f.target()
    images = points_on(target.vertices, target.triangles, triangles, barycentric)
    np.testing.assert_allclose(f.image_positions, images, atol=1e-12)
    # The images lie on the ellipsoid's mesh: inside the smooth ellipsoid, and no deeper than the
    # chords of 24 segments sag (cos(pi / 24)^4 = 0.966 for the implicit function at worst).
    implicit = (images[:, 0] / 1.4) ** 2 + images[:, 1] ** 2 + (images[:, 2] / 0.8) ** 2
    assert implicit.max() <= 1 + 1e-9 and implicit.min() > 0.95
    np.testing.assert_allclose(f.morph(0.0), sphere.vertices, atol=1e-15)
    np.testing.assert_allclose(f.morph(1.0), images, atol=1e-12)
    np.testing.assert_allclose(f.morph(0.5), 0.5 * (sphere.vertices + images), atol=1e-12)
    # f^-1(f(v)) = v: vertex v is corner 0 of some face.
    faces = sphere.triangles
    first_face = np.full(sphere.vertex_count, -1)
    first_face[faces[::-1, 0]] = np.arange(len(faces))[::-1]
    has = first_face >= 0
    t, b = f.evaluate(first_face[has], np.tile([1.0, 0, 0], (has.sum(), 1)))
    back_t, back_b = f.evaluate_inverse(t, b)
    back = points_on(sphere.vertices, faces, back_t, back_b)
    np.testing.assert_allclose(back, sphere.vertices[has], atol=1e-6)
    assert f.quality().round_trip_error < 1e-6
    inverse_triangles, _ = f.inverse
    assert len(inverse_triangles) == f.target_vertex_count
    assert f.triangle_dilatation().shape == (f.source_triangle_count,)
    assert (f.triangle_dilatation() >= 1 - 1e-12).all()
    assert f.morph_glb()[:4] == b"glTF"
    assert '"' in f.tables_json()


def test_values_and_labels_transfer_along_the_map():
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 3, 1.0)
    f = smap.SurfaceMap.create(sphere, sphere)  # the identity
    heights = sphere.vertices[:, 2]
    np.testing.assert_allclose(f.transfer_vertex_values(heights), heights, atol=1e-9)
    both = f.transfer_vertex_values(sphere.vertices)
    np.testing.assert_allclose(both, sphere.vertices, atol=1e-9)
    labels = (heights > 0).astype(int)
    np.testing.assert_array_equal(f.transfer_vertex_labels(labels), labels)
    face_labels = np.arange(sphere.triangle_count)
    np.testing.assert_array_equal(f.transfer_triangle_labels(face_labels), face_labels)


def test_composition_of_a_map_with_its_inverse_is_the_identity():
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 3, 1.0)
    ellipsoid = smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 24, 1.4, 1.0, 0.8)
    f = smap.SurfaceMap.create(sphere, ellipsoid)
    with f.compose(f.invert()) as identity:
        np.testing.assert_allclose(identity.image_positions, sphere.vertices, atol=1e-6)


def test_texture_transfer_gives_the_target_the_sources_texture():
    source = smap.Mesh.load(f"{ROOT}/data/checker_sphere.glb")
    target = smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 24, 1.4, 1.0, 0.8)
    f = smap.SurfaceMap.create(source, target)
    textured = f.transfer_texture()
    assert textured.texture == source.texture
    uvs = textured.uvs
    assert uvs.shape == (textured.triangle_count, 3, 2)
    assert np.isfinite(uvs).all()
    # Its first vertices are the target's, in order.
    np.testing.assert_allclose(textured.vertices[: target.vertex_count], target.vertices, atol=1e-12)
    # Onto a copy of itself the map is the identity, and so the coordinates are the source's own.
    with smap.SurfaceMap.create(source, source.clone()) as identity:
        own = identity.transfer_texture()
        assert own.triangle_count == source.triangle_count
        np.testing.assert_allclose(own.uvs, source.uvs, atol=1e-5)
        baked = identity.bake_texture(16)  # baking keeps the target's own coordinates
        assert baked.texture[:8] == b"\x89PNG\r\n\x1a\n"
        np.testing.assert_array_equal(baked.uvs, source.uvs)
    with pytest.raises(smap.InvalidArgument, match="no texture coordinates"):
        f.bake_texture(16)
    with pytest.raises(smap.InvalidArgument):
        smap.SurfaceMap.create(target, source).transfer_texture()  # the source has no uvs


def test_wrong_genus_pair_names_both_genera():
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 2, 1.0)
    torus = smap.Mesh.primitive(smap.Primitive.TORUS, 24, 1.0, 0.3)
    with pytest.raises(smap.WrongTopology, match="the source has genus 0 and the target genus 1"):
        smap.SurfaceMap.create(sphere, torus)
    disk = smap.Mesh.primitive(smap.Primitive.DISK, 8, 1.0)
    with pytest.raises(smap.WrongTopology, match="^target: "):
        smap.SurfaceMap.create(torus, disk)
    with pytest.raises(smap.WrongTopology, match="genus 1"):
        smap.SurfaceMap.create(torus, torus, method=smap.MapMethod.SPHERE)


def test_landmarks_land_on_their_partners():
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 3, 1.0)
    ellipsoid = smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 24, 1.4, 1.0, 0.8)
    pairs = np.array([[0, 0], [5, 40], [100, 300], [200, 123]])
    f = smap.SurfaceMap.create(sphere, ellipsoid, landmarks=pairs)
    np.testing.assert_allclose(f.image_positions[pairs[:, 0]], ellipsoid.vertices[pairs[:, 1]], atol=1e-9)


AFFINE = np.array([[1.2, 0.3, -0.1], [0.2, 0.9, 0.4], [-0.3, 0.1, 1.1]])
SHIFT = np.array([0.5, -0.2, 0.3])


def test_volume_map_reproduces_an_affine_boundary_map_inside():
    ball = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 2, 1.0)
    with smap.VolumeMap.create(ball, offset_ratio=0.3) as volume:
        info = volume.info()
        assert info.boundary_vertex_count == ball.vertex_count and info.dimension == 0
        assert volume.sources.shape == (info.source_count, 3)
        assert (np.linalg.norm(volume.sources, axis=1) > 1).all()  # every source outside the ball
        assert volume.fit().held_out_error <= volume.fit().held_out_tolerance
        volume.solve(ball.vertices @ AFFINE.T + SHIFT)
        # A harmonic map with affine boundary values is that affine map: check inside the ball.
        rng = np.random.default_rng(1)
        inside = rng.uniform(-0.5, 0.5, (50, 3))
        values, jacobians = volume.evaluate(inside, jacobians=True)
        np.testing.assert_allclose(values, inside @ AFFINE.T + SHIFT, atol=1e-4)
        np.testing.assert_allclose(jacobians, np.broadcast_to(AFFINE, (50, 3, 3)), atol=1e-3)
        measures = volume.measure()
        assert measures.folded_count == 0
        assert measures.target_volume == pytest.approx(np.linalg.det(AFFINE) * measures.source_volume, rel=1e-9)
        assert volume.slice_png(2, 0.0, smap.Quantity.JACOBIAN_DETERMINANT, 32)[:8] == b"\x89PNG\r\n\x1a\n"
        assert volume.samples_ply()[:3] == b"ply"
        # Per-vertex values: a linear function is reproduced too.
        volume.solve_values(ball.vertices[:, 0] * 2.0)
        np.testing.assert_allclose(volume.evaluate(inside)[:, 0], inside[:, 0] * 2.0, atol=1e-4)
        frames = np.stack([ball.vertices, ball.vertices @ AFFINE.T])
        deformation, harmonic = volume.sequence_energies(frames)
        assert deformation[0] == pytest.approx(0, abs=1e-8) and deformation[1] > 0
        assert harmonic[0] == pytest.approx(3.0, rel=1e-2)  # the identity's normalized energy


def test_volume_map_refuses_an_open_boundary_and_a_wrong_size():
    with pytest.raises(smap.WrongTopology):
        smap.VolumeMap.create(smap.Mesh.primitive(smap.Primitive.DISK, 8, 1.0))
    ball = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 1, 1.0)
    volume = smap.VolumeMap.create(ball, offset_ratio=0.3)
    with pytest.raises(smap.SizeMismatch):
        volume.solve(ball.vertices[:-1])
    with pytest.raises(smap.InvalidArgument):
        volume.evaluate([[0, 0, 0]])  # nothing solved yet


def test_genus_2_map_reports_its_pairing_loops_and_history_and_takes_a_pairing():
    coarse = smap.Mesh.primitive(smap.Primitive.GENUS_G, 24, 2)
    fine = smap.Mesh.primitive(smap.Primitive.GENUS_G, 34, 2)
    with smap.SurfaceMap.create(coarse, fine) as f:
        report = f.report()
        homotopy = report["homotopy_class"]
        assert homotopy["origin"] == "closest point" and homotopy["twists"] == 0
        history = f.history()
        assert history.shape == (report["iterations"] + 1, 4)
        assert np.all(np.diff(history[:, 0]) <= 0)  # the energy never increases
        for of_target, mesh in ((False, coarse), (True, fine)):
            loops = f.loops(of_target)
            assert len(loops) == 4
            assert all(loop[0] == loop[-1] and loop.max() < len(mesh.vertices) for loop in loops)
        pairing = [int(x) for x in homotopy["pairing"].split(",")]
    with smap.SurfaceMap.create(coarse, fine, pairing=pairing) as again:
        assert again.report()["homotopy_class"]["origin"] == "caller"
        assert again.report()["homotopy_class"]["twists"] == 0
    with pytest.raises(smap.InvalidArgument, match="named twice"):
        smap.SurfaceMap.create(coarse, fine, pairing=[1, 1])
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 2, 1.0)
    with smap.SurfaceMap.create(sphere, sphere) as g:
        assert g.history().shape == (0, 4) and g.loops() == []


def test_refined_image_of_a_coarse_sphere_is_its_subdivision_on_the_target():
    coarse = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 1, 1.0)
    fine = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 5, 1.0)
    with smap.SurfaceMap.create(coarse, fine) as f:
        mesh, info = f.refined_image(tolerance=0.007, max_growth=3.0)
        with mesh:
            # one round splits all 120 edges: the next icosphere, its new vertices on the sphere
            assert (info.rounds, info.added_vertices, info.reached) == (1, 120, 1)
            assert len(mesh.vertices) == 162 and len(mesh.triangles) == 320
            np.testing.assert_allclose(np.linalg.norm(mesh.vertices, axis=1), 1.0, atol=1e-3)
        with pytest.raises(smap.InvalidArgument, match="tolerance"):
            f.refined_image(tolerance=0.0)


def test_map_by_feature_curves_of_a_sphere_onto_itself_is_the_identity():
    """Parallels 4 and 8 of a 24-vertex UV sphere cut it into two caps and a band."""
    sphere = smap.Mesh.primitive(smap.Primitive.UV_SPHERE, 24, 1.0)
    parallels = [[1 + (band - 1) * 24 + k for k in range(24)] for band in (4, 8)]
    with smap.SurfaceMap.create(sphere, sphere, source_curves=parallels, target_curves=parallels,
                                curve_pairing=[0, 1]) as f:
        report = f.report()
        assert report["construction"] == "curves"
        assert sorted(p["kind"] for p in report["patches"]) == ["annulus", "disk", "disk"]
        assert np.max(np.abs(f.image_positions - sphere.vertices)) < 1e-9
        assert [list(loop[:-1]) for loop in f.loops(True)] == parallels
    with pytest.raises(smap.InvalidArgument, match="2 feature curves and the target 1"):
        smap.SurfaceMap.create(sphere, sphere, source_curves=parallels, target_curves=parallels[:1])


def test_map_by_polyline_curves_splits_both_surfaces_and_maps_a_sphere_onto_itself_as_the_identity():
    """Two plane sections of an icosphere, points on its edges: both surfaces are split along
    them the same way, so the map is the identity of the split sphere."""
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 3, 1.0)
    normal = np.array([0.2, -0.1, 1.0]) / np.linalg.norm([0.2, -0.1, 1.0])
    curves = [plane_section(sphere, normal, 0.45), plane_section(sphere, normal, -0.3)]
    on_edges = sum(len(c) for c in curves)
    with smap.SurfaceMap.create(sphere, sphere, source_curves=curves, target_curves=curves,
                                curve_pairing=[0, 1]) as f:
        report = f.report()
        assert report["construction"] == "curves"
        assert report["polyline_vertices"] == {"source": on_edges, "target": on_edges}
        assert f.quality().bijective
        with f.source() as split:
            assert len(split.vertices) == 642 + on_edges
            np.testing.assert_array_equal(split.vertices[:642], sphere.vertices)
            assert np.max(np.abs(f.image_positions - split.vertices)) < 1e-9
    bad = [list(curves[0]), curves[1]]
    bad[0][3] = {"edge": (0, 1)}
    with pytest.raises(ValueError, match=r"source_curves: point 3"):
        smap.SurfaceMap.create(sphere, sphere, source_curves=bad, target_curves=curves)


def test_pants_decomposition_of_a_closed_genus_2_surface_cuts_around_its_two_handles():
    """Genus 2: one waist shared by two handle pants, each bounded by the waist and its handle
    cycle twice; each pants, counted here, has Euler characteristic -1 and one boundary loop."""
    surface = smap.Mesh.primitive(smap.Primitive.GENUS_G, 16, 2.0)
    with smap.Decomposition.create(surface) as d:
        assert d.pants_count == 2 and d.cycle_count == 3
        kinds = [d.cycle_info(i).kind for i in range(d.cycle_count)]
        assert kinds == [smap.CycleKind.WAIST, smap.CycleKind.HANDLE, smap.CycleKind.HANDLE]
        assert [d.pants_cycles(k) for k in range(2)] == [(0, 1, 1), (0, 2, 2)]
        assert d.cycle_info(1).left == d.cycle_info(1).right == 0
        with d.mesh() as split:
            labels = d.face_pants
            for k in range(2):
                faces = split.triangles[labels == k]
                edges = {}
                for f in faces:
                    for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
                        key = tuple(sorted(e))
                        edges[key] = edges.get(key, 0) + 1
                assert len(np.unique(faces)) - len(edges) + len(faces) == -1
                # The one boundary loop is the waist: every edge with one face here is on it.
                rim = {v for e, n in edges.items() if n == 1 for v in e}
                assert rim == set(d.cycle(0).tolist())
    # The handle order swaps which handle is handle 0: its loops lie on the other side of x = 0.
    with smap.Decomposition.create(surface) as d, smap.Decomposition.create(surface, handle_order=[1, 0]) as e:
        first = d.report()["handles"][0]["a"]
        swapped = e.report()["handles"][0]["a"]
        with d.mesh() as m, e.mesh() as n:
            assert np.sign(m.vertices[first, 0].mean()) == -np.sign(n.vertices[swapped, 0].mean())
    with pytest.raises(ValueError, match="handle order must list each of the 2 handles once"):
        smap.Decomposition.create(surface, handle_order=[0, 0])
    # Mapped onto itself through the decomposition: the identity, certified.
    with smap.SurfaceMap.create(surface, surface, method=smap.MapMethod.PANTS) as f:
        assert f.quality().bijective
        with f.source() as split:
            assert np.max(np.abs(f.image_positions - split.vertices)) < 1e-9


def test_pants_decomposition_and_the_pants_map_of_a_sphere_onto_itself():
    """Five markers on an icosphere: 3 pants, 2 cuts, each pants of Euler characteristic -1
    (counted here); the pants map through them onto the same sphere is the identity."""
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 3, 1.0)
    directions = np.array([[0.3, 0.2, 1.0], [-0.4, 0.1, 0.9], [0.9, -0.3, 0.1], [0.6, -0.7, -0.4], [-0.5, 0.6, -0.7]])
    directions /= np.linalg.norm(directions, axis=1)[:, None]
    markers = [int(np.argmax(sphere.vertices @ d)) for d in directions]
    with smap.Decomposition.create(sphere, markers=markers) as d:
        assert d.pants_count == 3 and d.cycle_count == 7
        kinds = [d.cycle_info(i).kind for i in range(d.cycle_count)]
        assert kinds == [smap.CycleKind.PUNCH] * 5 + [smap.CycleKind.CUT] * 2
        assert d.pants_cycles(0) == (0, 1, 5)
        with d.mesh() as surface:
            labels = d.face_pants
            assert len(labels) == len(surface.triangles)
            for k in range(3):
                faces = surface.triangles[labels == k]
                edges = {tuple(sorted(e)) for f in faces for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))}
                assert len(np.unique(faces)) - len(edges) + len(faces) == -1
            assert np.all(np.isin(d.cycle(5), np.unique(surface.triangles[labels == 0])))
        assert d.report()["pants_count"] == 3
    with pytest.raises(smap.WrongTopology, match="give 1 more marker"):
        smap.Decomposition.create(sphere, markers=markers[:2])
    landmarks = [[m, m] for m in markers]
    with smap.SurfaceMap.create(sphere, sphere, landmarks=landmarks, method=smap.MapMethod.PANTS) as f:
        report = f.report()
        assert report["construction"] == "pants"
        assert report["hexagons"]["count"] == 6
        assert f.quality().bijective
        with f.source() as split:
            assert np.max(np.abs(f.image_positions - split.vertices)) < 1e-9


def test_a_surgery_pair_maps_the_bundled_genus_0_c_onto_the_torus():
    """data/checker_c.glb is the checker torus with a gap, each end capped (genus 0); its two cone
    apexes stand for the squashed torus's handle. The map is certified and its source has two holes
    (the pair's one-rings gone); a torus source is refused."""
    import json
    import os
    data = os.path.join(ROOT, "data")
    c_shape = smap.Mesh.load(os.path.join(data, "checker_c.glb"))
    torus = smap.Mesh.load(os.path.join(data, "squashed_torus.glb"))
    with open(os.path.join(data, "checker_c_to_squashed_torus.landmarks.json")) as f:
        landmarks = json.load(f)
    with open(os.path.join(data, "checker_c.surgery.json")) as f:
        surgery = np.array(json.load(f))
    with smap.SurfaceMap.create(c_shape, torus, landmarks=landmarks, surgery=surgery) as f:
        report = f.report()
        assert report["construction"] == "pants"
        assert report["surgery"]["pairs"][0]["source_vertices"] == surgery[0].tolist()
        q = f.quality()
        assert q.bijective == 1 and q.flipped_triangles == 0
        with f.source() as opened:
            t = opened.topology()
            assert t.genus == 0 and t.boundary_loop_count == 2
        relaxation = report["relaxation"]
        assert relaxation["mean_dilatation_after"] < relaxation["mean_dilatation_before"]
        # One pants on each (the torus's marker has its cap, -1), per triangle of each surface.
        for of_target in (False, True):
            labels = f.face_pants(of_target)
            assert labels.dtype == np.int32 and set(np.unique(labels).tolist()) == {-1, 0}
        assert len(f.face_pants()) == f.source_triangle_count
    # Without the relaxation: certified too, with a larger D'.
    with smap.SurfaceMap.create(c_shape, torus, landmarks=landmarks, surgery=surgery,
                                pants_relaxation_iterations=-1) as composed:
        assert "hexagons" not in composed.report()["relaxation"]
        assert composed.quality().bijective == 1
        assert composed.quality().mean_dilatation > q.mean_dilatation
    with pytest.raises(smap.WrongTopology, match="the source must have genus 0"):
        smap.SurfaceMap.create(torus, torus, landmarks=[[0, 0]], surgery=[[5, 9]])


def test_a_guide_steers_the_cut_of_a_uv_sphere_onto_the_equator():
    """Two markers near each pole of a UV sphere (32 a ring): sketched along half the equator, the
    cut between the pairs runs on the equator's ring (vertices 225 to 256)."""
    sphere = smap.Mesh.primitive(smap.Primitive.UV_SPHERE, 32, 1.0)
    markers = [65, 81, 385, 401]
    sketch = sphere.vertices[225:241]
    with smap.Decomposition.create(sphere, markers=markers, guides=[{"cycle": 4, "points": sketch}]) as d:
        cut = d.cycle(4)
        assert all(225 <= v <= 256 or v >= sphere.vertex_count for v in cut)
    with smap.Decomposition.create(sphere, markers=markers) as d:
        assert not all(225 <= v <= 256 or v >= sphere.vertex_count for v in d.cycle(4))
    with pytest.raises(ValueError, match="guide 0 steers cycle 1"):
        smap.Decomposition.create(sphere, markers=markers, guides=[{"cycle": 1, "points": sketch}])


def test_the_pants_map_takes_guides_for_both_decompositions():
    """The UV sphere onto a finer one, two markers near each pole: the equator sketched on both
    draws the cut (loop 4 of each surface) onto it on both, and the map is certified."""
    a = smap.Mesh.primitive(smap.Primitive.UV_SPHERE, 32, 1.0)
    b = smap.Mesh.primitive(smap.Primitive.UV_SPHERE, 48, 1.0)
    directions = np.array([[0.4, 0, 0.9], [-0.4, 0, 0.9], [0.4, 0, -0.9], [-0.4, 0, -0.9]])
    directions /= np.linalg.norm(directions, axis=1)[:, None]
    landmarks = [[int(np.argmin(np.linalg.norm(m.vertices - d, axis=1))) for m in (a, b)] for d in directions]
    t = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    equator = [{"cycle": 4, "points": np.stack([np.cos(t), np.sin(t), np.zeros_like(t)], axis=1)}]
    with smap.SurfaceMap.create(a, b, landmarks=landmarks, method=smap.MapMethod.PANTS, source_guides=equator,
                                target_guides=equator) as f:
        assert f.quality().bijective == 1
        for of_target, mesh in ((False, a), (True, b)):
            cut = f.loops(of_target)[4]
            assert np.abs(mesh.vertices[cut[cut < mesh.vertex_count], 2]).max() < 0.05
