#!/usr/bin/env python3
"""A pinhole and a SPOC impostor of the two-spheres scene answer the same reflected rays: which
eye pixels each covers, side by side (docs/python.md).

    PYTHONPATH=build/release/python python3 experiments/python_example.py --out coverage.png
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import occam  # noqa: E402

# What each eye pixel shows: no reflector, nothing to reflect, an answer within the hit
# tolerance of the exact hit (covered), one farther (a wrong surface), none (missed).
LABELS = ["no ray", "no truth hit", "covered", "wrong surface", "missed"]
COLOURS = np.array([[1, 1, 1], [0.85, 0.85, 0.85], [0.2, 0.6, 0.3], [0.9, 0.6, 0.1],
                    [0.8, 0.2, 0.2]])


def coverage_image(rays, truth, impostor, answers, tolerance):
    """Each eye pixel's class (LABELS), from the exact hits and the answers: covered as the
    metrics count it, within the hit tolerance and on the truth's own object."""
    image = np.zeros(rays.width * rays.height, dtype=int)
    near = np.linalg.norm(answers.position - truth["position"], axis=1) <= tolerance
    same_object = impostor.object.ravel()[answers.texel] == truth["object"] + 1
    classes = np.where(~truth["hit"], 1,
                       np.where(~answers.hit, 4, np.where(near & same_object, 2, 3)))
    image[rays.pixels] = classes
    return image.reshape(rays.height, rays.width)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="python_example.png", help="the figure to write")
    args = parser.parse_args()

    # The quickstart's occluded scene: the front sphere hides part of the back one from a pinhole
    # at the impostor centre. The SPOC's setting is the quickstart's for this scene.
    scene = occam.Scene(object="procedural:two_spheres", eye_resolution=160)
    rays = scene.rays()
    truth = scene.trace(rays)
    impostors = {
        "pinhole": occam.capture(scene, camera="pinhole", resolution=256),
        "spoc": occam.capture(scene, camera="spoc", resolution=256, profile="bump",
                              displacement=0.5, falloff_radius=3.0, pole=[0.4, 0.15, 0.05],
                              ramp_start=-0.3, ramp_end=0.3),
    }
    figure, axes = plt.subplots(1, 2, figsize=(9, 4.8), constrained_layout=True)
    for ax, (name, impostor) in zip(axes, impostors.items()):
        answers = impostor.intersect(rays, method="hierarchical")
        m = occam.metrics(scene, rays, answers)
        classes = coverage_image(rays, truth, impostor, answers, m["hit_tolerance_world"])
        # The figure shows what the metrics count.
        assert (classes == 2).sum() == m["covered"], (name, (classes == 2).sum(), m["covered"])
        ax.imshow(COLOURS[classes], interpolation="nearest")
        ax.set_title(f"{name}: coverage {m['coverage']:.3f}, "
                     f"hidden {m['hidden_covered']}/{m['hidden_truth_hits']}")
        ax.set_axis_off()
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for c in COLOURS[1:]]
    figure.legend(handles, LABELS[1:], loc="lower center", ncol=4, frameon=False)
    figure.suptitle("Eye pixels of the mirror sphere's reflection, hierarchical search")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    figure.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
