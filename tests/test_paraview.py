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


def _piece_boxes(data_dir, stem, count):
    from vislight import _vtk as vtk

    boxes, cells = [], 0
    for k in range(count):
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(str(data_dir / f"{stem}_{k}.vtp"))
        r.Update()
        b = np.array(r.GetOutput().GetBounds()).reshape(3, 2)
        boxes.append(b)
        cells += r.GetOutput().GetNumberOfCells()
    return boxes, cells


def _volume(b):
    return float(np.prod(np.clip(b[:, 1] - b[:, 0], 0.0, None)))


def test_pieces_of_a_shuffled_mesh_are_compact_blocks(tmp_path):
    """A mesh whose faces come in random order: cut by index, each of 4 pieces spans the
    whole box (the split by index it replaces: each piece 1.00 of its volume); split in
    space, each holds 0.255 of it and two overlap only by the thin slabs the
    triangles that cross a cut plane make."""
    import pyvista as pv

    from vislight.core.geometry import TriMesh
    from vislight.rendering.paraview_data import spatial_pieces, write_pieces

    sphere = pv.Sphere(radius=1.0, theta_resolution=80, phi_resolution=80).triangulate()
    faces = sphere.faces.reshape(-1, 4)[:, 1:]
    faces = faces[np.random.default_rng(3).permutation(len(faces))]
    mesh = TriMesh(points=np.asarray(sphere.points, float), faces=faces,
                   normals=np.asarray(sphere.point_normals, float))
    write_pieces(tmp_path / "m.pvtp", mesh, np.eye(4), pieces=4)
    boxes, cells = _piece_boxes(tmp_path, "m", 4)
    assert cells == len(faces)
    whole = _volume(np.array(sphere.bounds).reshape(3, 2))
    for b in boxes:
        assert _volume(b) <= 0.4 * whole, _volume(b) / whole
    for i in range(4):
        for j in range(i + 1, 4):
            both = np.column_stack([np.maximum(boxes[i][:, 0], boxes[j][:, 0]),
                                    np.minimum(boxes[i][:, 1], boxes[j][:, 1])])
            assert _volume(both) <= 0.05 * whole, (i, j, _volume(both) / whole)
    # the sizes are as even as the runs by index were, and every face is in one piece
    parts = spatial_pieces(np.random.default_rng(0).normal(size=(1001, 3)), 7)
    assert sorted(len(p) for p in parts) == [143] * 7
    assert np.array_equal(np.sort(np.concatenate(parts)), np.arange(1001))
    assert len(spatial_pieces(np.zeros((5, 3)), 1024)) == 5  # never an empty piece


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


@needs_paraview
@pytest.mark.slow
@pytest.mark.parametrize("scene_name", ["three_lights", "spotlight"])
def test_the_lights_stay_in_the_world_when_the_camera_turns(scene_name, tmp_path):
    """The shaders were written for the scene's camera; the script is then run with the
    camera moved (as a user turns it in the GUI). The lights are ParaView lights fixed in
    the world, so the picture is ``vislight render``'s from the moved camera, highlights
    and spot cones included (had they followed the camera, as the light kit and the baked
    lights did, the highlights would have turned with it)."""
    scene_path = SCENES_DIR / f"{scene_name}.toml"
    script = _generate(scene_path, tmp_path)
    moved = [2.0, 0.6, 1.4] if scene_name == "three_lights" else [1.4, -1.2, 1.6]
    text = open(script).read()
    camera = re.search(r"^CAMERA = (.*)$", text, re.M)
    new = json.loads(camera[1])
    new["position"] = moved
    with open(script, "w") as f:
        f.write(text.replace(camera[0], "CAMERA = " + json.dumps(new)))
    _pvbatch([PVBATCH, script, "--screenshot", str(tmp_path / "pv.png")], tmp_path)
    ours = tmp_path / "ours.png"
    assert cli_main(["render", str(scene_path), "-o", str(ours),
                     "--set", f"camera.position={moved}"]) == 0
    a = np.asarray(Image.open(tmp_path / "pv.png").convert("RGB"), int)
    b = np.asarray(Image.open(ours).convert("RGB"), int)
    assert np.abs(a - b).max() <= 1, f"{scene_name}: max {np.abs(a - b).max()}/255"
    # and the camera did move: the scene camera's picture is another one
    first = tmp_path / "first.png"
    assert cli_main(["render", str(scene_path), "-o", str(first)]) == 0
    c = np.asarray(Image.open(first).convert("RGB"), int)
    assert np.abs(a - c).mean() > 5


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



@needs_paraview
@pytest.mark.slow
def test_a_reverse_connection_with_a_connect_id(tmp_path):
    """The server opens no port: the client listens (``--reverse PORT``), a ``pvserver
    --reverse-connection`` connects to it, and both carry the same ``--connect-id``. A
    server with another id is turned away (it exits at once); the client goes on waiting,
    so it is stopped here. In a private network namespace, as the test above."""
    unshare, pvserver = shutil.which("unshare"), shutil.which("pvserver")
    pvpython = shutil.which("pvpython")
    if unshare is None or pvserver is None or pvpython is None:
        pytest.skip("needs unshare, pvserver and pvpython")
    if subprocess.run([unshare, "-n", "true"], capture_output=True).returncode != 0:
        pytest.skip("unshare -n is not permitted here (needs root or user namespaces)")
    script = _generate(SCENES_DIR / "default.toml", tmp_path)
    client_log, wrong_log, right_log = (tmp_path / f"{n}.log" for n in ("client", "wrong",
                                                                         "right"))
    server = f"{pvserver} --reverse-connection --client-host=localhost --server-port=11172"
    shell = (
        "ip link set lo up; "
        f"{pvpython} --connect-id=4242 {script} --reverse 11172 "
        f"--screenshot {tmp_path / 'reverse.png'} > {client_log} 2>&1 & client=$!; "
        f"for i in $(seq 300); do grep -q Accepting {client_log} && break; sleep 0.1; done; "
        # first a server with another id: it must give up, and the client draw nothing
        f"{server} --connect-id=7 > {wrong_log} 2>&1; "
        f"sleep 1; test -e {tmp_path / 'reverse.png'} && exit 3; "
        f"{server} --connect-id=4242 > {right_log} 2>&1 & "
        "wait $client; rc=$?; wait; cat " f"{client_log}; exit $rc"
    )
    out = _pvbatch([unshare, "-n", "sh", "-c", shell], tmp_path)
    assert "Client connected" not in wrong_log.read_text()
    assert "Client connected" in right_log.read_text()
    ours = tmp_path / "ours.png"
    assert cli_main(["render", str(SCENES_DIR / "default.toml"), "-o", str(ours)]) == 0
    a = np.asarray(Image.open(tmp_path / "reverse.png").convert("RGB"), int)
    b = np.asarray(Image.open(ours).convert("RGB"), int)
    assert np.abs(a - b).max() <= 1, np.abs(a - b).max()
    print(f"\nreverse connection, default scene: {out['seconds']:.2f} s", file=sys.stderr)

# -- the ParaView GUI ----------------------------------------------------------------------
PARAVIEW = shutil.which("paraview")


def _gui_env(tmp_path, **extra) -> dict:
    """A private settings folder: the user's own ParaView settings stay untouched, and the
    Welcome dialog (modal on a first start: it holds back a --state until it is closed)
    is off."""
    env = _pv_env()
    version = subprocess.run([PARAVIEW, "--version"], capture_output=True, text=True,
                             env=env, timeout=60).stdout.split()[-1]
    config = tmp_path / "config"
    (config / "ParaView").mkdir(parents=True, exist_ok=True)
    (config / "ParaView" / f"ParaView{version}.ini").write_text(
        "[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
    env.update(HOME=str(tmp_path), XDG_CONFIG_HOME=str(config), **extra)
    return env


def _needs_the_gui():
    from PIL import features

    if PARAVIEW is None or not _DISPLAY:
        pytest.skip("needs the paraview GUI and a private Xvfb")
    if not features.check("xcb"):
        pytest.skip("Pillow is built without XCB: it cannot grab the X screen")


def _packed(rgb: np.ndarray) -> np.ndarray:
    return (rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]


def _watch_the_gui(args, env, tmp_path, batch_png, screenshot=None, timeout=120,
                   prefix=()):
    """Start ``paraview ARGS`` and grab the X screen until it shows the object lit as
    pvbatch drew it: at least half as many screen pixels in the colours of pvbatch's
    object pixels as pvbatch has object pixels (the GUI's view is smaller than the scene's
    window: 844x527 on a 1280x1024 screen, 0.77 of them). A black view, or a view in no
    layout, shows none. ``prefix``: a command that execs ParaView (the same process, so
    the test stops ParaView itself), e.g. into a pvserver's network namespace. Returns the
    last screen grab."""
    from PIL import ImageGrab

    batch = np.asarray(Image.open(batch_png).convert("RGB"), np.int64)
    drawn = batch.sum(2) > 0
    colours = np.unique(_packed(batch)[drawn])
    proc = subprocess.Popen([*prefix, PARAVIEW, *args], env=env, cwd=tmp_path,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    hits, screen = 0, None
    try:
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < timeout and proc.poll() is None:
            time.sleep(1.0)
            if screenshot is not None and not screenshot.exists():
                continue
            screen = np.asarray(ImageGrab.grab(xdisplay=env["DISPLAY"]).convert("RGB"),
                                np.int64)
            hits = int(np.isin(_packed(screen), colours).sum())
            if hits >= 0.5 * drawn.sum():
                break
    finally:
        proc.terminate()
        log = proc.communicate(timeout=30)[0].decode(errors="replace")
    Image.fromarray(screen.astype(np.uint8) if screen is not None
                    else np.zeros((1, 1, 3), np.uint8)).save(tmp_path / "screen.png")
    assert hits >= 0.5 * drawn.sum(), (f"the GUI shows {hits} pixels of the object's colours "
                                       f"(pvbatch: {drawn.sum()})", log[-3000:])
    return screen


def _view_on_screen(screen: np.ndarray) -> np.ndarray:
    """The active render view's pixels in a screen grab of the GUI: inside its frame, which
    ParaView 5.11 draws as 2 px of pure blue and 1 px of the widget's grey."""
    blue = (screen[..., 0] == 0) & (screen[..., 1] == 0) & (screen[..., 2] == 255)
    ys, xs = np.nonzero(blue)
    assert len(ys), "no active view's frame on the screen"
    y0, y1, x0, x1 = ys.min(), ys.max(), xs.min(), xs.max()
    # a frame: blue all round (a stray blue pixel would make a box of no frame)
    assert (blue[[y0, y0 + 1, y1 - 1, y1], x0:x1 + 1].all()
            and blue[y0:y1 + 1, [x0, x0 + 1, x1 - 1, x1]].all()), (y0, y1, x0, x1)
    return screen[y0 + 3:y1 - 2, x0 + 3:x1 - 2]


def _render_at_view_size(scene_path, view, out_png, *extra) -> np.ndarray:
    """``vislight render`` of the scene at the size of the GUI's view (ParaView's view
    angle is vertical, as vislight's: the same camera at another aspect)."""
    size = f"{view.shape[1]}x{view.shape[0]}"
    assert cli_main(["render", str(scene_path), "-o", str(out_png), "--size", size,
                     *extra]) == 0
    return np.asarray(Image.open(out_png).convert("RGB"), int)


@needs_paraview
@pytest.mark.slow
@pytest.mark.parametrize("how", ["--script", "--state=OUT.py", "--state=OUT.pvsm"])
def test_the_paraview_gui_opens_the_export(how, tmp_path):
    """As a ParaView user opens it: ``paraview --script=OUT.py`` (Python gives such a script
    no ``__file__``: here the export was moved after it was written, so the script finds
    itself by the GUI's command line), ``paraview --state=OUT.py``, and the state file
    ``pvbatch OUT.py --state OUT.pvsm`` writes. The view is in the layout, lit, and (where
    the script runs in the GUI) the screenshot it writes when asked is pvbatch's picture."""
    _needs_the_gui()
    written = tmp_path / "written"
    written.mkdir()
    script = _generate(SCENES_DIR / "default.toml", written)
    batch_png = tmp_path / "batch.png"
    extra = ["--state", str(tmp_path / "OUT.pvsm")] if how.endswith(".pvsm") else []
    out = _pvbatch([PVBATCH, script, "--screenshot", str(batch_png), *extra], tmp_path)
    assert out["gui"] is False
    gui_png = tmp_path / "gui.png"
    env = _gui_env(tmp_path, VISLIGHT_PARAVIEW_SCREENSHOT=str(gui_png))
    if how == "--script":
        moved = tmp_path / "moved"
        written.rename(moved)  # the path written into the script (ORIGIN) is gone
        args = [f"--script={moved / 'default.py'}"]
    elif how == "--state=OUT.py":
        args = [f"--state={script}"]
    else:
        args = [f"--state={out['state']}"]
    _watch_the_gui(args, env, tmp_path, batch_png,
                   screenshot=None if how.endswith(".pvsm") else gui_png)
    if how.endswith(".pvsm"):
        assert not gui_png.exists()  # a state file writes no screenshot
        return
    a = np.asarray(Image.open(batch_png).convert("RGB"), int)
    b = np.asarray(Image.open(gui_png).convert("RGB"), int)
    assert a.shape == b.shape and np.abs(a - b).max() <= 1, np.abs(a - b).max()


@needs_paraview
@pytest.mark.slow
def test_the_gui_writes_no_screenshot_unless_asked(tmp_path):
    """In the GUI the script leaves the picture to the user: no OUT.png appears (pvbatch
    writes one), and it does not overwrite one that is there."""
    _needs_the_gui()
    script = _generate(SCENES_DIR / "default.toml", tmp_path)
    batch_png = tmp_path / "batch.png"
    _pvbatch([PVBATCH, script, "--screenshot", str(batch_png)], tmp_path)
    mine = tmp_path / "default.png"
    mine.write_bytes(b"mine")
    env = _gui_env(tmp_path)
    env.pop("VISLIGHT_PARAVIEW_SCREENSHOT", None)
    _watch_the_gui([f"--script={script}"], env, tmp_path, batch_png)
    assert mine.read_bytes() == b"mine"


@needs_paraview
@pytest.mark.slow
@pytest.mark.parametrize("renders", ["client", "server"])
def test_the_paraview_gui_opens_the_export_through_a_pvserver(renders, tmp_path):
    """A ParaView user's GUI connected to a running pvserver (``paraview
    --server-url=cs://HOST:PORT --script=OUT.py``): the data are read on the server (the
    GUI is started with the export's data folder hidden from it by an empty tmpfs in a
    mount namespace of its own), the shaders by the GUI, which sets them on the
    representation. ``client``: ParaView's default for small data, the geometry is sent to
    the GUI and drawn there; ``server``: remote rendering (``RemoteRenderThreshold`` 0),
    the server draws and sends the image, as on a cluster (its log says which). The GUI's
    own view on the screen is ``vislight render``'s picture at that view's size, and the
    screenshot the script writes when asked is pvbatch's and ``vislight render``'s: max
    1/255. Server and GUI share a private network namespace, as in the pvpython test."""
    _needs_the_gui()
    unshare, nsenter = shutil.which("unshare"), shutil.which("nsenter")
    pvserver = shutil.which("pvserver")
    if unshare is None or nsenter is None or pvserver is None:
        pytest.skip("needs unshare, nsenter (util-linux) and pvserver")
    if subprocess.run([unshare, "-n", "-m", "true"], capture_output=True).returncode != 0:
        pytest.skip("unshare -n -m is not permitted here (needs root)")
    t0 = time.perf_counter()
    scene = SCENES_DIR / "default.toml"
    export = tmp_path / "export"
    export.mkdir()
    script = _generate(scene, export)
    batch_png = tmp_path / "batch.png"
    _pvbatch([PVBATCH, script, "--screenshot", str(batch_png)], tmp_path)
    gui_png = tmp_path / "gui.png"
    env = _gui_env(tmp_path, VISLIGHT_PARAVIEW_SCREENSHOT=str(gui_png))
    if renders == "server":  # a vtkSMSettings file: the GUI's Settings > Render View
        (tmp_path / "config" / "ParaView" / "ParaView-UserSettings.json").write_text(
            json.dumps({"settings": {"RenderViewSettings": {"RemoteRenderThreshold": 0.0}}}))
    server_env = {**_pv_env(), "PARAVIEW_LOG_RENDERING_VERBOSITY": "INFO"}  # logs renders
    log = tmp_path / "server.log"
    with open(log, "wb") as out:  # unshare and sh exec: server.pid is pvserver's
        server = subprocess.Popen(
            [unshare, "-n", "sh", "-c", 'ip link set lo up && exec "$0" --server-port=11173',
             pvserver], stdout=out, stderr=subprocess.STDOUT, env=server_env, cwd=tmp_path)
    try:
        for _ in range(600):
            if "Accepting" in log.read_text(errors="replace") or server.poll() is not None:
                break
            time.sleep(0.1)
        assert server.poll() is None, log.read_text(errors="replace")[-3000:]
        # the GUI in the server's network namespace, the data folder hidden from it; each
        # command execs the next, so the process the test stops is ParaView
        into = [nsenter, f"--net=/proc/{server.pid}/ns/net", unshare, "-m", "sh", "-c",
                'mount -t tmpfs vislight "$0" && exec "$@"', str(export / "default_data")]
        screen = _watch_the_gui(["--server-url=cs://localhost:11173", f"--script={script}"],
                                env, tmp_path, batch_png, screenshot=gui_png, prefix=into)
    finally:
        try:  # the server exits when its client goes
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            server.terminate()
            server.wait(timeout=30)
    text = log.read_text(errors="replace")
    assert "Client connected" in text, text[-3000:]
    assert ("use_distributed_rendering=1" in text) == (renders == "server"), text[-3000:]
    # the data stayed where they were written (the tmpfs hid them from the GUI alone)
    assert (export / "default_data" / "object0.pvtp").is_file()
    view = _view_on_screen(screen)
    ours = _render_at_view_size(scene, view, tmp_path / "ours_view.png")
    off = np.abs(view - ours).max(axis=2)
    assert off.max() <= 1, f"the GUI's view: max {off.max()}/255, {(off > 1).sum()} pixels"
    a = np.asarray(Image.open(batch_png).convert("RGB"), int)
    b = np.asarray(Image.open(gui_png).convert("RGB"), int)
    ours_png = tmp_path / "ours.png"
    assert cli_main(["render", str(scene), "-o", str(ours_png)]) == 0
    c = np.asarray(Image.open(ours_png).convert("RGB"), int)
    assert a.shape == b.shape and np.abs(a - b).max() <= 1, np.abs(a - b).max()
    assert np.abs(b - c).max() <= 1, np.abs(b - c).max()
    print(f"\nthe GUI through a pvserver ({renders} renders), default scene: view "
          f"{view.shape[1]}x{view.shape[0]} max {off.max()}/255, mean "
          f"{np.abs(view - ours).mean():.6f}/255; screenshot against pvbatch max "
          f"{np.abs(a - b).max()}/255, against vislight render max {np.abs(b - c).max()}/255; "
          f"{time.perf_counter() - t0:.1f} s", file=sys.stderr)


# -- the macro: vislight's lighting on the user's own pipeline -------------------------------
def _macro(tmp_path):
    import importlib.util

    path = tmp_path / "vislight_lighting.py"
    assert cli_main(["paraview", "default", "--macro", str(path)]) == 0
    spec = importlib.util.spec_from_file_location("vislight_lighting", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # no ParaView needed until apply()
    return path, module


def _numbers(line: str) -> np.ndarray:
    """The numbers of ``const TYPE NAME = VALUE;`` (a scalar, or one vecN(...))."""
    body = line.split("=", 1)[1].strip().rstrip(";")
    inner = re.search(r"\(([^()]*)\)", body)
    return np.array([float(x) for x in (inner[1] if inner else body).split(",")])


@pytest.mark.parametrize("model", ["lambert", "phong", "blinn-phong", "lecture"])
def test_the_macro_writes_the_constants_vislight_uploads(model, tmp_path):
    """The macro's constants for a material and two ParaView lights (a coloured point light,
    a spot) against :func:`uniforms_for` of the scene that says the same: lights with no
    ambient colour, the light's colour for diffuse and specular, VTK's attenuation 1, 0, 0
    and spot exponent 1. The oracle is vislight's own uniforms, not the macro's code."""
    from vislight.scene.schema import Scene
    from vislight.scene.uniforms import uniforms_for, value

    _, macro = _macro(tmp_path)
    ka, kd, ks, e, ga = [0.2, 0.1, 0.05], [0.8, 0.3, 0.2], [0.6, 0.5, 0.4], [0.05, 0.0, 0.1], \
        [0.3, 0.2, 0.1]
    lights = [("point", [0.9, 0.8, 0.7], -2.0),
              ("spot", [0.5, 0.6, 0.7], float(np.cos(np.radians(25.0))))]
    got = macro.glsl_constants(model, "fragment", ka, kd, ks, e, 35.0, ga, True, False, lights)
    scene = Scene.model_validate({
        "objects": [{"shape": "sphere", "material": {"ka": ka, "kd": kd, "ks": ks,
                                                     "emission": e, "shininess": 35.0}}],
        "shading": {"model": model},
        "lighting": {"global_ambient": ga, "local_viewer": False, "two_sided": True},
        "lights": [{"type": "point", "ambient": [0, 0, 0], "diffuse": lights[0][1],
                    "specular": lights[0][1]},
                   {"type": "spot", "direction": [0, 0, -1], "spot_cutoff": 25.0,
                    "spot_exponent": 1.0, "ambient": [0, 0, 0], "diffuse": lights[1][1],
                    "specular": lights[1][1]}]})
    want = uniforms_for(scene, 0, np.zeros(3))
    for name in ("vlModel", "vlShininess", "vlBaseColor", "vlBaseAmbient", "vlLightCount",
                 "vlTwoSided", "vlNormalMode"):
        assert np.allclose(_numbers(got[name]), np.ravel(value(want, name))), name
    # the light colours, column by column (GLSL order), all 8 slots
    mine = np.array([[float(x) for x in c.split(",")] for c in
                     re.findall(r"mat4\(([^()]*)\)", got["vlLightColor"])])
    assert np.allclose(mine.reshape(8, 4, 4), value(want, "vlLightColor"))
    # the cone and attenuation columns of the geometry (its first column comes from VTK)
    geom = np.array([[float(x) for x in c.split(",")] for c in
                     re.findall(r"mat4\(([^()]*)\)", got["vlLightGeomBaked"])])
    assert np.allclose(geom.reshape(8, 4, 4)[:, 1:3, 3], value(want, "vlLightGeom")[:, 1:3, 3])
    assert np.allclose(geom.reshape(8, 4, 4)[:, 2, :3], value(want, "vlLightGeom")[:, 2, :3])
    assert got["vlViewer"] == "const vec4 vlViewer = vec4(0.0, 0.0, 1e+15, 0.0);"


def test_the_macro_carries_our_glsl_and_refuses_bad_properties(tmp_path):
    path, macro = _macro(tmp_path)
    text = path.read_text()
    compile(text, str(path), "exec")
    assert 'MODEL = "phong"' in text and "KD = [0.8, 0.3, 0.2]" in text  # default.toml's
    reps = json.loads(macro.replacements([("point", [1.0, 1.0, 1.0], -2.0)]))
    for stage, _tag, _first, files in PROGRAMS["phong"]:
        if stage == "geometry":
            continue
        for f in files:  # every shipped GLSL file, verbatim
            assert glsl(f) in "\n".join(r["replacement"] for r in reps), f
    assert "@" not in json.dumps(reps)  # every marker written
    for bad, says in (({"model": "gooch"}, "model: expected one of"),
                      ({"kd": [1.2, 0, 0]}, "kd: expected 3 numbers from 0 to 1"),
                      ({"shininess": 0}, "shininess: expected a number above 0")):
        with pytest.raises(ValueError, match=says):
            macro.replacements([], **bad)


#: the user's own pipeline, as the macro tests build it in pvbatch and in the GUI: a black
#: background, a Sphere source shown and a camera on it (``view`` is defined before)
USER_SPHERE = """\
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
sphere = Sphere(Radius=0.5, ThetaResolution=96, PhiResolution=96)  # the user's pipeline
SaveData("sphere.vtp", proxy=sphere)
rep = Show(sphere, view)
Render(view)
view.CameraPosition = [0.3, 0.4, 2.5]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
Render(view)
"""

MACRO_USER = '''\
import json, os, sys
sys.path.insert(0, os.getcwd())
from paraview.simple import *
import vislight_lighting
view = CreateView("RenderView")
view.ViewSize = [400, 300]
view.UseFXAA = 0
''' + USER_SPHERE + '''\
SaveScreenshot("pv_default.png", view, ImageResolution=[400, 300])
light = AddLight(view=view)
light.Coords = "Scene"
light.Type = "Positional"
light.Position = [1.5, 1.2, 2.0]
light.ConeAngle = 90.0
shots = {}
for name, props in CASES:
    if name == "spot":  # the user makes the light a spot: the macro is run again
        light.FocalPoint = [1.0, 0.8, 1.0]
        light.ConeAngle = 12.0
    vislight_lighting.apply(rep, view, **props)
    SaveScreenshot("pv_%s.png" % name, view, ImageResolution=[400, 300])
    if name == "phong":  # the user turns the camera: the light stays in the world
        view.CameraPosition = [2.0, 0.6, 1.4]
        Render(view)
        SaveScreenshot("pv_moved.png", view, ImageResolution=[400, 300])
        view.CameraPosition = [0.3, 0.4, 2.5]
print(json.dumps({"lights": len(view.AdditionalLights), "light_kit": view.UseLight}))
'''
MACRO_CASES = [("phong", {}, []),
               ("blinn_vertex", {"model": "blinn-phong", "interpolation": "vertex",
                                 "shininess": 60},
                ["shading.model=blinn-phong", "shading.interpolation=vertex",
                 "objects.0.material.shininess=60"]),
               ("lambert_flat", {"model": "lambert", "interpolation": "flat",
                                 "global_ambient": [0.3, 0.3, 0.3]},
                ["shading.model=lambert", "shading.interpolation=flat",
                 "lighting.global_ambient=[0.3, 0.3, 0.3]"]),
               ("lecture", {"model": "lecture"}, ["shading.model=lecture"]),
               ("spot", {}, ["light.type=spot", "light.direction=[-0.5, -0.4, -1.0]",
                             "light.spot_cutoff=12.0", "light.spot_exponent=1.0"])]


@needs_paraview
@pytest.mark.slow
def test_the_macro_lights_a_paraview_sphere_as_vislight_does(tmp_path):
    """A user's pipeline (ParaView's own Sphere source, a Scene light added in the view),
    the macro applied with five settings: each picture is ``vislight render``'s of the same
    triangles and normals (the sphere saved from ParaView, ``normals = "file"``) within
    1/255 (the spot: but for a pixel on its cone's hard edge, measured 1 of 5,858 lit),
    the camera turned too (the light stays in the world). ParaView's default
    lighting (the light kit, a white surface) is another picture altogether."""
    path, _ = _macro(tmp_path)
    cases = [(name, props) for name, props, _ in MACRO_CASES]
    (tmp_path / "user.py").write_text(MACRO_USER.replace("CASES", repr(cases)))
    out = _pvbatch([PVBATCH, str(tmp_path / "user.py")], tmp_path)
    assert out == {**out, "lights": 1, "light_kit": 0}
    (tmp_path / "eq.toml").write_text(
        '[window]\nsize = [400, 300]\nbackground = [0.0, 0.0, 0.0]\n'
        '[camera]\nposition = [0.3, 0.4, 2.5]\nfocal_point = [0.0, 0.0, 0.0]\n'
        'view_up = [0.0, 1.0, 0.0]\nview_angle = 30.0\n'
        '[light]\ntype = "point"\nposition = [1.5, 1.2, 2.0]\nambient = [0.0, 0.0, 0.0]\n'
        '[lighting]\ntwo_sided = true\n'
        '[[objects]]\nshape = "mesh"\npath = "sphere.vtp"\nnormals = "file"\n'
        '[objects.material]\nka = [0.2, 0.1, 0.1]\nkd = [0.8, 0.3, 0.2]\n'
        'ks = [0.6, 0.6, 0.6]\nshininess = 20.0\n')
    renders = [(name, sets) for name, _, sets in MACRO_CASES]
    renders.append(("moved", ["camera.position=[2.0, 0.6, 1.4]"]))
    for name, sets in renders:
        ours = tmp_path / f"ours_{name}.png"
        args = [a for kv in sets for a in ("--set", kv)]
        assert cli_main(["render", str(tmp_path / "eq.toml"), "-o", str(ours), *args]) == 0
        a = np.asarray(Image.open(tmp_path / f"pv_{name}.png").convert("RGB"), int)
        b = np.asarray(Image.open(ours).convert("RGB"), int)
        # the sphere is drawn (the spot's 12-degree cone lights a disc of it)
        assert (b.sum(2) > 0).sum() > (3000 if name == "spot" else 30000), name
        off = np.abs(a - b).max(axis=2)
        if name == "spot":  # the cone's hard edge: a pixel there may fall either side
            assert (off > 1).sum() <= 5, f"spot: {(off > 1).sum()} pixels over 1/255"
        else:
            assert off.max() <= 1, f"{name}: max {off.max()}/255"
    default = np.asarray(Image.open(tmp_path / "pv_default.png").convert("RGB"), int)
    phong = np.asarray(Image.open(tmp_path / "pv_phong.png").convert("RGB"), int)
    assert np.abs(default - phong).mean() > 20


MACRO_GUI_PIPELINE = """\
from paraview.simple import *
view = GetActiveViewOrCreate("RenderView")
""" + USER_SPHERE
#: QtTesting's playback (``paraview --test-script``) of a click on the first button of the
#: Macros toolbar: the one macro installed. QtTesting names an unnamed visible widget
#: "1" + its class + its index among its unnamed visible siblings of that class
MACRO_CLICK = """\
<?xml version="1.0" ?>
<pqevents>
  <pqevent object="pqClientMainWindow/MacrosToolbar/1QToolButton0" command="activate"
           arguments="" />
</pqevents>
"""


@needs_paraview
@pytest.mark.slow
def test_the_macro_clicked_in_the_gui_lights_the_users_sphere(tmp_path):
    """The macro as a ParaView user runs it: installed where the GUI finds macros
    (``$XDG_CONFIG_HOME/ParaView/Macros/``, what *Import new macro...* does), the GUI
    started on a pipeline of the user's own (a ``Sphere`` source shown in the default
    view, ParaView's light kit on, no light of its own), and the macro's button in the
    Macros toolbar clicked by ParaView's test playback. The GUI's view on the screen is
    then ``vislight render``'s picture of the same triangles and normals, the material and
    shading of the macro's defaults (``default.toml``'s) and the light the macro adds (a
    Scene light at the camera), at the view's size: max 1/255.

    ParaView 5.11 runs a macro with ``__name__ == "__vtkconsole__"``: the macro's guard
    once asked for ``"__main__"``, and the click did nothing."""
    _needs_the_gui()
    t0 = time.perf_counter()
    env = _gui_env(tmp_path)
    macros = tmp_path / "config" / "ParaView" / "Macros"
    macros.mkdir()
    assert cli_main(["paraview", "default", "--macro", str(macros / "vislight_lighting.py")]) == 0
    (tmp_path / "pipeline.py").write_text(MACRO_GUI_PIPELINE)
    (tmp_path / "click.xml").write_text(MACRO_CLICK)
    # the scene that says what the macro does (the view's size is known once it is shown)
    (tmp_path / "eq.toml").write_text(
        '[window]\nsize = [844, 527]\nbackground = [0.0, 0.0, 0.0]\n'
        '[camera]\nposition = [0.3, 0.4, 2.5]\nfocal_point = [0.0, 0.0, 0.0]\n'
        'view_up = [0.0, 1.0, 0.0]\nview_angle = 30.0\n'
        '[light]\ntype = "point"\nposition = [0.3, 0.4, 2.5]\nambient = [0.0, 0.0, 0.0]\n'
        '[lighting]\ntwo_sided = true\n'
        '[[objects]]\nshape = "mesh"\npath = "sphere.vtp"\nnormals = "file"\n'
        '[objects.material]\nka = [0.2, 0.1, 0.1]\nkd = [0.8, 0.3, 0.2]\n'
        'ks = [0.6, 0.6, 0.6]\nshininess = 20.0\n')
    # the colours to wait for: ParaView's own lighting of the sphere (white) has none
    # of them. The sphere is the same source, saved here by pvbatch first
    (tmp_path / "save.py").write_text(
        'from paraview.simple import *\nimport json\n'
        'SaveData("sphere.vtp", proxy=Sphere(Radius=0.5, ThetaResolution=96, '
        'PhiResolution=96))\nprint(json.dumps({}))\n')
    _pvbatch([PVBATCH, str(tmp_path / "save.py")], tmp_path)
    lit = tmp_path / "ours_844.png"
    assert cli_main(["render", str(tmp_path / "eq.toml"), "-o", str(lit)]) == 0
    screen = _watch_the_gui([f"--script={tmp_path / 'pipeline.py'}",
                             f"--test-script={tmp_path / 'click.xml'}"], env, tmp_path, lit,
                            timeout=90)
    view = _view_on_screen(screen)
    ours = _render_at_view_size(tmp_path / "eq.toml", view, tmp_path / "ours_view.png")
    assert (ours.sum(2) > 0).sum() > 50000  # the sphere is drawn, big
    off = np.abs(view - ours).max(axis=2)
    assert off.max() <= 1, f"the GUI's view: max {off.max()}/255, {(off > 1).sum()} pixels"
    print(f"\nthe macro clicked in the GUI: view {view.shape[1]}x{view.shape[0]} max "
          f"{off.max()}/255, mean {np.abs(view - ours).mean():.6f}/255, "
          f"{time.perf_counter() - t0:.1f} s", file=sys.stderr)
