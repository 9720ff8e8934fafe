"""Curve signatures, matching and the shape distance through the Python package."""
import math

import numpy as np
import pytest

import smap
from helpers import plane_section


def uv_sphere_parallel(resolution, band):
    return np.arange(resolution) + 1 + (band - 1) * resolution


def test_circles_on_a_round_sphere_have_moebius_equivalent_signatures():
    sphere = smap.Mesh.primitive(smap.Primitive.UV_SPHERE, 48, 1.0)
    a = smap.Signature.compute(sphere, uv_sphere_parallel(48, 6), samples=256, marker=0)
    b = smap.Signature.compute(sphere, uv_sphere_parallel(48, 14), samples=256, marker=0)
    assert a.info.closed_surface == 1 and a.info.sample_count == 256
    samples = a.samples
    assert np.all(np.diff(samples) > 0) and samples[-1] - samples[0] < 2 * math.pi
    assert np.mean(a.density) == pytest.approx(1.0, abs=1e-9)
    fit = smap.signature_distance(a, b)
    assert fit.distance < 0.02 and fit.converged == 1
    # A change no Moebius map undoes stays visible, through the sample-array form.
    t = 2 * math.pi * np.arange(256) / 256
    bent = samples + 0.05 * np.sin(3 * t)
    assert smap.signature_distance(samples, bent).distance > 0.02
    copy = smap.Signature.from_samples(samples)
    assert smap.signature_distance(a, copy).distance < 1e-9


def test_weil_petersson_metric_gives_the_known_norm_of_a_wiggle():
    # Psi2 = Psi1 + eps sin(k Psi1): phi - id = eps sin(k theta), d_WP = eps sqrt((k^3 - k) / 4).
    t = 2 * math.pi * np.arange(512) / 512
    psi1 = t + 0.3 * np.sin(t)
    for k in (2, 5):
        psi2 = psi1 + 0.01 * np.sin(k * psi1)
        wp = smap.signature_distance(psi1, psi2, metric=smap.SignatureMetric.WEIL_PETERSSON).distance
        expected = 0.01 * math.sqrt((k ** 3 - k) / 4)
        assert abs(wp - expected) < 1e-3 * expected
    with pytest.raises(smap.InvalidArgument, match="options.metric 9"):
        smap.signature_distance(psi1, psi2, metric=9)


def test_bad_curves_raise_with_the_position_named():
    sphere = smap.Mesh.primitive(smap.Primitive.UV_SPHERE, 32, 1.0)
    curve = uv_sphere_parallel(32, 5)
    curve[[3, 7]] = curve[[7, 3]]
    with pytest.raises(smap.InvalidArgument, match="not joined by an edge"):
        smap.Signature.compute(sphere, curve)
    torus = smap.Mesh.primitive(smap.Primitive.TORUS, 24, 1.0, 0.4)
    with pytest.raises(smap.WrongTopology, match="genus 1"):
        smap.Signature.compute(torus, [0, 1, 2])


def test_assignment_matches_brute_force_and_match_curves_finds_the_identity():
    rng = np.random.default_rng(3)
    from itertools import permutations
    for _ in range(20):
        cost = rng.uniform(0, 10, size=(4, 4))
        columns, total = smap.assignment(cost)
        best = min(sum(cost[i, p[i]] for i in range(4)) for p in permutations(range(4)))
        assert total == pytest.approx(best, abs=1e-12)
        assert sorted(columns) == [0, 1, 2, 3]
    sphere = smap.Mesh.primitive(smap.Primitive.UV_SPHERE, 32, 1.0)
    curves = [smap.Signature.compute(sphere, uv_sphere_parallel(32, band), samples=128) for band in (4, 9)]
    cost, matched, total = smap.match_curves(curves, curves)
    assert cost.shape == (2, 2) and list(matched) == [0, 1] and total < 1e-8


def test_shape_distance_is_small_for_a_rescaled_copy_of_each_genus_and_refuses_mixed_genera():
    a = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 3, 1.0)
    b = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 4, 3.0)
    c = smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 32, 2.0, 1.0, 1.0)
    same, other = smap.shape_distance(a, b), smap.shape_distance(a, c)
    assert same.distance < 0.2 * other.distance
    assert same.distance == pytest.approx(math.sqrt(same.energy))
    torus = smap.Mesh.primitive(smap.Primitive.TORUS, 48, 1.0, 0.4)
    fine_torus = smap.Mesh.primitive(smap.Primitive.TORUS, 72, 2.0, 0.8)
    thin_torus = smap.Mesh.primitive(smap.Primitive.TORUS, 48, 1.0, 0.25)
    assert smap.shape_distance(torus, fine_torus).distance < 0.2 * smap.shape_distance(torus, thin_torus).distance
    with pytest.raises(smap.WrongTopology, match="genus 0 and 1"):
        smap.shape_distance(a, torus)
    # Representations computed once give the same distances.
    ra, rb, rt = (smap.Representation.create(m) for m in (a, b, torus))
    assert rt.genus == 1 and ra.genus == 0
    assert ra.distance(rb).distance == same.distance
    with pytest.raises(smap.WrongTopology, match="genus 0 and 1"):
        ra.distance(rt)


def test_a_polyline_across_the_edges_of_a_round_sphere_has_a_moebius_signature():
    # Every plane section of a round sphere is a circle, whose signature is a Moebius map (the C++
    # suite measures 4.7e-4 at these 642 vertices, falling under refinement).
    sphere = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 3, 1.0)
    normal = np.array([0.3, 0.2, 1.0]) / np.linalg.norm([0.3, 0.2, 1.0])
    points = plane_section(sphere, normal, 0.3)
    section = smap.Signature.compute_polyline(sphere, points)
    identity = smap.Signature.from_samples(2 * math.pi * np.arange(512) / 512)
    assert smap.signature_distance(identity, section).distance < 2e-3
    plus, minus = section.curve_angles
    assert len(plus) == len(points) and len(minus) == len(points) and np.all(np.diff(plus) > 0)
    assert 0 <= section.info.marker < 642
    # Through vertices only it is the vertex cycle's signature, bit for bit.
    ring = uv_sphere_parallel(32, 5)
    uv = smap.Mesh.primitive(smap.Primitive.UV_SPHERE, 32, 1.0)
    cycle = smap.Signature.compute(uv, ring)
    polyline = smap.Signature.compute_polyline(uv, [{"vertex": int(v)} for v in ring])
    assert np.array_equal(cycle.samples, polyline.samples)
    bad = list(points)
    bad[2] = {"edge": (points[2]["edge"][0], 641 if points[2]["edge"][0] != 641 else 640), "t": 0.5}
    with pytest.raises(smap.InvalidArgument, match=r"point 2 \(edge"):
        smap.Signature.compute_polyline(sphere, bad)
