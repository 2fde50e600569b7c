"""The GUI pictures of the docs, made the way ``vislight gui --screenshot`` makes one.

    xvfb-run -a -s "-noreset -screen 0 1600x1000x24" .venv/bin/python -m vislight_ui.screenshots docs/images

Writes ``gui_main.png`` and ``gui_main_1024.png`` (the window at 1400x900 and 1024x700 on
flat | Gouraud | Phong, labels on; ``gui_main_hr.png`` and ``gui_main_1024_hr.png`` the same
in Croatian with lesson 6 open), ``gui_split.png`` (flat | Gouraud | Phong, linked
cameras), ``gui_probe.png`` (the
ellipsoid with both normal matrices' arrows and a probed point), ``gui_error.png`` (a coarse
Gouraud sphere, its error against the exact reference over the view) and
``gui_light_handles.png`` (three_lights: the lights' handles, the directional one's arrow),
``gui_vector_diagram.png`` (a probed point of the default sphere and its Vectors dock).
Any scene's window: ``vislight gui SCENE --screenshot OUT.png [--size WxH]``.
"""

from __future__ import annotations

import sys
from pathlib import Path

from PySide6 import QtCore
from vislight_ui.app import application, make_window, screenshot

from vislight.core.resources import SCENES_DIR


def _window(scene: Path, size=(1400, 900)):
    settings = QtCore.QSettings(QtCore.QSettings.Format.IniFormat,
                                QtCore.QSettings.Scope.UserScope, "vislight", "screenshot")
    settings.clear()
    win = make_window(str(scene), size, settings)
    win.show()
    application().processEvents()
    win.render_all()
    return win


def _close(win) -> None:
    """Close a picture's window: its edits were for the picture, nothing to keep or ask."""
    win.doc.mark_clean()
    win.close()


def main_pictures(folder: Path) -> list[Path]:
    """The plain window on flat | Gouraud | Phong at the default size and at 1024x700.

    In English (``gui_main.png``, ``gui_main_1024.png``) and in Croatian (``..._hr.png``),
    with the Lessons dock open on lesson 6 in the Croatian ones (a learner's window).
    """
    from vislight_ui import translation

    out = []
    for lang in ("en", "hr"):
        translation.install(application(), lang)
        suffix = "" if lang == "en" else "_hr"
        for size, name in (((1400, 900), "gui_main"), ((1024, 700), "gui_main_1024")):
            win = _window(SCENES_DIR / "three_spheres.toml", size)
            win.labels_action.trigger()
            if lang != "en":
                win.show_lessons(6)
                win.render_all()
            screenshot(win, folder / f"{name}{suffix}.png")
            _close(win)
            out.append(folder / f"{name}{suffix}.png")
    translation.install(application(), "en")
    return out


def split_picture(out: Path) -> None:
    """A coarse shiny sphere in the three interpolations, side by side."""
    win = _window(SCENES_DIR / "default.toml", (1500, 800))
    win.doc.set("objects.0.resolution", 16)
    win.doc.set("objects.0.material.shininess", 60.0)
    win.set_split_mode("flat | Gouraud | Phong")
    win.split.camera.Dolly(1.55)  # the panes are narrow: step closer (one camera for all)
    win.store_camera(win.split.panes[0])  # as a wheel zoom does: the document's camera
    win.docks["Probe"].hide()
    win.docks["Shader"].hide()
    screenshot(win, out)
    _close(win)


def probe_picture(out: Path) -> None:
    """The ellipsoid with model vs inverse-transpose arrows and a probed point."""
    win = _window(SCENES_DIR / "ellipsoid.toml")
    win.doc.set("arrows.show", True)
    win.doc.set("arrows.which", "both")
    win.doc.set("arrows.density", 26.0)
    win.docks["Normals"].raise_()
    win.render_all()
    w, h = win.viewport.interactor.ren_win.GetSize()
    win.probe.set_active(True)
    win.probe.pick(int(w * 0.47), int(h * 0.62))
    win.docks["Probe"].raise_()
    screenshot(win, out)
    _close(win)


def error_picture(out: Path) -> None:
    """A coarse Gouraud sphere, with the error against the reference over the view."""
    win = _window(SCENES_DIR / "default.toml")
    win.doc.set("objects.0.resolution", 12)
    win.doc.set("shading.interpolation", "vertex")
    win.doc.set("objects.0.material.shininess", 50.0)
    win.docks["Metrics"].raise_()
    win.metrics_panel.overlay_box.setChecked(True)
    win.render_all()
    win.metrics_panel.compare_now()
    screenshot(win, out)
    _close(win)


def light_handles_picture(out: Path) -> None:
    """Three lights in hand: the key's and fill's disks, the rim's arrow on its sphere.

    Seen from the right (the rim light, behind the objects, shows its arrow side on), with
    the handle sphere drawn as while its disk is dragged.
    """
    win = _window(SCENES_DIR / "three_lights.toml")
    win.doc.set_camera({"position": [3.4, 1.5, 2.4]})
    win.docks["Light"].raise_()
    win.light_panel.list.setCurrentRow(2)  # the directional rim light, its swatch and form
    win.light_handles.sphere_actor.VisibilityOn()
    win.render_all()
    screenshot(win, out)
    _close(win)


def vector_picture(out: Path) -> None:
    """The Vectors dock beside the probe: n, l, r, v and the lobe at a probed point."""
    win = _window(SCENES_DIR / "default.toml")
    w, h = win.viewport.interactor.ren_win.GetSize()
    win.probe.set_active(True)
    win.probe.pick(int(w * 0.56), int(h * 0.6))
    win.docks["Vectors"].raise_()
    win.docks["Probe"].raise_()
    win.render_all()
    screenshot(win, out)
    _close(win)


def main(argv: list[str] | None = None) -> int:
    """Write the pictures into the folder given (``docs/images`` by default)."""
    argv = sys.argv[1:] if argv is None else argv
    folder = Path(argv[0] if argv else "docs/images")
    folder.mkdir(parents=True, exist_ok=True)
    application()
    for p in main_pictures(folder):
        print(f"wrote {p}")
    split_picture(folder / "gui_split.png")
    probe_picture(folder / "gui_probe.png")
    error_picture(folder / "gui_error.png")
    light_handles_picture(folder / "gui_light_handles.png")
    vector_picture(folder / "gui_vector_diagram.png")
    print(f"wrote {folder / 'gui_vector_diagram.png'}")
    for name in ("gui_split.png", "gui_probe.png", "gui_error.png", "gui_light_handles.png"):
        print(f"wrote {folder / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
