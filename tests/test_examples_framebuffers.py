"""The framebuffer tutorial ports in examples/ (render to texture, shadow map, MSAA
resolve) render, and render what Mesa renders.

Each example's main(canvas) runs unchanged on pygl and on the reference adapter
(conformance/reference.py, Mesa's GL through EGL), compared by image_compare's rule:
interiors within 1/255, edge pixels within one sample of four."""
import numpy as np
import pytest

import pygl
from examples import msaa_resolve, render_to_texture, shadow_map
from image_compare import assert_antialiased_match, edge_pixels

EXAMPLES = {
    "render_to_texture": (lambda c: render_to_texture.main(c, frames=3, deltaTime=0.5),
                          (320, 240)),
    "shadow_map": (lambda c: shadow_map.main(c, frames=2, deltaTime=0.5), (320, 240)),
    "msaa_resolve": (msaa_resolve.main, (160, 120)),
}


def render(canvas_cls, name):
    main, (w, h) = EXAMPLES[name]
    canvas = canvas_cls(w, h)
    main(canvas)
    return canvas.to_numpy()


def test_render_to_texture_shows_the_inner_cube():
    img = render(pygl.Canvas, "render_to_texture").astype(int)
    assert tuple(img[2, 2]) == (255, 255, 255, 255)           # cleared to white
    blue = (img[..., 2] == 255) & (img[..., 0] == 0) & (img[..., 1] == 0)
    assert blue.sum() > 3000          # the texture's blue clear on the outer cube
    gray = (abs(img[..., 0] - img[..., 1]) < 3) & (img[..., 0] > 40) & (img[..., 0] < 220)
    assert gray.sum() > 200           # the inner cube's checker texture


def test_shadow_map_darkens_the_ground_behind_the_cube():
    img = render(pygl.Canvas, "shadow_map").astype(int)
    lit = (img[..., :3] == (128, 128, 255)).all(axis=2)       # the plane: 0.5, 0.5, 1
    shadow = (img[..., :3] == (51, 51, 102)).all(axis=2)      # 0.4 of it, in shadow
    cube = (img[..., :3] == (255, 128, 128)).all(axis=2)      # the cube's lit top
    assert lit.sum() > 10000 and shadow.sum() > 500 and cube.sum() > 100


def test_msaa_resolve_differs_from_one_sample_on_edges_only():
    main, (w, h) = EXAMPLES["msaa_resolve"]
    images = []
    for samples in (4, 0):
        canvas = pygl.Canvas(w, h)
        msaa_resolve.main(canvas, samples=samples)
        images.append(canvas.to_numpy().astype(int))
    msaa, single = images
    assert tuple(msaa[0, 0]) == (26, 26, 26, 255)             # the clear colour
    differ = np.abs(msaa - single).max(axis=2) > 0
    # the star's edges (7 points, 14 long edges) blend; its interior does not change
    assert differ.sum() > 300
    # (edge_pixels: a 3x3 spread above 8 levels, image_compare's edge rule)
    assert not (differ & ~edge_pixels(single.astype(np.uint8))).any()


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_example_matches_mesa(name, reference_canvas):
    assert_antialiased_match(render(pygl.Canvas, name), render(reference_canvas, name))


def test_msaa_resolve_edges_are_antialiased(reference_canvas):
    # on the reference too: edge pixels take intermediate values (1/4 steps)
    img = render(reference_canvas, "msaa_resolve").astype(int)
    star = np.abs(img[..., :3] - 26).max(axis=2) > 0
    assert 0 < star.mean() < 0.8
