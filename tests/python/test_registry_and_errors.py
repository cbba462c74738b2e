"""The registry and method table as the command line lists them, and occam.Error's parts."""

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
