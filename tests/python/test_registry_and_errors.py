"""The registry and method table as the command line lists them, and occam.Error's parts."""

import numpy as np
import pytest

import occam


def test_cameras_are_the_registrys_and_describe_lists_their_parameters():
    names = occam.cameras()
    assert {"pinhole", "spoc", "graph"} <= set(names)
    spoc = occam.describe("spoc")
    assert spoc["name"] == "spoc" and spoc["summary"]
    rows = {row["name"]: row for row in spoc["parameters"]}
    assert "pole" in rows and rows["pole"]["type"] == "vec3"
    assert all(row["expected"] for row in spoc["parameters"])


def test_methods_list_their_knobs():
    methods = {m["name"]: m for m in occam.methods()}
    assert {"billboard", "envmap", "curve", "hierarchical"} <= set(methods)
    assert "stride_px" in {k["name"] for k in methods["curve"]["knobs"]}
    assert occam.END_REASONS[0] == "hit" and len(occam.END_REASONS) == 6


def test_an_unknown_key_names_itself_what_is_expected_and_the_closest_key():
    with pytest.raises(occam.Error) as e:
        occam.Scene(object="procedural:two_spheres", **{"scene.eye_resolutoin": 64})
    assert e.value.key == "scene.eye_resolutoin"
    assert "eye_resolution" in e.value.expected
    assert e.value.suggestion == "eye_resolution"


def test_a_bad_value_names_its_key_and_the_expected_range():
    with pytest.raises(occam.Error) as e:
        occam.Scene(object="procedural:two_spheres", eye_resolution=-3)
    assert e.value.key == "scene.eye_resolution"
    assert e.value.expected and "integer" in e.value.expected
    with pytest.raises(occam.Error) as e:
        occam.Scene(object="procedural:two_spheres", eye_resolution="big")
    assert e.value.key == "scene.eye_resolution"


def test_a_misspelt_camera_and_method_are_suggested(two_spheres):
    with pytest.raises(occam.Error) as e:
        occam.capture(two_spheres, camera="spok", resolution=32)
    assert e.value.key == "impostor.camera" and e.value.suggestion == "spoc"
    assert "pinhole" in e.value.expected
    impostor = occam.capture(two_spheres, camera="pinhole", resolution=32)
    rays = two_spheres.rays()
    with pytest.raises(occam.Error) as e:
        impostor.intersect(rays, method="hierarchial")
    assert e.value.key == "intersect.method" and e.value.suggestion == "hierarchical"
    assert "curve" in e.value.expected
    with pytest.raises(occam.Error) as e:
        impostor.intersect(rays, method="curve", stride_pz=1)
    assert e.value.key == "intersect.stride_pz" and e.value.suggestion == "stride_px"


def test_a_key_that_would_change_the_scene_belongs_on_the_scene(two_spheres):
    with pytest.raises(occam.Error, match="already") as e:
        occam.capture(two_spheres, camera="pinhole", resolution=32,
                      **{"scene.object": "procedural:torus"})
    assert e.value.key == "scene.object"


def test_none_for_an_object_is_a_type_error_not_a_crash(two_spheres):
    impostor = occam.capture(two_spheres, camera="pinhole", resolution=32)
    rays = two_spheres.rays()
    answers = impostor.intersect(rays)
    for call in (lambda: occam.capture(None), lambda: impostor.intersect(None),
                 lambda: occam.metrics(two_spheres, None, answers),
                 lambda: occam.metrics(two_spheres, rays, None),
                 lambda: two_spheres.trace(None)):
        with pytest.raises(TypeError):
            call()


def test_numpy_values_are_taken_as_the_numbers_they_hold():
    scene = occam.Scene(object="procedural:torus", eye_resolution=np.int64(24),
                        eye=np.array([0.0, 0.5, 5.0]))
    assert scene.keys["scene.eye"] == (0.0, 0.5, 5.0)
    assert scene.keys["scene.eye_resolution"] == 24
    impostor = occam.capture(scene, camera="spoc", resolution=32, widen_fov=np.False_,
                             pole=np.array([0, 0.1, 0], dtype=np.float32))
    assert impostor.keys["spoc.widen_fov"] is False
    with pytest.raises(occam.Error) as e:
        occam.Scene(object="procedural:torus", eye_resolution=2**70)
    assert e.value.key == "scene.eye_resolution"
    with pytest.raises(occam.Error) as e:
        occam.Scene(object="procedural:torus", eye=np.array([1.0, 2.0]))
    assert e.value.key == "scene.eye"


def test_a_misspelt_camera_parameter_is_suggested_from_the_cameras_table(two_spheres):
    with pytest.raises(occam.Error) as e:
        occam.capture(two_spheres, camera="spoc", resolution=32, falloff_radiu=2.0)
    assert e.value.suggestion == "falloff_radius" and "spoc" in e.value.expected


def test_a_key_that_changes_the_scene_is_named(two_spheres):
    with pytest.raises(occam.Error) as e:
        two_spheres.rays(eye_fov_y_deg=30)
    assert e.value.key == "scene.eye_fov_y_deg" and "give scene.eye_fov_y_deg to occam.Scene" in str(e.value)


def test_rays_of_another_scene_are_refused_by_trace(two_spheres):
    other = occam.Scene(object="procedural:torus", eye_resolution=16)
    with pytest.raises(occam.Error, match="another occam.Scene"):
        other.trace(two_spheres.rays())


def test_every_error_has_the_attributes():
    assert occam.Error("raised from Python").key is None
    with pytest.raises(occam.Error) as e:
        occam.load("/nonexistent/results")
    assert e.value.key is None and e.value.suggestion is None
