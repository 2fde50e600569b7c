"""The speed-against-accuracy sweep: frame time and triangles against the error.

Every point of shapes x interpolation x model x resolution x shininess is drawn through our
shaders (fixed window, MSAA off) and measured against the exact reference
(:mod:`vislight.core.reference`, ray-cast once per shape, model and shininess: it does not
depend on the tessellation or the interpolation). A second, smaller sweep (the sphere, the
Phong model, several shininess values, the whole ladder) gives the failure map: for each
interpolation, the coarsest resolution that meets a tolerance as the highlight narrows.
A third sweep takes the number of lights as its axis (the sphere, each interpolation, 1 to
8 point lights around it): what each light costs a frame, and the error it leaves. Last,
``resolution = "auto"`` chooses for every shape, interpolation and shininess of the main
sweep (Phong model, ``[quality]`` defaults: mean error <= 1/255, the outline counted), and
its choice is measured like any point (``sweep = "auto"``): the charts mark it.

Results: ``results.csv`` and ``results.json`` (one row per point; columns named as in the
scene file and the render JSON) and three charts (:mod:`vislight.lab.bench_charts`).
"""

from __future__ import annotations

import platform
import statistics
import time
from dataclasses import dataclass, field

import numpy as np

from vislight.lab.autores import LADDER

SHAPES = ("sphere", "cylinder", "cone", "ellipsoid")
INTERPOLATIONS = ("flat", "vertex", "fragment")
MODELS = ("lambert", "phong", "blinn-phong", "lecture")
SHININESS = (10.0, 200.0)
FAILURE_SHININESS = (5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0)
LIGHT_COUNTS = (1, 2, 4, 8)
LIGHTS_RESOLUTION = 128
#: the tables :func:`write_results` writes into the output folder
RESULT_FILES = {"csv": "results.csv", "json": "results.json"}

#: the columns of results.csv, in order
COLUMNS = (
    "sweep", "shape", "model", "interpolation", "resolution", "shininess", "triangles",
    "first_frame_ms", "median_frame_ms", "frames", "error_mean", "error_rmse", "error_p99",
    "error_max", "pixels", "highlight_ratio", "highlight_distance_px", "reference_ms",
    "width", "height", "lights", "auto_met",
)
#: the model of the auto sweep and of the charts' lines
CHART_MODEL = "phong"


@dataclass
class BenchConfig:
    """What to sweep and how."""

    shapes: tuple[str, ...] = SHAPES
    interpolations: tuple[str, ...] = INTERPOLATIONS
    models: tuple[str, ...] = MODELS
    resolutions: tuple[int, ...] = LADDER
    shininess: tuple[float, ...] = SHININESS
    failure_shininess: tuple[float, ...] = FAILURE_SHININESS
    failure_resolutions: tuple[int, ...] = LADDER
    #: the lights sweep: numbers of lights (an empty tuple skips it)
    light_counts: tuple[int, ...] = LIGHT_COUNTS
    size: tuple[int, int] = (400, 300)
    frames: int = 5
    #: the failure map's criterion: ``error_<metric> <= tolerance`` (1/255); the max error
    #: is what a missed or smeared highlight shows in
    tolerance: float = 8.0
    metric: str = "max"

    @classmethod
    def quick(cls) -> BenchConfig:
        """A small sweep (well under two minutes on two CPU cores)."""
        return cls(
            resolutions=(8, 24, 64, 160),
            failure_shininess=(10.0, 100.0, 1000.0),
            failure_resolutions=(8, 16, 32, 64, 128, 256, 512),
            light_counts=(1, 8),
            size=(240, 180),
            frames=3,
        )

    def points(self) -> int:
        """How many points the two sweeps hold (the failure sweep at most)."""
        main = (len(self.shapes) * len(self.interpolations) * len(self.models)
                * len(self.resolutions) * len(self.shininess))
        fail = len(self.interpolations) * len(self.failure_shininess) * len(
            self.failure_resolutions)
        auto = len(self.shapes) * len(self.interpolations) * len(self.shininess)
        return main + fail + len(self.interpolations) * len(self.light_counts) + auto


def bench_lights(n: int) -> list[dict]:
    """``n`` point lights on a ring above the scene; one is the sweeps' usual light.

    Each has ``1/n`` of the colour, so the sum stays in range as lights are added.
    """
    if n == 1:
        return [{"position": [2.0, 1.0, 3.0]}]
    k = 1.0 / n
    out = []
    for a in np.linspace(0.0, 2.0 * np.pi, n, endpoint=False):
        p = [2.2 * np.cos(a + 0.46), 2.2 * np.sin(a + 0.46), 3.0]
        out.append({"position": [float(x) for x in p], "ambient": [k] * 3,
                    "diffuse": [k] * 3, "specular": [k] * 3})
    return out


def shape_scene(shape: str, size=(400, 300), shininess: float = 10.0, model: str = "phong",
                interpolation: str = "fragment", resolution: int = 32, lights: int = 1):
    """The bench scene of one shape (``ellipsoid`` = a sphere scaled 1, 1, 2)."""
    from vislight.scene import parse_scene

    obj = {"shape": "sphere" if shape == "ellipsoid" else shape, "resolution": resolution,
           "radius": 0.45, "height": 0.9,
           "material": {"ka": [0.1, 0.1, 0.1], "kd": [0.8, 0.3, 0.2], "ks": [0.7, 0.7, 0.7],
                        "shininess": shininess}}
    if shape == "ellipsoid":
        obj["radius"] = 0.3
        obj["transform"] = {"scale": [1.0, 1.0, 2.0]}
    return parse_scene({
        "window": {"size": list(size), "multisamples": 0},
        "camera": {"position": [1.8, 1.2, 1.9], "focal_point": [0, 0, 0],
                   "view_up": [0, 0, 1], "view_angle": 30.0},
        "lights": bench_lights(lights),
        "shading": {"model": model, "interpolation": interpolation},
        "objects": [obj],
    })


def versions(ren_win=None) -> dict[str, str]:
    """Software versions, and the OpenGL renderer string VTK reports."""
    import numpy
    import pyvista

    from vislight import _vtk as vtk
    from vislight._version import __version__

    out = {
        "vislight": __version__,
        "vtk": vtk.vtkVersion.GetVTKVersion(),
        "pyvista": pyvista.__version__,
        "numpy": numpy.__version__,
        "python": platform.python_version(),
        "platform": platform.platform(),
        "renderer": "",
    }
    if ren_win is not None:
        caps = ren_win.ReportCapabilities() or ""
        names = {"opengl renderer string": "renderer", "opengl version string": "opengl",
                 "opengl vendor string": "opengl_vendor"}
        for line in caps.splitlines():
            head, _, value = line.partition(":")
            if head.strip().lower() in names:
                out[names[head.strip().lower()]] = value.strip()
    return out


@dataclass
class BenchResult:
    """Rows, versions and the wall time of a sweep."""

    rows: list[dict] = field(default_factory=list)
    versions: dict[str, str] = field(default_factory=dict)
    seconds: float = 0.0
    config: BenchConfig | None = None


class _Runner:
    """One SceneView per shape; points change the scene by keys (the least work)."""

    def __init__(self, config: BenchConfig, progress=None):
        self.config = config
        self.progress = progress
        self.refs: dict[tuple, object] = {}

    def measure_point(self, view, scene, key_changes, sweep: str, shape: str) -> dict:
        from vislight.core.metrics import compare
        from vislight.core.reference import render_reference
        from vislight.rendering.readback import read_frame

        obj = scene.objects[0]
        sh = scene.shading_for(0)
        view.scene = scene
        for k in key_changes:
            view.apply(k)
        if not view.programs_built():  # a model or light count drawn first: its program
            view.render()  # compiles here, outside the timings
        view.apply("objects.0.resolution")  # fresh geometry: first frame includes the upload
        times = [view.render() for _ in range(max(2, self.config.frames))]
        img, mask = read_frame(view.plotter.ren_win)
        rkey = (shape, sh.model, obj.material.shininess, scene.lights[0].position[0],
                 len(scene.lights))
        if rkey not in self.refs:
            self.refs[rkey] = render_reference(scene)
        ref = self.refs[rkey]
        c = compare(img, mask, ref)
        hl = c.highlights[0] if c.highlights else None
        return {
            "sweep": sweep, "shape": shape, "model": sh.model,
            "interpolation": sh.interpolation, "resolution": int(obj.resolution),
            "shininess": float(obj.material.shininess), "triangles": view.triangles,
            "first_frame_ms": round(times[0], 3),
            "median_frame_ms": round(statistics.median(times[1:]), 3),
            "frames": len(times),
            "error_mean": round(c.error.mean, 4), "error_rmse": round(c.error.rmse, 4),
            "error_p99": round(c.error.p99, 4), "error_max": round(c.error.max, 4),
            "pixels": c.error.pixels,
            "highlight_ratio": round(hl.ratio, 4) if hl else None,
            "highlight_distance_px": round(hl.distance_px, 3) if hl else None,
            "reference_ms": round(ref.ms, 1),
            "width": scene.window.size[0], "height": scene.window.size[1],
            "lights": sum(li.enabled for li in scene.lights),
            "auto_met": None,
        }

    def _tick(self):
        if self.progress is not None:
            self.progress()

    def main_sweep(self, rows: list[dict]) -> None:
        from vislight.rendering.scene_view import SceneView

        cfg = self.config
        for shape in cfg.shapes:
            view = SceneView(shape_scene(shape, cfg.size))
            try:
                view.render()  # compile the program once, outside the timings
                for res in cfg.resolutions:
                    for shin in cfg.shininess:
                        for model in cfg.models:
                            for interp in cfg.interpolations:
                                s = shape_scene(shape, cfg.size, shin, model, interp, res)
                                rows.append(self.measure_point(
                                    view, s, ("shading", "objects.0.material"), "main", shape))
                                self._tick()
            finally:
                view.close()

    def failure_sweep(self, rows: list[dict]) -> None:
        """The sphere with the Phong model: each interpolation up the ladder until it meets."""
        from vislight.rendering.scene_view import SceneView

        cfg = self.config
        view = SceneView(shape_scene("sphere", cfg.size))
        try:
            view.render()
            for interp in cfg.interpolations:
                for shin in cfg.failure_shininess:
                    for k, res in enumerate(cfg.failure_resolutions):
                        s = shape_scene("sphere", cfg.size, shin, "phong", interp, res)
                        row = self.measure_point(view, s, ("shading", "objects.0.material"),
                                                 "failure", "sphere")
                        rows.append(row)
                        self._tick()
                        if row[f"error_{cfg.metric}"] <= cfg.tolerance:
                            for _ in cfg.failure_resolutions[k + 1 :]:
                                self._tick()  # skipped: a coarser one already meets it
                            break
        finally:
            view.close()


    def lights_sweep(self, rows: list[dict]) -> None:
        """The sphere, each interpolation, with 1 .. 8 lights (a program written for each count)."""
        from vislight.rendering.scene_view import SceneView

        cfg = self.config
        if not cfg.light_counts:
            return
        view = SceneView(shape_scene("sphere", cfg.size))
        try:
            view.render()
            for interp in cfg.interpolations:
                for n in cfg.light_counts:
                    s = shape_scene("sphere", cfg.size, 20.0, "phong", interp,
                                    LIGHTS_RESOLUTION, lights=n)
                    rows.append(self.measure_point(
                        view, s, ("shading", "objects.0.material", "lights"), "lights",
                        "sphere"))
                    self._tick()
        finally:
            view.close()


    def auto_sweep(self, rows: list[dict]) -> None:
        """What ``resolution = "auto"`` chooses per shape, interpolation and shininess.

        The Phong model and the ``[quality]`` defaults; the choice is then measured as a
        point (``sweep = "auto"``, ``auto_met`` says whether it met the tolerance).
        """
        from vislight.lab.autores import choose_resolution
        from vislight.rendering.scene_view import SceneView

        cfg = self.config
        for shape in cfg.shapes:
            view = SceneView(shape_scene(shape, cfg.size))
            try:
                view.render()
                for shin in cfg.shininess:
                    for interp in cfg.interpolations:
                        auto = shape_scene(shape, cfg.size, shin, CHART_MODEL, interp, "auto")
                        choice = choose_resolution(auto, 0)
                        s = shape_scene(shape, cfg.size, shin, CHART_MODEL, interp,
                                        choice.resolution)
                        row = self.measure_point(view, s, ("shading", "objects.0.material"),
                                                 "auto", shape)
                        row["auto_met"] = bool(choice.met)
                        rows.append(row)
                        self._tick()
            finally:
                view.close()


def run_bench(config: BenchConfig, progress=None) -> BenchResult:
    """Run the sweeps; ``progress()`` is called once per point (skipped ones too)."""
    from vislight.rendering.scene_view import SceneView

    t0 = time.perf_counter()
    probe = SceneView(shape_scene("sphere", config.size))
    try:
        probe.render()
        vers = versions(probe.plotter.ren_win)
    finally:
        probe.close()
    runner = _Runner(config, progress)
    rows: list[dict] = []
    runner.main_sweep(rows)
    runner.failure_sweep(rows)
    runner.lights_sweep(rows)
    runner.auto_sweep(rows)
    return BenchResult(rows, vers, time.perf_counter() - t0, config)


def coarsest_meeting(rows: list[dict], tolerance: float, metric: str = "mean"
                     ) -> dict[str, dict[float, int | None]]:
    """Failure sweep: the coarsest resolution that meets the tolerance.

    Returns ``{interpolation: {shininess: resolution or None}}`` (None: no ladder step).
    """
    out: dict[str, dict[float, int | None]] = {}
    for r in rows:
        if r["sweep"] != "failure":
            continue
        d = out.setdefault(r["interpolation"], {})
        d.setdefault(r["shininess"], None)
        if r[f"error_{metric}"] <= tolerance:
            cur = d[r["shininess"]]
            d[r["shininess"]] = r["resolution"] if cur is None else min(cur, r["resolution"])
    return out


def output_files(out_dir) -> list:
    """Every file ``vislight bench`` writes into ``out_dir``: the tables, then the charts.

    Known before the sweep, so the command checks them all first
    (:class:`vislight.core.outputs.OutputPlan`) instead of finding one broken after minutes.
    """
    from pathlib import Path

    from vislight.lab.bench_charts import CHART_FILES

    return [Path(out_dir) / name for name in (*RESULT_FILES.values(), *CHART_FILES.values())]


def write_results(result: BenchResult, out_dir) -> dict[str, str]:
    """Write results.csv and results.json (:data:`RESULT_FILES`) into ``out_dir``.

    Returns
    -------
    dict
        Their paths by kind (``csv``, ``json``).
    """
    import csv
    import dataclasses
    import json
    from pathlib import Path

    from vislight.core.atomic_write import atomic_output

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    vkeys = ("vislight", "vtk", "pyvista", "numpy", "python", "renderer")
    csv_path, json_path = out / RESULT_FILES["csv"], out / RESULT_FILES["json"]
    with atomic_output(csv_path) as tmp:
        with open(tmp, "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow([*COLUMNS, *(f"{k}_version" if k != "renderer" else k for k in vkeys)])
            for r in result.rows:
                w.writerow([r.get(c) for c in COLUMNS] + [result.versions.get(k, "")
                                                          for k in vkeys])
    cfg = dataclasses.asdict(result.config) if result.config else {}
    doc = {
        "versions": result.versions,
        "seconds": round(result.seconds, 1),
        "config": cfg,
        "failure_map": {
            k: {str(s): v for s, v in d.items()}
            for k, d in coarsest_meeting(result.rows, cfg.get("tolerance", 1.0),
                                         cfg.get("metric", "mean")).items()
        },
        "rows": [{**r, "renderer": result.versions.get("renderer", "")} for r in result.rows],
    }
    with atomic_output(json_path) as tmp:
        tmp.write_text(json.dumps(doc, indent=1), encoding="utf-8")
    return {"csv": str(csv_path), "json": str(json_path)}
