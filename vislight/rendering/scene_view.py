"""A scene drawn by VTK with our lighting: offscreen, or in any pyvista plotter.

:class:`SceneView` turns a :class:`~vislight.scene.Scene` into VTK actors and keeps them in
step with edits: :meth:`SceneView.apply` takes the :class:`~vislight.scene.changes.Change`
and does the least work its kind needs (new geometry only for shape, size, resolution and
normals; a new model matrix for a transform). The uniforms are a pure function of the
scene (:func:`~vislight.scene.uniforms.uniforms_for`): after an edit each object's
eye-independent part is computed once (and kept while the scene and its matrix stay), per
frame when the camera moved only the eye-relative part, once for all objects; the uploader
sends only what differs.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pyvista as pv

from vislight import _vtk as vtk
from vislight.core.errors import VislightError
from vislight.core.geometry import TriMesh, build
from vislight.core.transforms import check_renderable, object_matrix
from vislight.mesh.checks import is_closed
from vislight.mesh.read import file_normals_problem, read_mesh, resolve_path
from vislight.normals.computed import compute_normals, weld
from vislight.rendering.data_color import ColorBar, apply_data_color, follow_data_color
from vislight.rendering.readback import read_pixels
from vislight.rendering.shader import (
    PROGRAMS,
    ShaderBuildCounter,
    UniformUploader,
    actor_defines,
    install_replacements,
    installed,
)
from vislight.scene import Scene
from vislight.scene.changes import Change, Kind
from vislight.scene.uniforms import eye_uniforms, program_name, surface_uniforms, uniforms_for

#: an interactive view whose last frame took this long (ms) builds a written program in the
#: edit's own frame: the compile (0.1-0.2 s on llvmpipe) is then a fraction of a frame the
#: edit waits for anyway, where a frame of its own after the pause would cost a whole
#: frame again (on a 5M-triangle mesh, 0.6 s of frame for 0.15 s of compile)
COMPILE_IN_FRAME_MS = 300.0

#: the kinds of change that leave every uniform as it is
NO_UNIFORMS = frozenset({Kind.CAMERA, Kind.WINDOW, Kind.ARROWS, Kind.LABEL, Kind.QUALITY,
                         Kind.VISIBILITY})

#: keys of an object whose change needs new geometry (the rest are uniforms)

def object_mesh(obj, base_dir: Path | None = None, resolution: int | None = None) -> TriMesh:
    """Tessellate one scene object (object space) with the normals it asks for.

    ``normals = "computed"`` (and a mesh file without normals) gets angle-weighted normals
    from the faces, coincident vertices welded first and split again at edges sharper than
    ``feature_angle``, so a tessellation's seams do not show. A mesh file's array named by
    ``scalars`` stays in ``info["point_data"]`` or ``info["cell_data"]`` (the others are
    dropped).
    """
    if obj.shape == "mesh":
        mesh = read_mesh(resolve_path(obj.path, base_dir))
        # only the array coloured by (``scalars``) is kept, and follows the vertices and
        # faces of the normals computed below
        for key in ("point_data", "cell_data"):
            data = mesh.info.get(key, {})
            mesh.info[key] = {k: v for k, v in data.items() if k == obj.scalars}
        if obj.normals == "file" and mesh.normals is None:
            why = file_normals_problem(mesh)
            raise VislightError(f'normals = "file" but {why}; use "computed"', obj.path)
        if obj.normals != "file":
            mesh = compute_normals(mesh, "angle", obj.feature_angle)
        return mesh
    if resolution is None:
        resolution = fixed_resolution(obj)
    mesh = build(obj, resolution)
    if obj.normals == "computed":
        mesh = compute_normals(mesh, "angle", obj.feature_angle)
    return mesh


def mesh_is_closed(mesh: TriMesh) -> bool:
    """Whether a mesh encloses a volume (``two_sided = "auto"`` lights it one-sided).

    Closed: every edge has two faces, once coincident vertices (seams) are welded.
    """
    _, inverse = weld(np.asarray(mesh.points, float))
    return is_closed(inverse[np.asarray(mesh.faces)])


def fixed_resolution(obj) -> int:
    """The object's whole-number resolution.

    ``resolution = "auto"`` is chosen before drawing, by
    :func:`vislight.lab.autores.resolve_scene` (or ``auto_resolutions``); the renderer
    itself never chooses.
    """
    if obj.resolution == "auto":
        raise VislightError('resolution = "auto" is chosen before drawing: pass the scene '
                            "through vislight.lab.autores.resolve_scene first", None, "resolution")
    return int(obj.resolution)


def to_polydata(mesh: TriMesh) -> pv.PolyData:
    """A pyvista PolyData with the mesh's points, triangles and active point normals."""
    poly = pv.PolyData.from_regular_faces(np.asarray(mesh.points, float), mesh.faces)
    if mesh.normals is not None:
        poly.point_data["Normals"] = np.asarray(mesh.normals, np.float32)
        poly.point_data.active_normals_name = "Normals"
    return poly


def mesh_actor(mesh: TriMesh, world: np.ndarray | None = None
               ) -> tuple[vtk.vtkPolyDataMapper, vtk.vtkActor]:
    """A mapper (no scalar colouring) and an actor that draw ``mesh``.

    Parameters
    ----------
    mesh : TriMesh
        Object-space triangles (and normals, if any).
    world : ndarray, optional
        The 4x4 model matrix, set as the actor's user matrix.
    """
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(to_polydata(mesh))
    mapper.ScalarVisibilityOff()
    # VTK's default (auto) shift-scale may store the points shifted and scaled in the
    # vertex buffer: our vertex shader takes VTK's view-space position (which undoes it),
    # so that is left as VTK chooses
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    if world is not None:
        actor.SetUserMatrix(vtk_matrix(world))
    return mapper, actor


def vtk_matrix(m: np.ndarray) -> vtk.vtkMatrix4x4:
    """A vtkMatrix4x4 from a numpy 4x4."""
    out = vtk.vtkMatrix4x4()
    for i in range(4):
        for j in range(4):
            out.SetElement(i, j, float(m[i, j]))
    return out


def set_camera(renderer: vtk.vtkRenderer, camera) -> None:
    """Point a renderer's active camera as the scene's ``[camera]`` table says.

    Parameters
    ----------
    renderer : vtk.vtkRenderer
        Its active camera is set and its clipping range reset.
    camera : vislight.scene.schema.Camera
        Position, focal point, view up (orthogonalised) and vertical view angle.
    """
    cam = renderer.GetActiveCamera()
    cam.SetPosition(*camera.position)
    cam.SetFocalPoint(*camera.focal_point)
    cam.SetViewUp(*camera.view_up)
    cam.SetViewAngle(camera.view_angle)
    cam.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()


@dataclass
class ObjectActor:
    """One scene object in VTK: its mesh, mapper, actor and uniforms."""

    index: int
    mesh: TriMesh
    mapper: vtk.vtkPolyDataMapper
    actor: vtk.vtkActor
    uniforms: UniformUploader
    resolution: int | None = None
    world: np.ndarray = field(default_factory=lambda: np.eye(4))
    closed: bool | None = None
    """For a mesh: whether every edge has two faces (two-sided lighting's "auto")."""
    normal_mode: str | None = None
    """A normal-matrix mode in place of the scene's (the transform lab's third mode)."""
    surface: tuple | None = field(default=None, repr=False)
    """(scene, matrix, closed, mode, uniforms): the eye-independent uniforms last computed."""
    pick_cache: tuple | None = field(default=None, repr=False)
    """(mesh, matrix, world triangles) of the last pick (:mod:`vislight.rendering.pick`)."""
    colored: tuple | None = field(default=None, repr=False)
    """(mesh id, scalars, cmap, clim) the colours by data were last set for."""
    drawn_with: set = field(default_factory=set, repr=False)
    """(program, snippet, defines) the actor has drawn with: built, in VTK's cache."""


class SceneView:
    """Draws a scene into a pyvista plotter (offscreen or a QtInteractor) with our shaders.

    Parameters
    ----------
    scene : Scene
        The scene to draw.
    plotter : pyvista.Plotter, optional
        Where to draw; an offscreen plotter of the scene's window size by default.
    base_dir : Path, optional
        The folder mesh paths are relative to (the scene file's).
    resolutions : dict, optional
        Object index -> whole-number resolution for the objects whose ``resolution`` is
        ``"auto"`` (what :func:`vislight.lab.autores.auto_resolutions` chose).
    color_bar : bool, optional
        Draw a colour bar for an object coloured by data (``scalars``); by default in a
        plotter given (the GUI's view, ``vl.plot``), not in the view's own offscreen one
        (rendered files, ``vl.render``).
    interactive : bool, optional
        A view a person edits (the GUI's): no edit waits for a shader to compile. The
        first frame of a scene (at the start, and after a ``Kind.SCENE`` change: a file
        opened) draws with the programs written for its models and lights
        (:func:`~vislight.scene.uniforms.program_name` ``planned``) and also builds the
        four programs for any lights (:data:`~vislight.rendering.shader.PROGRAMS`). An
        edit that needs a written program not built yet draws with one of the four until
        :meth:`build_plans` (which the GUI calls once the edits pause) builds it, unless
        the last frame took :data:`COMPILE_IN_FRAME_MS` or more (a big mesh: the edit's
        frame builds it); going back to a plan drawn before is free. Not interactive (renders,
        the tests, the benchmarks): the written program draws from the first frame, built
        when first needed, as VTK builds its own lighting for the lights it has.
    """

    def __init__(self, scene, plotter: pv.Plotter | None = None, base_dir: Path | None = None,
                 resolutions: dict[int, int] | None = None, color_bar: bool | None = None,
                 interactive: bool = False):
        self.scene = scene
        self.interactive = interactive
        #: some object draws with a program for any lights until :meth:`build_plans`
        self.plans_pending = False
        #: a scene being opened: its first frame builds the written programs (it is slow
        #: anyway, and no click waits on it), interactive or not
        self._opening = True
        self.base_dir = base_dir
        #: the chosen resolutions of the "auto" objects
        self.resolutions: dict[int, int] = dict(resolutions or {})
        own_plotter = plotter is None
        if plotter is None:
            plotter = pv.Plotter(off_screen=True, window_size=list(scene.window.size))
        self.plotter = plotter
        self.renderer = plotter.renderer
        self.builds = ShaderBuildCounter()
        self.objects: list[ObjectActor] = []
        self.overlays: list = []  # objects with apply(view, key); e.g. the normals arrows
        from vislight.rendering.arrows import NormalArrows  # the scene's [arrows] table

        self.overlays.append(NormalArrows())
        if color_bar or (color_bar is None and not own_plotter):
            self.overlays.append(ColorBar())
        self.frame_ms: list[float] = []
        self._eye_key = b""  # the camera the uniforms were last sent for
        #: objects with resolution = "auto" whose choice may be out of date: the owner
        #: re-chooses (``auto_resolutions``) and calls :meth:`set_resolution`
        self.auto_stale: set[int] = set()
        self._setup_window()
        self._setup_light()
        self.renderer.AddObserver(vtk.vtkCommand.StartEvent, self._on_render_start)
        self.rebuild()
        self._warmers = self._warm_programs() if interactive else []
        self.renderer.AddObserver(vtk.vtkCommand.EndEvent, self._on_render_end)

    # -- building ---------------------------------------------------------------------
    def _setup_window(self) -> None:
        w = self.scene.window
        rw = self.plotter.ren_win
        rw.SetMultiSamples(int(w.multisamples))
        self.renderer.SetBackground(*w.background)
        if getattr(self.plotter, "off_screen", False):  # a QtInteractor has none
            self.plotter.window_size = list(w.size)

    def _setup_light(self) -> None:
        # VTK needs one light on to keep the normal and position varyings; its values are
        # not used by our shader (our light is a uniform), and it never changes, so the
        # program VTK generates never changes either.
        self.plotter.remove_all_lights()
        light = vtk.vtkLight()
        light.SetLightTypeToHeadlight()
        self.renderer.AddLight(light)
        self.renderer.AutomaticLightCreationOff()

    def rebuild(self) -> None:
        """Rebuild every actor from the scene."""
        for oa in self.objects:
            self.renderer.RemoveActor(oa.actor)
        self.objects = []
        count = len(self.scene.objects)
        # a scene with fewer objects: choices and stale marks of the ones gone go with them
        self.auto_stale = {i for i in self.auto_stale if i < count}
        self.resolutions = {i: r for i, r in self.resolutions.items() if i < count}
        for i, obj in enumerate(self.scene.objects):
            self.objects.append(self._make_object(i, obj))
        n = len(self.objects)
        self.auto_stale = {i for i in self.auto_stale if i < n}
        self.resolutions = {i: r for i, r in self.resolutions.items() if i < n}
        self.apply_camera()
        for ov in self.overlays:
            ov.apply(self, "")

    def _make_object(self, i: int, obj) -> ObjectActor:
        world = object_matrix(obj)
        check_renderable(world)
        res = self._resolution(i) if obj.shape != "mesh" else None
        mesh = object_mesh(obj, self.base_dir, res)
        mapper, actor = mesh_actor(mesh, world)
        actor.SetVisibility(bool(obj.visible))
        install_replacements(actor)
        closed = mesh_is_closed(mesh) if obj.shape == "mesh" else None
        oa = ObjectActor(i, mesh, mapper, actor, UniformUploader(actor), res, world, closed)
        self._color_by_data(oa)
        self._upload(oa)
        self.builds.watch(mapper)
        mapper.AddObserver(vtk.vtkCommand.UpdateShaderEvent,
                           lambda *_a, oa=oa: oa.drawn_with.add(SceneView._program_key(oa)))
        self.renderer.AddActor(actor)
        return oa

    def uniforms_of(self, i: int) -> dict:
        """Object ``i``'s uniforms for the eye VTK draws from now (what :meth:`_upload` sends)."""
        return self._uniforms(self.objects[i])

    def _uniforms(self, oa: ObjectActor, eye: dict | None = None) -> dict:
        """:func:`uniforms_for`, its eye-independent part kept while scene and object stay."""
        s = oa.surface
        if (s is None or s[0] is not self.scene or not np.array_equal(s[1], oa.world)
                or s[2:4] != (oa.closed, oa.normal_mode)):
            s = oa.surface = (self.scene, oa.world, oa.closed, oa.normal_mode,
                              surface_uniforms(self.scene, oa.index, world=oa.world,
                                               closed=oa.closed, normal_mode=oa.normal_mode))
        return {**s[4], **(eye if eye is not None else self._eye_uniforms())}

    def _eye_uniforms(self) -> dict:
        return eye_uniforms(self.scene, self.eye(), towards_viewer=self._towards_viewer(),
                            view=self.view())

    def _upload(self, oa: ObjectActor, eye: dict | None = None) -> int:
        return oa.uniforms.upload(self._uniforms(oa, eye), self._program(oa))

    @staticmethod
    def _program_key(oa: ObjectActor, program: str | None = None) -> tuple:
        now, snippet = installed(oa.actor) or ("phong", "")
        return (program or now, snippet, actor_defines(oa.actor))

    def _program(self, oa: ObjectActor, build: bool = False) -> str:
        """The program object ``oa`` draws with now (see ``interactive``)."""
        planned = program_name(self.scene, oa.index, planned=True)
        if (not self.interactive or self._opening
                or self._program_key(oa, planned) in oa.drawn_with
                or (build and oa.actor.GetVisibility())
                or (self.frame_ms and self.frame_ms[-1] >= COMPILE_IN_FRAME_MS)):
            return planned
        self.plans_pending = True
        return program_name(self.scene, oa.index)

    def programs_built(self) -> bool:
        """Whether every shown object's program has been drawn before (is in VTK's cache)."""
        return all(self._program_key(oa) in oa.drawn_with
                   for oa in self.objects if oa.actor.GetVisibility())

    def build_plans(self) -> bool:
        """Switch every object to the program written for its model and lights.

        The next frame builds those not built before (about 0.1 s each on llvmpipe); an
        interactive view's owner calls this when the edits pause. A hidden object keeps
        its program (a frame would not build the new one). Returns whether any object
        switched (the owner then renders).
        """
        self.plans_pending = False
        switched = False
        for oa in self.objects:
            program = self._program(oa, build=True)
            if (installed(oa.actor) or ("", ""))[0] != program:
                oa.uniforms.upload({}, program)  # the uniforms are the same
                switched = True
        return switched

    def set_normal_mode(self, i: int, mode: str | None) -> None:
        """Draw object ``i``'s normals with ``mode`` in place of the scene's (None: the scene's).

        ``mode``: one of :data:`~vislight.core.transforms.NORMAL_MATRIX_MODES` (the transform
        lab draws ``"inverse-transpose-unnormalized"``, which no scene holds).
        """
        self.objects[i].normal_mode = mode
        self._upload(self.objects[i])

    def _resolution(self, i: int) -> int:
        """Object ``i``'s resolution: its own, the chosen one, or (stale) the one drawn."""
        obj = self.scene.objects[i]
        if obj.resolution != "auto":
            return int(obj.resolution)
        if i in self.resolutions:
            return self.resolutions[i]
        if i < len(self.objects) and self.objects[i].resolution:
            self.auto_stale.add(i)
            return self.objects[i].resolution
        return fixed_resolution(obj)

    def set_resolution(self, i: int, resolution: int) -> bool:
        """Draw "auto" object ``i`` at ``resolution``; return whether its mesh changed."""
        self.resolutions[i] = int(resolution)
        self.auto_stale.discard(i)
        if self.objects[i].resolution == int(resolution):
            return False
        self._update_geometry(i)
        return True

    def _update_geometry(self, i: int) -> None:
        oa = self.objects[i]
        obj = self.scene.objects[i]
        res = self._resolution(i) if obj.shape != "mesh" else None
        oa.mesh = object_mesh(obj, self.base_dir, res)
        oa.resolution = res
        oa.mapper.SetInputData(to_polydata(oa.mesh))
        oa.closed = mesh_is_closed(oa.mesh) if obj.shape == "mesh" else None
        oa.colored = None  # a new polydata: no colours on it yet
        self._color_by_data(oa)

    def _color_by_data(self, oa: ObjectActor) -> None:
        """Colour object ``oa`` by its ``scalars`` (none: by its material), if that changed."""
        from vislight.scene.load import field_name

        obj = self.scene.objects[oa.index]
        key = (id(oa.mesh), obj.scalars, obj.cmap, None if obj.clim is None else tuple(obj.clim))
        if key == oa.colored:
            return
        apply_data_color(oa.actor, oa.mesh, obj, field_name(("objects", oa.index, "scalars")))
        oa.colored = key

    def _update_colors(self, i: int) -> None:
        """Object ``i``'s colours by data, after a MATERIAL change (``scalars`` and co.)."""
        oa = self.objects[i]
        obj = self.scene.objects[i]
        if obj.scalars is not None and obj.scalars not in (
                *oa.mesh.info.get("point_data", {}), *oa.mesh.info.get("cell_data", {})):
            self._update_geometry(i)  # another array: read (the cache) and follow the normals
        else:
            self._color_by_data(oa)

    def _update_transform(self, i: int) -> None:
        oa = self.objects[i]
        obj = self.scene.objects[i]
        world = object_matrix(obj)
        check_renderable(world)
        oa.world = world
        oa.actor.SetUserMatrix(vtk_matrix(world))

    # -- following edits ---------------------------------------------------------------
    def set_scene(self, scene, key: str = "") -> None:
        """Take a new version of the scene; ``key`` says what changed (``""``: anything)."""
        self.scene = scene
        self.apply(key)

    def apply(self, key: str) -> None:
        """Update VTK for a change of ``key`` with the least work.

        ``key``: a :class:`~vislight.scene.Change` (or a dotted key, classified here).
        """
        change = Change(key)
        kind, i = change.kind, change.index
        if kind is Kind.SCENE:
            self._opening = True  # until its first frame is drawn
        if kind in (Kind.SCENE, Kind.OBJECTS, Kind.OTHER) or len(self.scene.objects) != len(
                self.objects):
            self._setup_window()
            self.rebuild()
        elif kind is Kind.WINDOW:
            self._setup_window()
        elif kind is Kind.CAMERA:
            self.apply_camera()
        elif kind is Kind.TRANSFORM:
            self._update_transform(i)
        elif kind is Kind.VISIBILITY:
            self.objects[i].actor.SetVisibility(bool(self.scene.objects[i].visible))
        elif kind is Kind.GEOMETRY:
            self._update_geometry(i)
        elif kind is Kind.MATERIAL and i is not None:
            self._update_colors(i)  # scalars, cmap, clim: nothing to do when they stay
        if kind not in NO_UNIFORMS:  # the uniforms are a function of the scene: send the diff
            for oa in self.objects:
                if change.is_of(oa.index):
                    self._upload(oa)
        if kind not in (Kind.SCENE, Kind.ARROWS, Kind.LABEL):
            # an "auto" resolution depends on the object's shape, shading, material and view:
            # mark it stale; the owner re-chooses (the CLI resolves before building; the GUI
            # when the user pauses, as choosing takes a few tenths of a second)
            for oa in self.objects:
                if self.scene.objects[oa.index].resolution == "auto" and change.is_of(oa.index):
                    self.auto_stale.add(oa.index)
        for ov in self.overlays:
            ov.apply(self, change)

    def apply_camera(self) -> None:
        """Set VTK's camera from the scene."""
        set_camera(self.renderer, self.scene.camera)

    def eye(self) -> np.ndarray:
        """The camera position VTK is using now."""
        return np.asarray(self.renderer.GetActiveCamera().GetPosition(), float)

    def view(self) -> np.ndarray:
        """The world-to-view matrix VTK is drawing with now."""
        m = self.renderer.GetActiveCamera().GetModelViewTransformMatrix()
        return np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)], float)

    def _warm_programs(self) -> list:
        """Have VTK build every lighting program (:data:`PROGRAMS`) in the first frame.

        One zero-area triangle per program draws no pixel but makes VTK compile and cache
        the program, so the first switch of interpolation (fragment <-> vertex or flat) finds
        it ready: no click ever compiles a shader. They are removed after that frame.
        """
        scene = self.scene if self.scene.objects else Scene()
        tri = TriMesh(np.tile(self.renderer.GetActiveCamera().GetFocalPoint(), (3, 1)),
                      np.array([[0, 1, 2]]), np.tile([0.0, 0.0, 1.0], (3, 1)))
        warmers = []
        for program in PROGRAMS:
            mapper, actor = mesh_actor(tri)
            actor.PickableOff()
            UniformUploader(actor).upload(uniforms_for(scene, 0, self.eye(), world=np.eye(4)))
            install_replacements(actor, program=program)
            self.builds.watch(mapper)
            self.renderer.AddActor(actor)
            warmers.append(actor)
        return warmers

    def _on_render_end(self, *_args) -> None:
        self._opening = False
        if self._warmers:
            for actor in self._warmers:
                self.renderer.RemoveActor(actor)
            self._warmers = []

    def _towards_viewer(self) -> np.ndarray:
        """The unit vector from the focal point to the eye VTK uses now (infinite viewer)."""
        return -np.asarray(self.renderer.GetActiveCamera().GetDirectionOfProjection(), float)

    def _on_render_start(self, *_args) -> None:
        for oa in self.objects:
            if oa.colored is not None and oa.colored[1] is not None:
                # our defines follow how VTK colours it (a preview's polydata has no data)
                follow_data_color(oa.actor)
        # per frame, only when the camera moved: the eye-relative uniforms (PER_EYE) change
        # (the view matrix too: a roll about the view direction turns vlViewToRel)
        key = self.eye().tobytes() + self._towards_viewer().tobytes() + self.view().tobytes()
        if key == self._eye_key:
            return
        self._eye_key = key
        eye = self._eye_uniforms()  # the same for every object
        for oa in self.objects:
            self._upload(oa, eye)

    # -- output ---------------------------------------------------------------------------
    @property
    def triangles(self) -> int:
        """Triangles drawn, over all visible objects."""
        return sum(oa.mesh.n_faces for oa, o in zip(self.objects, self.scene.objects) if o.visible)

    def render(self) -> float:
        """Render one frame and wait for it; return its wall time in milliseconds."""
        rw = self.plotter.ren_win
        self.renderer.ResetCameraClippingRange()
        t0 = time.perf_counter()
        rw.Render()
        rw.WaitForCompletion()
        ms = (time.perf_counter() - t0) * 1e3
        self.frame_ms.append(ms)
        return ms

    def image(self) -> np.ndarray:
        """Render and return the frame as ``(height, width, 3)`` uint8, row 0 at the top."""
        self.render()
        return read_pixels(self.plotter.ren_win)

    def close(self) -> None:
        """Release the plotter (offscreen views own theirs)."""
        self.plotter.close()

