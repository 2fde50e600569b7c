"""Outputs never destroy anything: the one atomic writer, and every command that writes.

Real files, real modes, real symlinks, FIFOs and devices, a real 64 KiB filesystem where the
machine lets us mount one, and the ``vislight`` command as a subprocess.
"""

from __future__ import annotations

import contextlib
import os
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from vislight.core.atomic_write import (
    atomic_output,
    live_temporaries,
    resolve_output,
    write_bytes_atomic,
    write_text_atomic,
)
from vislight.core.errors import OutputError, VislightError
from vislight.core.outputs import save_image

VISLIGHT = Path(sys.executable).parent / "vislight"
SCENE = '[window]\nsize = [64, 48]\n[[objects]]\nresolution = 12\n'
MESH_SCENE = '[window]\nsize = [64, 48]\n[[objects]]\nshape = "mesh"\npath = "tet.obj"\n'
TET = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
IMAGE = (np.arange(48 * 64 * 3) % 251).astype(np.uint8).reshape(48, 64, 3)


def mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


def leftovers(folder: Path) -> list[str]:
    """Temporary files the writer may have left (its names start with a dot)."""
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


@contextlib.contextmanager
def umask(value: int):
    old = os.umask(value)
    try:
        yield
    finally:
        os.umask(old)


def cli(*args, cwd, env=None) -> subprocess.CompletedProcess:
    return subprocess.run([str(VISLIGHT), *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=120, env={**os.environ, **(env or {})})


def in_process(*args, cwd, monkeypatch, capfd) -> tuple[int, str]:
    """``vislight ARGS`` run in this process (faster); returns (exit code, stderr)."""
    from vislight_ui.main import main

    monkeypatch.chdir(cwd)
    capfd.readouterr()
    rc = main([str(a) for a in args])
    return rc, capfd.readouterr().err


# -- modes ------------------------------------------------------------------------------

@pytest.mark.parametrize("mask", [0o022, 0o077, 0o002, 0o000, 0o027])
def test_new_files_get_0666_minus_the_umask(tmp_path, mask):
    with umask(mask):
        write_text_atomic(tmp_path / "a.toml", "x = 1\n")
        save_image(tmp_path / "b.png", IMAGE)
        with atomic_output(tmp_path / "new" / "c.csv") as tmp:
            tmp.write_text("a,b\n")
    for p in (tmp_path / "a.toml", tmp_path / "b.png", tmp_path / "new" / "c.csv"):
        assert mode(p) == 0o666 & ~mask, (p, oct(mode(p)))


@pytest.mark.parametrize("old_mode", [0o644, 0o640, 0o600, 0o664, 0o444])
def test_a_replaced_file_keeps_its_mode(tmp_path, old_mode):
    p = tmp_path / "s.png"
    p.write_bytes(b"old")
    os.chmod(p, old_mode)
    with umask(0o077):  # would give 0600 to a new file
        save_image(p, IMAGE)
    assert mode(p) == old_mode
    assert p.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.skipif(os.geteuid() != 0, reason="only root may give a file to another owner")
def test_a_replaced_file_keeps_its_owner_when_root(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text("old\n")
    os.chown(p, 12345, 23456)
    write_text_atomic(p, "new\n")
    st = os.stat(p)
    assert (st.st_uid, st.st_gid) == (12345, 23456) and p.read_text() == "new\n"


# -- symlinks, devices, FIFOs, folders ---------------------------------------------------

def test_a_symlink_is_written_through_and_stays_a_link(tmp_path):
    real_dir, link_dir = tmp_path / "real", tmp_path / "links"
    real_dir.mkdir()
    link_dir.mkdir()
    target = real_dir / "pic.png"
    target.write_bytes(b"old")
    os.chmod(target, 0o640)
    link = link_dir / "pic.png"
    link.symlink_to(os.path.relpath(target, link_dir))  # a relative link, another folder
    save_image(link, IMAGE)
    assert link.is_symlink() and os.readlink(link) == os.path.relpath(target, link_dir)
    assert target.read_bytes()[:4] == b"\x89PNG" and mode(target) == 0o640
    assert leftovers(real_dir) == [] and leftovers(link_dir) == []


def test_a_dangling_symlink_creates_its_target(tmp_path):
    link = tmp_path / "out.png"
    link.symlink_to(tmp_path / "made.png")
    save_image(link, IMAGE)
    assert link.is_symlink() and (tmp_path / "made.png").read_bytes()[:4] == b"\x89PNG"


def test_a_symlink_loop_is_one_line(tmp_path):
    (tmp_path / "a.png").symlink_to(tmp_path / "b.png")
    (tmp_path / "b.png").symlink_to(tmp_path / "a.png")
    with pytest.raises(OutputError, match="symlink loop"):
        save_image(tmp_path / "a.png", IMAGE)


def test_dev_null_is_refused_and_never_replaced():
    before = os.stat("/dev/null")
    with pytest.raises(OutputError, match="character device, not a regular file"):
        write_text_atomic("/dev/null", "x")
    with pytest.raises(OutputError, match="character device"):
        save_image("/dev/null", IMAGE, option="-o")
    after = os.stat("/dev/null")
    assert stat.S_ISCHR(after.st_mode) and after.st_ino == before.st_ino


def test_a_fifo_or_a_folder_is_refused_and_left_alone(tmp_path):
    fifo = tmp_path / "f.png"
    os.mkfifo(fifo)
    with pytest.raises(OutputError, match="FIFO"):
        save_image(fifo, IMAGE)
    link = tmp_path / "to_fifo.png"
    link.symlink_to(fifo)
    with pytest.raises(OutputError, match="FIFO"):
        save_image(link, IMAGE)
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and link.is_symlink()
    folder = tmp_path / "d.png"
    folder.mkdir()
    with pytest.raises(OutputError, match="a folder"):
        write_bytes_atomic(folder, b"x")
    assert folder.is_dir() and leftovers(tmp_path) == []


# -- output is input -----------------------------------------------------------------------

def test_an_input_is_never_an_output(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE)
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "link.png").symlink_to(scene)
    os.link(scene, tmp_path / "hard.toml")
    for alias in (scene, sub / ".." / "s.toml", sub / "link.png", tmp_path / "hard.toml"):
        with pytest.raises(OutputError, match="an input of this command"):
            resolve_output(alias, inputs=[scene])
        with pytest.raises(OutputError, match="an input"):
            write_text_atomic(alias, "garbage", inputs=[scene])
    assert scene.read_text() == SCENE


def test_render_refuses_to_overwrite_its_scene_or_mesh(tmp_path):
    (tmp_path / "s.toml").write_text(SCENE)
    (tmp_path / "m.toml").write_text(MESH_SCENE)
    (tmp_path / "tet.obj").write_text(TET)
    (tmp_path / "sub").mkdir()
    (tmp_path / "mesh.png").symlink_to("tet.obj")
    cases = [("render", "s.toml", "-o", "s.toml"),
             ("render", "s.toml", "-o", "sub/../s.toml"),
             ("compare", "s.toml", "--heatmap", "./s.toml"),
             ("render", "m.toml", "-o", "mesh.png"),  # through a symlink, onto the mesh
             ("normals", "m.toml", "-o", "mesh.png")]
    for args in cases:
        r = cli(*args, cwd=tmp_path)
        assert r.returncode == 2 and r.stderr.count("\n") == 1, (args, r.stderr)
        assert "an input of this command" in r.stderr, r.stderr
    assert (tmp_path / "s.toml").read_text() == SCENE
    assert (tmp_path / "tet.obj").read_text() == TET
    assert leftovers(tmp_path) == []


# -- formats -------------------------------------------------------------------------------

MAGIC = {".png": (b"\x89PNG\r\n\x1a\n",), ".jpg": (b"\xff\xd8\xff",),
         ".jpeg": (b"\xff\xd8\xff",), ".tif": (b"II*\x00", b"MM\x00*"),
         ".tiff": (b"II*\x00", b"MM\x00*"), ".PNG": (b"\x89PNG",)}


@pytest.mark.parametrize("suffix", list(MAGIC))
def test_the_extension_chooses_the_format(tmp_path, suffix):
    p = tmp_path / f"x{suffix}"
    save_image(p, IMAGE)
    assert p.read_bytes().startswith(MAGIC[suffix])
    from PIL import Image

    back = np.asarray(Image.open(p).convert("RGB"))
    tol = 40 if suffix in (".jpg", ".jpeg") else 0
    assert back.shape == IMAGE.shape
    assert np.abs(back.astype(int) - IMAGE).mean() <= tol


@pytest.mark.parametrize("name", ["x.bmp", "x.gif", "x", "x.png.txt"])
def test_an_unknown_extension_is_refused_listing_the_known(tmp_path, name):
    with pytest.raises(OutputError, match=r"\.png, \.jpg, \.jpeg, \.tif, \.tiff"):
        save_image(tmp_path / name, IMAGE)
    assert list(tmp_path.iterdir()) == []


def test_the_heatmap_is_written_in_the_format_asked(tmp_path):
    from vislight.cli.compare import save_heatmap

    err = np.random.default_rng(0).random((48, 64))
    save_heatmap(tmp_path / "h.jpg", IMAGE, IMAGE, err)
    save_heatmap(tmp_path / "h.tif", IMAGE, IMAGE, err)
    assert (tmp_path / "h.jpg").read_bytes()[:3] == b"\xff\xd8\xff"
    assert (tmp_path / "h.tif").read_bytes()[:4] in (b"II*\x00", b"MM\x00*")
    with pytest.raises(VislightError, match="unknown extension"):
        save_heatmap(tmp_path / "h.webp", IMAGE, IMAGE, err)


@pytest.mark.render
def test_render_writes_jpeg_and_refuses_bmp_before_rendering(tmp_path, monkeypatch, capfd):
    (tmp_path / "s.toml").write_text(SCENE)
    rc, err = in_process("render", "s.toml", "-o", "out.jpg", cwd=tmp_path,
                         monkeypatch=monkeypatch, capfd=capfd)
    assert rc == 0, err
    assert (tmp_path / "out.jpg").read_bytes()[:3] == b"\xff\xd8\xff"
    rc, err = in_process("render", "s.toml", "-o", "out.bmp", cwd=tmp_path,
                         monkeypatch=monkeypatch, capfd=capfd)
    assert rc == 2 and err.count("\n") == 1 and ".tiff" in err
    assert not (tmp_path / "out.bmp").exists()


# -- failures at write time ------------------------------------------------------------------

def test_a_failure_inside_the_writer_keeps_the_old_file(tmp_path):
    import errno

    old = tmp_path / "r.csv"
    old.write_text("old\n")
    with pytest.raises(OutputError, match=r"r\.csv: cannot write: no space left"):
        with atomic_output(old) as tmp:
            tmp.write_text("half")
            raise OSError(errno.ENOSPC, "No space left on device")
    with pytest.raises(OutputError, match="new/deeper/x.png: cannot write: Read-only"):
        with atomic_output(tmp_path / "new" / "deeper" / "x.png") as tmp:
            raise OSError(errno.EROFS, "Read-only file system")
    assert old.read_text() == "old\n" and sorted(p.name for p in tmp_path.iterdir()) == ["r.csv"]
    assert live_temporaries() == []


@pytest.mark.render
def test_proc_is_one_line_naming_the_file(tmp_path, monkeypatch, capfd):
    (tmp_path / "s.toml").write_text(SCENE)
    rc, err = in_process("render", "s.toml", "-o", "/proc/x.png", cwd=tmp_path,
                         monkeypatch=monkeypatch, capfd=capfd)
    assert rc == 2 and err.count("\n") == 1, err
    assert err.startswith("error: -o /proc/x.png: cannot write")


def _fill(folder: Path) -> None:
    with contextlib.suppress(OSError), open(folder / "filler", "wb") as f:
        while True:
            f.write(b"\0" * 4096)
            f.flush()


@pytest.mark.render
def test_a_full_disk_keeps_the_old_file(small_fs, tmp_path):
    old = small_fs / "old.png"
    old_bytes = os.urandom(20_000)
    old.write_bytes(old_bytes)
    _fill(small_fs)
    (tmp_path / "s.toml").write_text(SCENE.replace("[64, 48]", "[400, 300]"))
    with pytest.raises(OutputError, match="no space left on the device"):
        write_bytes_atomic(old, os.urandom(50_000))
    r = cli("render", "s.toml", "-o", old, cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert f"-o {old}: cannot write: no space left on the device" in r.stderr
    assert old.read_bytes() == old_bytes
    assert sorted(p.name for p in small_fs.iterdir()) == ["filler", "old.png"]


def test_a_read_only_place_is_one_line(tmp_path):
    (tmp_path / "s.toml").write_text(SCENE)
    ro = tmp_path / "ro"
    ro.mkdir()
    if os.geteuid() == 0:  # root writes in a 0555 folder: use a read-only filesystem
        r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k,ro", "tmpfs", str(ro)],
                           capture_output=True, text=True)
        if r.returncode != 0:
            pytest.skip(f"cannot mount a read-only tmpfs: {r.stderr.strip()}")
    else:
        os.chmod(ro, 0o555)
    try:
        r = cli("render", "s.toml", "-o", ro / "x.png", cwd=tmp_path)
        assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
        assert str(ro) in r.stderr and "permission" in r.stderr
        with pytest.raises(OutputError, match="cannot write: (Read-only|Permission)"):
            write_text_atomic(ro / "y.toml", "x")
        assert list(ro.iterdir()) == []
    finally:
        if os.geteuid() == 0:
            subprocess.run(["umount", "-l", str(ro)], check=False)
        else:
            os.chmod(ro, 0o755)


# -- every writer goes through it ----------------------------------------------------------------

def test_bench_results_and_charts_honour_the_umask_and_links(tmp_path):
    from vislight.lab.bench import BenchConfig, BenchResult, write_results

    out = tmp_path / "bench"
    out.mkdir()
    elsewhere = tmp_path / "kept.csv"
    elsewhere.write_text("old\n")
    os.chmod(elsewhere, 0o640)
    (out / "results.csv").symlink_to(elsewhere)
    result = BenchResult(rows=[], seconds=0.0, versions={}, config=BenchConfig.quick())
    with umask(0o027):
        files = write_results(result, out)
    assert (out / "results.csv").is_symlink() and mode(elsewhere) == 0o640
    assert elsewhere.read_text().startswith("sweep,shape,")
    assert mode(files["json"]) == 0o640 and leftovers(out) == []


def test_save_scene_and_autosave_honour_the_umask(tmp_path, monkeypatch):
    from vislight.scene import autosave, parse_scene, save_scene

    monkeypatch.setenv(autosave.ENV, str(tmp_path / "rec"))
    scene = parse_scene({})
    with umask(0o002):
        save_scene(scene, tmp_path / "s.toml")
        kept = autosave.keep(scene, tmp_path / "s.toml")
    assert mode(tmp_path / "s.toml") == 0o664 and mode(kept) == 0o664
    os.chmod(tmp_path / "s.toml", 0o600)
    save_scene(scene, tmp_path / "s.toml")
    assert mode(tmp_path / "s.toml") == 0o600


@pytest.mark.gui
@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs the X server of pytest-xvfb")
def test_gui_screenshot_goes_through_the_writer(tmp_path):
    (tmp_path / "s.toml").write_text(SCENE)
    fifo = tmp_path / "shot.png"
    os.mkfifo(fifo)
    r = cli("gui", "s.toml", "--screenshot", fifo, "--size", "400x300", cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.strip().endswith("left alone; give the name of a "
                                                           "file to write"), r.stderr
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    with umask(0o027):
        r = cli("gui", "s.toml", "--screenshot", "shot.jpg", "--size", "400x300",
                cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    shot = tmp_path / "shot.jpg"
    assert shot.read_bytes()[:3] == b"\xff\xd8\xff" and mode(shot) == 0o640
    assert leftovers(tmp_path) == []


def test_transforms_on_a_full_disk_leaves_no_folder_behind(small_fs, tmp_path, monkeypatch,
                                                           capfd):
    (tmp_path / "s.toml").write_text(SCENE)
    # (a 64 KiB tmpfs holds a chart or two, not all of them)
    rc, err = in_process("transforms", "s.toml", "--quick", "--no-images", "-o",
                         str(small_fs / "t" / "deeper"), cwd=tmp_path, monkeypatch=monkeypatch,
                         capfd=capfd)
    assert rc == 2 and err.count("\n") == 1 and "no space left" in err, err
    assert list(small_fs.iterdir()) == []
