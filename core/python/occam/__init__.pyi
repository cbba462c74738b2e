# Typed signatures of the occam package (docs/python.md).
import os
from typing import Any, Callable, Literal, Mapping, Sequence, Union

import numpy as np
import numpy.typing as npt

Value = Union[bool, int, float, str, Sequence[float]]
PathLike = Union[str, os.PathLike]

END_REASONS: list[str]

class Error(Exception):
    key: str | None
    expected: str | None
    suggestion: str | None

def cameras() -> list[str]: ...
def describe(camera: str) -> dict[str, Any]: ...
def methods() -> list[dict[str, Any]]: ...
def vulkan_messages() -> int: ...

class Rays:
    kind: str
    keys: dict[str, Value]
    width: int
    height: int
    origins: npt.NDArray[np.float64]
    directions: npt.NDArray[np.float64]
    pixels: npt.NDArray[np.uint32]
    surface_points: npt.NDArray[np.float32]
    surface_normals: npt.NDArray[np.float32]
    def __len__(self) -> int: ...

class Scene:
    keys: dict[str, Value]
    warnings: list[str]
    bounds: tuple[tuple[float, float, float], float]
    def __init__(
        self,
        object: str | None = ...,
        reflector: str | None = ...,
        eye: Sequence[float] | None = ...,
        **keys: Value,
    ) -> None: ...
    def rays(self, kind: Literal["reflect", "refract"] | None = ..., **keys: Value) -> Rays: ...
    def trace(self, rays: Rays) -> dict[str, np.ndarray]: ...

class Answers:
    method: str
    device: str
    time_ms: float
    timer: str
    t: npt.NDArray[np.float32]
    position: npt.NDArray[np.float32]
    texel: npt.NDArray[np.uint32]
    end_reason: npt.NDArray[np.uint32]
    steps: npt.NDArray[np.uint32]
    cells: npt.NDArray[np.uint32]
    hit: npt.NDArray[np.bool_]
    def __len__(self) -> int: ...

class Impostor:
    camera: str
    keys: dict[str, Value]
    width: int
    height: int
    depth: npt.NDArray[np.float32]
    colour: npt.NDArray[np.float32]
    normal: npt.NDArray[np.float32]
    object: npt.NDArray[np.uint32]
    triangle: npt.NDArray[np.uint32]
    capture_ms: float
    covered_texels: int
    def buffer_address(self, name: str) -> int: ...
    def project(
        self, points: npt.ArrayLike, precision: Literal["double", "float"] = ...
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.bool_]]: ...
    def unproject(
        self,
        pixels: npt.ArrayLike,
        depths: npt.ArrayLike,
        precision: Literal["double", "float"] = ...,
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.bool_]]: ...
    def intersect(
        self,
        rays: Rays,
        method: str = ...,
        device: Literal["vulkan", "cpu"] = ...,
        **knobs: Value,
    ) -> Answers: ...

def capture(
    scene: Scene,
    camera: str = ...,
    resolution: int | None = ...,
    capture: Literal["raster", "exact"] | None = ...,
    **params: Value,
) -> Impostor: ...
def metrics(scene: Scene, rays: Rays, answers: Answers) -> dict[str, Any]: ...
def run(
    descriptor: PathLike,
    results: PathLike = ...,
    set: Mapping[str, Value] | None = ...,
    force: bool = ...,
    progress: Callable[[int, int], None] | None = ...,
) -> dict[str, Any]: ...
def load(results_dir: PathLike, table: str = ...) -> Any: ...
