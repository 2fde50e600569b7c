"""A VTK render measured against the exact reference: coverage, per-term renders, metrics."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from vislight.core.metrics import TERMS, Comparison, compare, compare_lights
from vislight.core.reference import ReferenceImage, render_reference
from vislight.rendering.readback import (
    read_coverage,  # noqa: F401  (imported from here too)
    read_frame,
    read_pixels,
)
from vislight.scene import apply_override


def with_terms(scene, terms: list[str]):
    """The scene with only ``terms`` on, for every object (object overrides included)."""
    out = apply_override(scene, "shading.terms", list(terms))
    for i, obj in enumerate(scene.objects):
        if obj.shading.terms is not None:
            out = apply_override(out, f"objects.{i}.shading.terms", list(terms))
    return out


def term_keys(scene) -> list[str]:
    """The keys to apply to a view after :func:`with_terms` (the least work)."""
    keys = ["shading.terms"]
    keys += [f"objects.{i}.shading" for i, o in enumerate(scene.objects)
             if o.shading.terms is not None]
    return keys


def with_light_alone(scene, j: int):
    """The scene lit by light ``j`` only: the others off, no global ambient or emission."""
    data = scene.model_dump()
    for k, li in enumerate(data["lights"]):
        li["enabled"] = k == j
    data["lighting"]["global_ambient"] = [0.0, 0.0, 0.0]
    for obj in data["objects"]:
        obj["material"]["emission"] = [0.0, 0.0, 0.0]
    return type(scene).model_validate(data)


def render_lights(view) -> dict[int, np.ndarray]:
    """Render the view's scene once per enabled light, alone (uniforms only); restore it."""
    scene = view.scene
    keys = ["lights", "lighting", *(f"objects.{i}.material" for i in range(len(scene.objects)))]
    out = {}
    for j, li in enumerate(scene.lights):
        if not li.enabled:
            continue
        view.scene = with_light_alone(scene, j)
        for k in keys:
            view.apply(k)
        view.render()
        out[j] = read_pixels(view.plotter.ren_win)
    view.scene = scene
    for k in keys:
        view.apply(k)
    return out


@dataclass
class Measurement:
    """A VTK render, its coverage, each term alone, the reference and the comparison."""

    render: np.ndarray
    mask: np.ndarray
    terms: dict[str, np.ndarray]
    reference: ReferenceImage
    comparison: Comparison


def render_terms(view) -> dict[str, np.ndarray]:
    """Render the view's scene once per term (uniforms only), then restore it."""
    scene = view.scene
    out = {}
    for t in TERMS:
        s = with_terms(scene, [t])
        view.scene = s
        for k in term_keys(scene):
            view.apply(k)
        view.render()
        out[t] = read_pixels(view.plotter.ren_win)
    view.scene = scene
    for k in term_keys(scene):
        view.apply(k)
    return out


def measure(scene, base_dir: Path | None = None, view=None, terms: bool = True,
            band: int = 2, file: str | None = None,
            silhouettes: str = "counted") -> Measurement:
    """Render a scene through VTK (our shaders) and the reference; compare them.

    Parameters
    ----------
    scene : Scene
        What to draw.
    base_dir : Path, optional
        Mesh paths are relative to it.
    view : SceneView, optional
        Reuse this view (its scene is replaced by ``scene``); a new offscreen one otherwise.
    terms : bool
        Also render each term alone and measure it, and (with more than one light on)
        each light alone.
    band : int
        Silhouette band left out, pixels.
    file : str, optional
        Named in errors.
    silhouettes : {"counted", "banded"}
        Whether coverage errors count (:func:`vislight.core.metrics.compare`).
    """
    from vislight.rendering.scene_view import SceneView

    reference = render_reference(scene, file=file)
    own = view is None
    if own:
        view = SceneView(scene, base_dir=base_dir)
    else:
        view.set_scene(scene, "")
    try:
        view.render()
        image, mask = read_frame(view.plotter.ren_win)
        term_images = render_terms(view) if terms else {}
        several = sum(li.enabled for li in scene.lights) > 1
        light_images = render_lights(view) if terms and several else {}
    finally:
        if own:
            view.close()
    comp = compare(image, mask, reference, band, term_images, silhouettes)
    comp.lights = compare_lights(light_images, mask, reference, band, silhouettes)
    return Measurement(image, mask, term_images, reference, comp)
