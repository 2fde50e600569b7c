"""resolution = "auto": the choice meets the tolerance with few triangles, for every shipped scene.

The shipped scenes are checked at a window whose longer side is 320 px (the "full size" of
this test), with the choice probed at half that and confirmed at full size;
``benchmarks/autores_targets.py`` reports the same figures at the scenes' own window sizes,
against a full integer search, for every shape and interpolation.
"""

from __future__ import annotations

import pytest

from vislight.core.errors import VislightError
from vislight.core.resources import SCENES_DIR
from vislight.lab.autores import LADDER, ObjectProbe, choose_resolution, probe_size
from vislight.scene import apply_override, load_scene, parse_scene

pytestmark = pytest.mark.render  # every test here measures renders

SCENES = sorted(SCENES_DIR.glob("*.toml"))


def _cases():
    for path in SCENES:
        scene = load_scene(path)
        for i, obj in enumerate(scene.objects):
            if obj.shape != "mesh":
                yield pytest.param(path, i, id=f"{path.stem}-{i}")


@pytest.mark.slow
@pytest.mark.parametrize(("path", "index"), list(_cases()))
def test_auto_meets_tolerance_within_110_percent_of_the_integer_minimum(path, index):
    scene = load_scene(path)
    full = probe_size(scene, 320)
    scene = apply_override(scene, "window.size", list(full))
    choice = choose_resolution(scene, index, size=probe_size(scene, 160))
    tol, metric = scene.quality.tolerance, scene.quality.metric
    probe = ObjectProbe(scene, index, full)
    try:
        stats, tris = probe.error(choice.resolution)
        # every resolution with fewer than 1/1.10 of the choice's triangles, down to 0.7x
        # the resolution (the error is not monotone, so each one, not a bisection)
        cheaper = []
        for res in range(max(LADDER[0], int(0.7 * choice.resolution)), choice.resolution):
            s, n = probe.error(res)
            if n * 1.10 < tris and s.metric(metric) <= tol:
                cheaper.append((res, n, round(s.metric(metric), 3)))
    finally:
        probe.close()
    assert choice.met
    assert stats.metric(metric) <= tol, (choice.summary(), stats)
    assert not cheaper, (choice.summary(), cheaper)


def test_choice_follows_tolerance_and_shininess():
    base = {"window": {"size": [200, 150]},
            "objects": [{"shape": "sphere", "resolution": "auto",
                         "material": {"shininess": 20.0}}]}
    s = parse_scene(base)
    loose = choose_resolution(apply_override(s, "quality.tolerance", 3.0), 0)
    tight = choose_resolution(apply_override(s, "quality.tolerance", 0.6), 0)
    assert loose.met and tight.met
    assert loose.resolution < tight.resolution
    # Gouraud needs a finer mesh than Phong shading for the same mean error
    vertex = choose_resolution(apply_override(s, "shading.interpolation", "vertex"), 0)
    fragment = choose_resolution(s, 0)
    assert vertex.resolution > fragment.resolution
    assert [r for r, _ in loose.tried][: len(LADDER[:2])] == list(LADDER[:2])


def test_p99_metric_asks_for_more():
    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": "auto"}]})
    mean = choose_resolution(s, 0)
    p99 = choose_resolution(apply_override(s, "quality.metric", "p99"), 0)
    assert p99.metric == "p99" and mean.metric == "mean"
    assert p99.resolution >= mean.resolution
    assert p99.error <= s.quality.tolerance


def test_auto_counts_the_outline_a_viewer_sees():
    """The default sphere at 400x300: the choice meets the tolerance with its faceted
    outline counted (the banded figure, which hides it, picked a mesh 1.05/255 off)."""
    from vislight.core.metrics import counted_pixels, error_stats
    from vislight.rendering.readback import read_frame

    s = load_scene(SCENES_DIR / "default.toml")
    s = apply_override(s, "window.size", [400, 300])
    s = apply_override(s, "objects.0.resolution", "auto")
    counted = choose_resolution(s, 0)
    banded = choose_resolution(apply_override(s, "quality.silhouettes", "banded"), 0)
    assert counted.met and counted.silhouettes == "counted"
    assert banded.silhouettes == "banded" and "(banded)" in banded.summary()
    assert banded.resolution < counted.resolution
    probe = ObjectProbe(s, 0, (400, 300))
    try:
        for choice, meets in ((counted, True), (banded, False)):
            probe.error(choice.resolution)
            img, mask = read_frame(probe._view.plotter.ren_win)
            # counted independently: every pixel the exact sphere or the mesh covers, the
            # band only either side of the exact outline
            e = error_stats(img, probe.reference.image,
                            counted_pixels(mask, probe.reference.mask, 2)).mean
            assert (e <= s.quality.tolerance) == meets, (choice.summary(), e)
    finally:
        probe.close()


def test_unreachable_tolerance_reports_a_miss():
    s = parse_scene({"window": {"size": [160, 120]}, "quality": {"tolerance": 0.05},
                     "shading": {"interpolation": "flat"},
                     "objects": [{"shape": "sphere", "resolution": "auto",
                                  "material": {"shininess": 100.0}}]})
    c = choose_resolution(s, 0)
    assert not c.met
    assert c.resolution == LADDER[-1]
    assert c.error > 0.05 and "MISSES" in c.summary()


def test_scene_view_uses_the_choice(render):
    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": "auto"}]})
    _, view = render(s)
    assert view.objects[0].resolution == choose_resolution(s, 0).resolution


def test_choices_are_cached():
    s = parse_scene({"window": {"size": [160, 120]},
                     "objects": [{"shape": "cylinder", "resolution": "auto"}]})
    a = choose_resolution(s, 0)
    b = choose_resolution(s, 0)
    assert a is b
    c = choose_resolution(apply_override(s, "objects.0.material.shininess", 90.0), 0)
    assert c is not a


def test_object_out_of_view_takes_the_coarsest():
    s = parse_scene({"window": {"size": [160, 120]},
                     "objects": [{"shape": "sphere", "center": [0, 0, 50.0],
                                  "resolution": "auto"}]})
    assert choose_resolution(s, 0).resolution == LADDER[0]


def test_mesh_auto_is_an_error(tmp_path):
    (tmp_path / "t.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    s = parse_scene({"objects": [{"shape": "mesh", "path": str(tmp_path / "t.obj"),
                                  "resolution": "auto"}]})
    with pytest.raises(VislightError, match="analytic shape"):
        choose_resolution(s, 0)


def test_shipped_scene_uses_auto():
    s = load_scene(SCENES_DIR / "auto_resolution.toml")
    assert all(o.resolution == "auto" for o in s.objects)


class _FakeProbe:
    """An object whose error is a given function of the resolution (no rendering)."""

    curve = staticmethod(lambda res: 1.0)

    def __init__(self, scene, index, size=None, band=None):
        from types import SimpleNamespace

        import numpy as np

        self.metric = "mean"
        self.reference = SimpleNamespace(mask=np.ones((2, 2), bool))

    def error(self, res):
        from types import SimpleNamespace

        e = self.curve(res)
        return SimpleNamespace(pixels=1, metric=lambda _m, e=e: e), res * res

    def close(self):
        pass


def test_search_finds_the_integer_minimum_of_a_non_monotone_error(monkeypatch):
    import vislight.lab.autores as autores

    # meets from 40 up, and also at 37 (a dip: the parity of the rings, say), not at 38, 39
    def curve(res):
        return 0.9 if res >= 40 or res == 37 else 1.2

    monkeypatch.setattr(_FakeProbe, "curve", staticmethod(curve))
    monkeypatch.setattr(autores, "ObjectProbe", _FakeProbe)
    s = parse_scene({"window": {"size": [160, 120]},
                     "objects": [{"shape": "sphere", "resolution": "auto",
                                  "material": {"shininess": 33.0}}]})
    c = choose_resolution(s, 0, confirm=False)
    assert c.met and c.resolution == 37, c.tried
    # the bisection alone lands on 40 (ladder 32 fails, 48 meets); the look below finds 37
    assert (40, 0.9) in c.tried
