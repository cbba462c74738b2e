"""Shared fixtures of the Python module's tests: the source tree, the built `occam` binary and a
small two-spheres scene (the quickstart's occluded scene at a low eye resolution)."""

import os
import pathlib

import pytest

import occam

SOURCE = pathlib.Path(os.environ.get("OCCAM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE


@pytest.fixture(scope="session")
def occam_binary():
    binary = os.environ.get("OCCAM_BINARY")
    if not binary:
        pytest.fail("OCCAM_BINARY names the built occam program (CTest sets it)")
    return binary


@pytest.fixture(scope="session")
def two_spheres():
    return occam.Scene(object="procedural:two_spheres", eye_resolution=64)


@pytest.fixture(scope="session", autouse=True)
def no_validation_messages():
    """With OCCAM_VALIDATION=1 (the test command sets it), Vulkan says nothing of the calls."""
    yield
    assert occam.vulkan_messages() == 0
