"""`vislight paraview`: our lighting in ParaView (pvbatch), on one rank and on two.

The ParaView renders are an outside check of the generator: a different VTK (ParaView
5.11's), a different mapper (ParaView's representation, which may shift and scale the
coordinates), the GLX window under Xvfb, and for two ranks IceT compositing. They must
agree with `vislight render` within a mean of 0.5/255 over interior pixels (both
silhouettes eroded by 2 px). Skipped, with the reason, where Debian's ``paraview`` package
is not installed (scripts/setup.sh installs it).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

from vislight.cli import main as cli_main
from vislight.core.metrics import erode
from vislight.core.resources import SCENES_DIR
from vislight.rendering.paraview_shaders import paraview_replacements, record_uniforms
from vislight.rendering.shader import PROGRAMS, glsl
from vislight.scene import load_scene

pytestmark = pytest.mark.render  # the generator tessellates through VTK, pvbatch renders

ANALYTIC = [p for p in sorted(SCENES_DIR.glob("*.toml"))
            if all(o.shape != "mesh" for o in load_scene(p).objects)]
PVBATCH = shutil.which("pvbatch")
needs_paraview = pytest.mark.skipif(
    PVBATCH is None, reason="ParaView is not installed (Debian: apt-get install paraview)")
TIMES: dict[str, float] = {}


_DISPLAY: list[str] = []  # the private X server of this module, once started


@pytest.fixture(scope="module", autouse=True)
def _private_xvfb():
    """One Xvfb for ParaView's GLX windows, on a display number no one else uses.

    ``-noreset``: by default Xvfb resets when its last client disconnects, and a client
    that connects during the reset is dropped. pvbatch opens the display, closes it and
    reopens it 0.4 ms later, so without it one pvbatch in a few failed with "bad X server
    connection" (``benchmarks/xvfb_reset.py`` shows the race; docs/testing.md).
    """
    xvfb = shutil.which("Xvfb")
    if PVBATCH is None or xvfb is None:
        yield
        return
    proc = None
    for n in range(400 + os.getpid() % 300, 1000):
        if os.path.exists(f"/tmp/.X{n}-lock") or os.path.exists(f"/tmp/.X11-unix/X{n}"):
            continue
        proc = subprocess.Popen([xvfb, f":{n}", "-screen", "0", "1280x1024x24", "-nolisten",
                                 "tcp", "-noreset"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):
            if os.path.exists(f"/tmp/.X11-unix/X{n}") or proc.poll() is not None:
                break
            time.sleep(0.05)
        if proc.poll() is None:
            _DISPLAY.append(f":{n}")
            break
    try:
        yield
    finally:
        _DISPLAY.clear()
        if proc is not None and proc.poll() is None:
            proc.terminate()
            proc.wait(timeout=10)


def _pv_env() -> dict:
    env = dict(os.environ)
    env.pop("VTK_DEFAULT_OPENGL_WINDOW", None)  # ours asks for EGL; ParaView's is GLX
    # Open MPI's hwloc GL plugin connects to displays :0-:9 (other processes' X servers) in
    # every pvbatch; without it pvbatch touches only the display it is given
    env["HWLOC_COMPONENTS"] = "-gl"
    if _DISPLAY:
        env["DISPLAY"] = _DISPLAY[0]
        env.pop("XAUTHORITY", None)
    return env


def _pvbatch(cmd: list[str], tmp_path, timeout: int = 240) -> dict:
    """Run a pvbatch command line (under Xvfb); return the JSON line the script prints."""
    if not _DISPLAY and not os.environ.get("DISPLAY"):
        cmd = ["xvfb-run", "-a", "-s", "-noreset -screen 0 1280x1024x24", *cmd]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                          env=_pv_env(), cwd=tmp_path)
    wall = time.perf_counter() - t0
    # a GLSL error makes pvbatch crash with no picture: the exit code says so
    errors = [ln for ln in proc.stderr.splitlines() if "ERR|" in ln or "rror" in ln]
    assert proc.returncode == 0, (cmd, proc.returncode, errors[:20] or proc.stderr[-3000:])
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    assert lines, proc.stdout[-2000:]
    out = json.loads(lines[-1])
    out["wall_s"] = wall
    return out


def _interior_error(a_path, b_path) -> tuple[float, int]:
    a = np.asarray(Image.open(a_path).convert("RGB"), float)
    b = np.asarray(Image.open(b_path).convert("RGB"), float)
    assert a.shape == b.shape
    where = erode(a.sum(2) > 0, 2) & erode(b.sum(2) > 0, 2)
    return float(np.abs(a - b)[where].mean()), int(where.sum())


def _generate(scene_path, tmp_path, *extra) -> str:
    script = tmp_path / f"{scene_path.stem}.py"
    assert cli_main(["paraview", str(scene_path), "-o", str(script), *extra]) == 0
    return str(script)


# -- the generator (no ParaView needed) --------------------------------------------------
def test_replacements_are_our_glsl_files_with_the_uniforms_baked_in():
    scene = load_scene(SCENES_DIR / "ellipsoid.toml")
    from vislight.core.transforms import object_matrix

    world = object_matrix(scene.objects[0])
    reps = paraview_replacements(scene, 0, world)
    values, per_eye, program = record_uniforms(scene, 0, world)
    assert per_eye == {"vlViewToRel", "vlLightGeom", "vlViewer"}
    # pvbatch draws surfaces without a geometry shader: that stage's pass-throughs stay out
    drawn = [p for p in PROGRAMS[program] if p[0] != "geometry"]
    assert len(reps) == len(drawn)
    for rep, (stage, tag, _first, files) in zip(reps, drawn):
        assert rep["type"] == stage and rep["original"] == tag
        for f in files:  # every shipped GLSL file, verbatim: one set of sources
            assert glsl(f) in rep["replacement"]
    text = "\n".join(r["replacement"] for r in reps)
    for name in values:  # no uniform is left for ParaView to set
        assert f"uniform {name}" not in text
        baked = rf"const \w+ {name}(_w)?(\[\d+\])? = |#define {name} "
        assert re.search(baked, text), name
    # the shininess and the normal matrix of the (1, 1, 3) scale are baked in
    assert "const float vlShininess = 30.0;" in text
    assert "const mat4 vlLightGeom[8] = mat4[8](mat4(" in text  # the lights, view space
    assert "const vec4 vlViewer = vec4(0.0, 0.0, 0.0, 1.0);" in text  # a local viewer: a flag


def test_vertex_and_flat_scenes_use_the_gouraud_flat_program():
    scene = load_scene(SCENES_DIR / "three_spheres.toml")
    import numpy as np

    names = [paraview_replacements(scene, i, np.eye(4))[0]["replacement"] for i in range(3)]
    assert all(glsl("gouraud_flat_vs_dec.glsl") in n for n in names[:2])
    assert glsl("phong_vs_dec.glsl") in names[2]
    assert "const int vlInterp = 0;" in names[0] and "const int vlInterp = 1;" in names[1]


def test_the_data_are_split_into_pieces_holding_every_triangle(tmp_path):
    from vislight import _vtk as vtk

    _generate(SCENES_DIR / "default.toml", tmp_path, "--pieces", "3")
    data = tmp_path / "default_data"
    cells = []
    for k in range(3):
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(str(data / f"object0_{k}.vtp"))
        r.Update()
        out = r.GetOutput()
        assert out.GetPointData().GetNormals() is not None
        cells.append(out.GetNumberOfCells())
    assert sum(cells) == 3968 and min(cells) > 1000  # 64 segments: 3,968 triangles
    assert (data / "object0.pvtp").read_text().count("<Piece ") == 3


def test_the_script_turns_fxaa_off_and_knows_its_pieces(tmp_path, capsys):
    """pvbatch's default FXAA blurs silhouettes, a spot's cutoff ring and flat facets (on
    default.toml up to 71/255, 1,351 pixels over 2/255): the script turns it off; the
    message counts the pieces written, not the ones asked for."""
    script = _generate(SCENES_DIR / "default.toml", tmp_path, "--pieces", "5")
    text = open(script).read()
    assert "view.UseFXAA = 0" in text
    assert "PIECES = [5]" in text and "TRIANGLES = [3968]" in text
    out = capsys.readouterr().out
    assert "in 5 pieces each;" in out
    tiny = tmp_path / "tiny.toml"
    tiny.write_text('[[objects]]\nshape = "sphere"\nresolution = 13\n')
    _generate(tiny, tmp_path, "--pieces", "1024")
    out = capsys.readouterr().out
    assert "130 triangles in 130 pieces each (not 1024:" in out and "in 1024" not in out


def test_what_paraview_does_not_carry_is_a_warning(tmp_path, capsys):
    scene = tmp_path / "s.toml"
    scene.write_text('[window]\nmultisamples = 4\n[arrows]\nshow = true\n'
                     '[[objects]]\nshape = "sphere"\nresolution = 8\n')
    _generate(scene, tmp_path)
    err = capsys.readouterr().err
    assert "[arrows]" in err and "window.multisamples = 4 is not exported" in err
    _generate(SCENES_DIR / "default.toml", tmp_path)
    assert "warning" not in capsys.readouterr().err


def test_bad_pieces_is_one_line(capsys):
    assert cli_main(["paraview", str(SCENES_DIR / "default.toml"), "--pieces", "0"]) == 2
    assert "--pieces" in capsys.readouterr().err


# -- ParaView itself ------------------------------------------------------------------------
@needs_paraview
@pytest.mark.slow
@pytest.mark.parametrize("scene_path", ANALYTIC, ids=[p.stem for p in ANALYTIC])
def test_pvbatch_agrees_with_vislight_render(scene_path, tmp_path):
    script = _generate(scene_path, tmp_path)
    out = _pvbatch([PVBATCH, script, "--screenshot", str(tmp_path / "pv.png")], tmp_path)
    TIMES[f"pvbatch {scene_path.stem}"] = out["seconds"]
    assert out["ranks"] == 1
    ours = tmp_path / "ours.png"
    assert cli_main(["render", str(scene_path), "-o", str(ours)]) == 0
    err, pixels = _interior_error(tmp_path / "pv.png", ours)
    assert pixels > 20000
    assert err <= 0.5, f"{scene_path.stem}: mean {err:.3f}/255 over {pixels} interior pixels"
    # with FXAA off the whole picture agrees, silhouettes and spot rings included
    a = np.asarray(Image.open(tmp_path / "pv.png").convert("RGB"), int)
    b = np.asarray(Image.open(ours).convert("RGB"), int)
    assert np.abs(a - b).max() <= 1, f"{scene_path.stem}: max {np.abs(a - b).max()}/255"


@needs_paraview
@pytest.mark.slow
def test_two_ranks_give_the_same_picture_as_one(tmp_path):
    mpiexec = shutil.which("mpiexec")
    if mpiexec is None:
        pytest.skip("mpiexec is not installed (Debian's paraview brings Open MPI's)")
    scene = SCENES_DIR / "three_spheres.toml"
    script = _generate(scene, tmp_path)
    one = _pvbatch([PVBATCH, script, "--screenshot", str(tmp_path / "one.png")], tmp_path)
    root = ["--allow-run-as-root"] if os.geteuid() == 0 else []
    two = _pvbatch([mpiexec, *root, "-n", "2", PVBATCH, script, "--report-ranks",
                    "--screenshot", str(tmp_path / "two.png")], tmp_path, timeout=400)
    assert two["ranks"] == 2
    # the data really are split: the ranks' ids over the first object's points are 0 and 1
    assert two["process_id_range"] == [0.0, 1.0]
    a = np.asarray(Image.open(tmp_path / "one.png").convert("RGB"), int)
    b = np.asarray(Image.open(tmp_path / "two.png").convert("RGB"), int)
    assert np.abs(a - b).max() <= 1, "IceT's composite differs from the one-rank picture"
    TIMES["pvbatch 1 rank three_spheres"] = one["seconds"]
    TIMES["mpiexec -n 2 pvbatch three_spheres"] = two["seconds"]
    print(f"\npvbatch, three_spheres: 1 rank {one['seconds']:.2f} s (process "
          f"{one['wall_s']:.1f} s); 2 ranks {two['seconds']:.2f} s (process "
          f"{two['wall_s']:.1f} s)", file=sys.stderr)


VARIANTS = {
    # mirrored, sheared and scaled, drawn flat (the face normal through vlFaceToObject and
    # vlFaceNormalMatrix) beside the lecture's model with the naive normal matrix
    "mirrored-sheared-flat": ["objects.1.transform.scale=[-1.3, 0.8, 0.6]",
                              "objects.1.transform.shear=[0.3, 0.0, 0.0]",
                              "objects.1.shading.interpolation=flat"],
    # a directional light, Blinn-Phong, Gouraud
    "directional-blinn-vertex": ["light.type=directional", "light.direction=[1.0, -1.0, -2.0]",
                                 "objects.1.shading.model=blinn-phong",
                                 "objects.1.shading.interpolation=vertex"],
}


@needs_paraview
@pytest.mark.parametrize("variant", list(VARIANTS))
def test_transforms_lights_and_models_stay_lit_our_way(variant, tmp_path):
    sets = [a for kv in VARIANTS[variant] for a in ("--set", kv)]
    scene_path = SCENES_DIR / "lecture_vs_corrected.toml"
    script = _generate(scene_path, tmp_path, *sets)
    _pvbatch([PVBATCH, script, "--screenshot", str(tmp_path / "pv.png")], tmp_path)
    ours = tmp_path / "ours.png"
    assert cli_main(["render", str(scene_path), "-o", str(ours), *sets]) == 0
    err, pixels = _interior_error(tmp_path / "pv.png", ours)
    assert pixels > 20000 and err <= 0.5, f"{variant}: mean {err:.3f}/255"


@needs_paraview
@pytest.mark.slow
def test_a_pvpython_client_renders_through_a_pvserver(tmp_path):
    # pvserver cannot be bound to loopback only: server and client run in a private
    # network namespace (no one else can reach the port); the server renders, as on a
    # cluster, and exits when the client disconnects
    unshare, pvserver = shutil.which("unshare"), shutil.which("pvserver")
    if unshare is None or pvserver is None:
        pytest.skip("needs unshare and pvserver")
    if subprocess.run([unshare, "-n", "true"], capture_output=True).returncode != 0:
        pytest.skip("unshare -n is not permitted here (needs root or user namespaces)")
    script = _generate(SCENES_DIR / "default.toml", tmp_path)
    log = tmp_path / "server.log"
    shell = (
        "ip link set lo up; "
        f"{pvserver} --server-port=11171 > {log} 2>&1 & "
        f"for i in $(seq 200); do grep -q Accepting {log} && break; sleep 0.1; done; "
        f"pvpython {script} --server localhost:11171 --screenshot {tmp_path / 'remote.png'}; "
        "rc=$?; wait; exit $rc"
    )
    out = _pvbatch([unshare, "-n", "sh", "-c", shell], tmp_path)
    assert "Client connected" in log.read_text()
    ours = tmp_path / "ours.png"
    assert cli_main(["render", str(SCENES_DIR / "default.toml"), "-o", str(ours)]) == 0
    err, pixels = _interior_error(tmp_path / "remote.png", ours)
    assert pixels > 100000 and err <= 0.5, err
    print(f"\npvserver + pvpython client, default scene: {out['seconds']:.2f} s", file=sys.stderr)
