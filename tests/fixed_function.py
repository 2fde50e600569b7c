"""Mesa's fixed-function OpenGL lighting, an outside oracle for our per-vertex (Gouraud) GLSL.

OpenGL 1.x lighting (glLight, glMaterial, glLightModel) in a legacy compatibility-profile
context, created through EGL on Mesa's surfaceless platform (no X server, no window), with
PyOpenGL. The same triangles, normals, camera, lights and material as a vislight scene
object are drawn with ``GL_SMOOTH`` shading: OpenGL lights each vertex (OpenGL 2.1,
section 2.14.1) and interpolates the colours, which is what ``interpolation = "vertex"``
claims to do. Reusable: :func:`render_fixed_function` takes a scene and draws its objects.

Mapping of the scene onto OpenGL:

* lights: GL_POSITION (w = 0 and the direction *to* the light for a directional one),
  GL_SPOT_DIRECTION / GL_SPOT_CUTOFF / GL_SPOT_EXPONENT, GL_*_ATTENUATION, GL_AMBIENT,
  GL_DIFFUSE, GL_SPECULAR, all given while MODELVIEW holds the view matrix (so OpenGL takes
  them to eye space as it does);
* ``[lighting]``: GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER,
  GL_LIGHT_MODEL_TWO_SIDE (``"auto"`` resolved as vislight resolves it);
* material: GL_AMBIENT = ka, GL_DIFFUSE = kd, GL_SPECULAR = ks, GL_SHININESS (OpenGL allows
  0..128), GL_EMISSION;
* geometry: world-space vertices and normals (the scene's model and normal matrices applied
  here in float64), GL_NORMALIZE on; the projection is VTK's (vertical view angle).

Fixed-function specular is Blinn-Phong: compare with ``model = "blinn-phong"``.
"""

from __future__ import annotations

import ctypes
import os

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("EGL_PLATFORM", "surfaceless")


def _in_own_process(func, *args):
    """``func(*args)`` in a fresh interpreter (spawned): its EGL display and context never
    meet VTK's or Qt's in the test process (an in-process context failed with
    EGL_BAD_ACCESS in an xdist worker that had run GUI tests before)."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn")) as pool:
        return pool.submit(func, *args).result(timeout=300)


_AVAILABLE: list = []


def available() -> str | None:
    """None when a fixed-function context can be made here, else why not (one line)."""
    if not _AVAILABLE:
        try:
            _AVAILABLE.append(_in_own_process(_available_here))
        except Exception as exc:  # noqa: BLE001 - any failure means "not here"
            _AVAILABLE.append(f"{type(exc).__name__}: {exc}".splitlines()[0])
    return _AVAILABLE[0]


def _available_here() -> str | None:
    try:
        with FixedFunctionContext(16, 16) as ctx:
            return None if "Compatibility" in ctx.version or ctx.version.startswith(
                ("1.", "2.", "3.0")) else f"no compatibility profile ({ctx.version})"
    except Exception as exc:  # noqa: BLE001 - any failure means "not here"
        return f"{type(exc).__name__}: {exc}".splitlines()[0]


class FixedFunctionContext:
    """An offscreen legacy OpenGL context (EGL pbuffer), current while in a ``with``."""

    def __init__(self, width: int, height: int):
        self.width, self.height = int(width), int(height)
        self.version = ""

    def __enter__(self) -> FixedFunctionContext:
        from OpenGL import EGL, GL

        self._egl = EGL
        dpy = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
        major, minor = EGL.EGLint(), EGL.EGLint()
        if not EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor)):
            raise RuntimeError("eglInitialize failed")
        attrs = (EGL.EGLint * 13)(
            EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RED_SIZE, 8,
            EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8, EGL.EGL_DEPTH_SIZE, 24,
            EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_NONE)
        cfg, n = EGL.EGLConfig(), EGL.EGLint()
        if not EGL.eglChooseConfig(dpy, attrs, ctypes.pointer(cfg), 1, ctypes.pointer(n)) or (
                n.value < 1):
            raise RuntimeError("no EGL config for desktop OpenGL with a pbuffer")
        surf = EGL.eglCreatePbufferSurface(
            dpy, cfg, (EGL.EGLint * 5)(EGL.EGL_WIDTH, self.width, EGL.EGL_HEIGHT,
                                       self.height, EGL.EGL_NONE))
        EGL.eglBindAPI(EGL.EGL_OPENGL_API)
        ctx = EGL.eglCreateContext(dpy, cfg, EGL.EGL_NO_CONTEXT, (EGL.EGLint * 5)(
            EGL.EGL_CONTEXT_MAJOR_VERSION, 2, EGL.EGL_CONTEXT_MINOR_VERSION, 1, EGL.EGL_NONE))
        if not ctx or not EGL.eglMakeCurrent(dpy, surf, surf, ctx):
            raise RuntimeError("cannot make a legacy OpenGL context current")
        self._dpy, self._surf, self._ctx = dpy, surf, ctx
        self.version = GL.glGetString(GL.GL_VERSION).decode()
        self.renderer = GL.glGetString(GL.GL_RENDERER).decode()
        return self

    def __exit__(self, *exc) -> None:
        EGL = self._egl
        EGL.eglMakeCurrent(self._dpy, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE,
                           EGL.EGL_NO_CONTEXT)
        EGL.eglDestroyContext(self._dpy, self._ctx)
        EGL.eglDestroySurface(self._dpy, self._surf)
        EGL.eglTerminate(self._dpy)


def view_matrix(camera) -> np.ndarray:
    """World -> eye (OpenGL's: the eye looks down -z), as gluLookAt builds it."""
    pos = np.asarray(camera.position, float)
    f = np.asarray(camera.focal_point, float) - pos
    f /= np.linalg.norm(f)
    s = np.cross(f, np.asarray(camera.view_up, float))
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ pos
    return m


def projection_matrix(view_angle: float, aspect: float, near: float, far: float) -> np.ndarray:
    """gluPerspective (vertical view angle in degrees), VTK's projection."""
    f = 1.0 / np.tan(np.radians(view_angle) / 2.0)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
                     [0, 0, -1, 0]], float)


def render_fixed_function(scene, meshes, size: tuple[int, int] | None = None) -> np.ndarray:
    """Draw objects with OpenGL's fixed-function lighting; return ``(H, W, 3)`` uint8.

    Drawn in a process of its own (see :func:`_in_own_process`); the arguments are those of
    :func:`render_here`.
    """
    return _in_own_process(render_here, scene, meshes, size)


def render_here(scene, meshes, size: tuple[int, int] | None = None) -> np.ndarray:
    """Draw objects with OpenGL's fixed-function lighting in this process; ``(H, W, 3)`` uint8.

    Parameters
    ----------
    scene : Scene
        Camera, lights, ``[lighting]``, window background, objects' materials.
    meshes : list of (index, TriMesh, closed)
        Object ``index`` of the scene as drawn (object space, with normals), and whether it
        is a closed surface (for ``two_sided = "auto"``).
    size : (width, height), optional
        The window's by default.
    """
    from OpenGL import GL

    from vislight.core.lighting import two_sided
    from vislight.core.transforms import normal_matrix, object_matrix, transform_points

    w, h = size or tuple(scene.window.size)
    with FixedFunctionContext(w, h):
        GL.glViewport(0, 0, w, h)
        GL.glClearColor(*scene.window.background, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glShadeModel(GL.GL_SMOOTH)
        GL.glEnable(GL.GL_NORMALIZE)
        GL.glMatrixMode(GL.GL_PROJECTION)
        view = view_matrix(scene.camera)
        dist = float(np.linalg.norm(np.asarray(scene.camera.position, float)))
        proj = projection_matrix(scene.camera.view_angle, w / h, 0.01, 10.0 * dist + 100.0)
        GL.glLoadMatrixd(proj.T.ravel())
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadMatrixd(view.T.ravel())
        GL.glEnable(GL.GL_LIGHTING)
        lm = scene.lighting
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (*lm.global_ambient, 1.0))
        GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, int(lm.local_viewer))
        for j, li in enumerate([li for li in scene.lights if li.enabled]):
            gl_light = GL.GL_LIGHT0 + j
            GL.glEnable(gl_light)
            d = np.asarray(li.direction, float)
            d = d / np.linalg.norm(d)
            if li.type == "directional":
                GL.glLightfv(gl_light, GL.GL_POSITION, (*(-d), 0.0))
            else:
                GL.glLightfv(gl_light, GL.GL_POSITION, (*li.position, 1.0))
            # every light's attenuation goes to GL, whatever its type: OpenGL's own rule
            # (2.14.1: a light at infinity, w = 0, is not attenuated) decides, not ours
            kc, kl, kq = li.attenuation
            GL.glLightf(gl_light, GL.GL_CONSTANT_ATTENUATION, kc)
            GL.glLightf(gl_light, GL.GL_LINEAR_ATTENUATION, kl)
            GL.glLightf(gl_light, GL.GL_QUADRATIC_ATTENUATION, kq)
            # a spot's cone only for type "spot": GL's point light is the default cutoff 180
            # (a point light's leftover spot fields in our scene must not make it a spot)
            if li.type == "spot":
                GL.glLightfv(gl_light, GL.GL_SPOT_DIRECTION, tuple(d))
                GL.glLightf(gl_light, GL.GL_SPOT_CUTOFF, li.spot_cutoff)
                GL.glLightf(gl_light, GL.GL_SPOT_EXPONENT, li.spot_exponent)
            GL.glLightfv(gl_light, GL.GL_AMBIENT, (*li.ambient, 1.0))
            GL.glLightfv(gl_light, GL.GL_DIFFUSE, (*li.diffuse, 1.0))
            GL.glLightfv(gl_light, GL.GL_SPECULAR, (*li.specular, 1.0))
        for index, mesh, closed in meshes:
            obj = scene.objects[index]
            m = object_matrix(obj)
            pts = transform_points(m, np.asarray(mesh.points, float))
            nrm = np.asarray(mesh.normals, float) @ normal_matrix(m, "inverse-transpose").T
            GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE,
                             int(two_sided(lm.two_sided, closed)))
            mat = obj.material
            face = GL.GL_FRONT_AND_BACK
            GL.glMaterialfv(face, GL.GL_AMBIENT, (*mat.ka, 1.0))
            GL.glMaterialfv(face, GL.GL_DIFFUSE, (*mat.kd, 1.0))
            GL.glMaterialfv(face, GL.GL_SPECULAR, (*mat.ks, 1.0))
            GL.glMaterialfv(face, GL.GL_EMISSION, (*mat.emission, 1.0))
            GL.glMaterialf(face, GL.GL_SHININESS, min(float(mat.shininess), 128.0))
            GL.glBegin(GL.GL_TRIANGLES)
            for tri in np.asarray(mesh.faces):
                for k in tri:
                    GL.glNormal3dv(nrm[k])
                    GL.glVertex3dv(pts[k])
            GL.glEnd()
        GL.glFinish()
        raw = GL.glReadPixels(0, 0, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
    img = np.frombuffer(raw, np.uint8).reshape(h, w, 3)
    return np.ascontiguousarray(img[::-1])
