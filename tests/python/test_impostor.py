"""Impostors from Python: images that are views of the library's buffers, the camera's projection
over arrays, and the CPU and Vulkan searches answering alike."""

import numpy as np
import pytest

import occam


@pytest.fixture(scope="module")
def large_pinhole(two_spheres):
    return occam.capture(two_spheres, camera="pinhole", resolution=1024)


def test_a_1024_depth_image_is_a_view_of_the_librarys_buffer(large_pinhole):
    depth = large_pinhole.depth
    assert depth.shape == (1024, 1024) and depth.dtype == np.float32
    assert depth.base is large_pinhole and not depth.flags.owndata
    assert depth.ctypes.data == large_pinhole.buffer_address("depth")
    again = large_pinhole.depth
    assert again.ctypes.data == depth.ctypes.data and np.shares_memory(again, depth)
    for name in ("colour", "normal", "object", "triangle"):
        assert getattr(large_pinhole, name).ctypes.data == large_pinhole.buffer_address(name)
    with pytest.raises(ValueError):
        depth[0, 0] = 1.0  # read-only: the pyramid and device buffers were built from it


def test_covered_texels_unproject_and_project_back_to_themselves(large_pinhole):
    covered = np.argwhere(large_pinhole.object > 0)
    assert len(covered) > 1000
    pick = covered[:: max(1, len(covered) // 500)]
    pixels = pick[:, ::-1].astype(np.float64) + 0.5  # (x, y) texel centres
    depths = large_pinhole.depth[pick[:, 0], pick[:, 1]].astype(np.float64)
    points, valid = large_pinhole.unproject(pixels, depths)
    assert valid.all()
    again, again_depth, ok = large_pinhole.project(points)
    assert ok.all()
    np.testing.assert_allclose(again, pixels, atol=1e-6)
    np.testing.assert_allclose(again_depth, depths, rtol=1e-9)
    f_pixels, _, f_ok = large_pinhole.project(points, precision="float")
    assert f_ok.all() and np.abs(f_pixels - pixels).max() < 1e-2


def test_the_cpu_and_vulkan_searches_answer_the_same_rays_alike(two_spheres):
    impostor = occam.capture(two_spheres, camera="spoc", resolution=128,
                             profile="bump", displacement=0.5, falloff_radius=3.0)
    rays = two_spheres.rays()
    assert len(rays) > 100 and rays.origins.shape == (len(rays), 3)
    np.testing.assert_allclose(np.linalg.norm(rays.directions, axis=1), 1.0, atol=1e-12)
    cpu = impostor.intersect(rays, method="hierarchical", device="cpu")
    gpu = impostor.intersect(rays, method="hierarchical", device="vulkan")
    assert cpu.hit.sum() > 10
    same = (cpu.hit == gpu.hit) & (cpu.end_reason == gpu.end_reason)
    assert same.mean() >= 0.99
    both = cpu.hit & gpu.hit
    assert np.abs(cpu.t[both] - gpu.t[both]).max() < 1e-3
    assert set(np.unique(cpu.end_reason)) <= set(range(len(occam.END_REASONS)))


def test_the_exact_trace_hits_the_object_where_the_impostor_does(two_spheres):
    rays = two_spheres.rays()
    truth = two_spheres.trace(rays)
    impostor = occam.capture(two_spheres, camera="pinhole", resolution=256)
    answers = impostor.intersect(rays, method="hierarchical", device="cpu")
    assert truth["hit"].sum() > 10
    both = truth["hit"] & answers.hit
    assert both.sum() > 0.5 * truth["hit"].sum()
    err = np.linalg.norm(truth["position"][both] - answers.position[both], axis=1)
    assert np.median(err) < 0.05 * two_spheres.bounds[1]
    assert (truth["t"][~truth["hit"]] == 0).all() and np.isfinite(truth["t"]).all()


def test_refracted_rays_come_from_a_scene_made_for_them():
    glass = occam.Scene(object="procedural:two_spheres", eye_resolution=48, rays="refract")
    rays = glass.rays()
    assert rays.kind == "refract" and len(rays) > 100
    impostor = occam.capture(glass, camera="pinhole", resolution=64)
    answers = impostor.intersect(rays, method="curve")
    assert 0 < occam.metrics(glass, rays, answers)["coverage"] <= 1
    with pytest.raises(occam.Error) as e:
        occam.Scene(object="procedural:two_spheres", eye_resolution=48).rays(kind="refract")
    assert e.value.key == "scene.rays" and e.value.expected == "reflect"


def test_envmap_is_answered_from_the_impostors_scene(two_spheres):
    impostor = occam.capture(two_spheres, camera="pinhole", resolution=64)
    rays = two_spheres.rays()
    answers = impostor.intersect(rays, method="envmap")
    assert answers.method == "envmap" and answers.hit.sum() > 10
    m = occam.metrics(two_spheres, rays, answers)
    # A cube map answers a direction, not a point: it colours the reflection, covering nothing.
    assert m["method"] == "envmap" and m["rays"] == len(rays) and m["coverage"] == 0


def test_ssr_is_not_an_impostors_method(two_spheres):
    impostor = occam.capture(two_spheres, camera="pinhole", resolution=32)
    with pytest.raises(occam.Error, match="eye's own buffer"):
        impostor.intersect(two_spheres.rays(), method="ssr")


def test_unproject_checks_the_depths_shape(large_pinhole):
    with pytest.raises(occam.Error, match="depths"):
        large_pinhole.unproject(np.zeros((2, 2)), np.zeros((2, 1)))
    with pytest.raises(occam.Error, match="depths"):
        large_pinhole.unproject(np.zeros((2, 2)), np.zeros(3))


def test_a_capture_that_covers_nothing_warns(two_spheres):
    with pytest.warns(UserWarning, match="covers no texel"):
        empty = occam.capture(two_spheres, camera="pinhole", resolution=32, fx=1e-6)
    assert empty.covered_texels == 0
    assert occam.capture(two_spheres, camera="pinhole", resolution=32).covered_texels > 0


def test_the_objects_say_what_they_are(two_spheres):
    impostor = occam.capture(two_spheres, camera="pinhole", resolution=32)
    rays = two_spheres.rays()
    answers = impostor.intersect(rays, method="curve", device="cpu")
    assert "two_spheres" in repr(two_spheres) and "reflect" in repr(two_spheres)
    assert f"{len(rays)} reflected rays" in repr(rays)
    assert f"32x32, {impostor.covered_texels} texels covered" in repr(impostor)
    assert f"{answers.hit.sum()} of {len(rays)} rays hit" in repr(answers)
