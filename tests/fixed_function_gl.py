"""Mesa's fixed-function OpenGL lighting as an oracle for Gouraud (run as a subprocess).

``python tests/fixed_function_gl.py IN.npz OUT.npy`` draws ``points`` (N, 3) with
``normals`` (N, 3) as GL_POINTS through the legacy pipeline (a compatibility-profile
context from EGL's surfaceless platform, PyOpenGL) and writes the RGB image (H, W, 3)
uint8, row 0 at the top. The camera, light and material come from the npz too.

Fixed-function lighting is per vertex (Gouraud) by definition (OpenGL 2.1 spec, 2.14.1):
``c = e + a_cm * a_cs + sum_i [a_cm a_cli + (n.l) d_cm d_cli + f_i (n.h)^s s_cm s_cli]``,
``f_i = 1`` where ``n.l != 0`` (else 0) and ``n.l``, ``n.h`` clamped at 0, ``h`` = l + v
normalised with the local viewer on, then clamped to [0, 1]: our ``blinn-phong``
model with ``interpolation = "vertex"``, given the global ambient ``a_cs = 0``, no
attenuation (constant 1) and no spot light. Run in its own process: PyOpenGL must pick
its EGL platform before it is imported, apart from VTK's own context.
"""

from __future__ import annotations

import os
import sys

os.environ["PYOPENGL_PLATFORM"] = "egl"
os.environ.setdefault("EGL_PLATFORM", "surfaceless")

import ctypes  # noqa: E402

import numpy as np  # noqa: E402


def render(d: dict) -> np.ndarray:
    """Draw the points lit by fixed-function OpenGL; return (H, W, 3) uint8, row 0 on top."""
    from OpenGL import EGL, GL

    w, h = (int(x) for x in d["size"])
    dpy = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor)):
        raise RuntimeError("eglInitialize failed")
    attrs = (EGL.EGLint * 13)(
        EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8,
        EGL.EGL_BLUE_SIZE, 8, EGL.EGL_DEPTH_SIZE, 24, EGL.EGL_RENDERABLE_TYPE,
        EGL.EGL_OPENGL_BIT, EGL.EGL_NONE)
    cfg, n = EGL.EGLConfig(), EGL.EGLint()
    if not EGL.eglChooseConfig(dpy, attrs, ctypes.pointer(cfg), 1, ctypes.pointer(n)) or not n.value:
        raise RuntimeError("no EGL config with OpenGL and a pbuffer")
    surf = EGL.eglCreatePbufferSurface(
        dpy, cfg, (EGL.EGLint * 5)(EGL.EGL_WIDTH, w, EGL.EGL_HEIGHT, h, EGL.EGL_NONE))
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    ctx = EGL.eglCreateContext(dpy, cfg, EGL.EGL_NO_CONTEXT, None)
    if not EGL.eglMakeCurrent(dpy, surf, surf, ctx):
        raise RuntimeError("eglMakeCurrent failed")
    if b"Compatibility" not in GL.glGetString(GL.GL_VERSION) and \
            not GL.glGetString(GL.GL_VERSION).startswith((b"1.", b"2.", b"3.0")):
        raise RuntimeError(f"no compatibility context: {GL.glGetString(GL.GL_VERSION)}")

    GL.glViewport(0, 0, w, h)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    near, far = 0.1, 100.0
    t = np.tan(np.radians(float(d["view_angle"])) / 2.0) * near
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-t * w / h, t * w / h, -t, t, near, far)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    view = np.asarray(d["view"], float)  # world -> eye, 4x4
    GL.glLoadMatrixd(view.T.ravel())  # column-major
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_TRUE)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_FALSE)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (*map(float, d["light_position"]), 1.0))
    for name, key in ((GL.GL_AMBIENT, "ia"), (GL.GL_DIFFUSE, "id"), (GL.GL_SPECULAR, "is")):
        GL.glLightfv(GL.GL_LIGHT0, name, (*map(float, d[key]), 1.0))
    for name, key in ((GL.GL_AMBIENT, "ka"), (GL.GL_DIFFUSE, "kd"), (GL.GL_SPECULAR, "ks")):
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, name, (*map(float, d[key]), 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, float(d["shininess"]))
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glPointSize(1.0)
    GL.glBegin(GL.GL_POINTS)
    for p, nrm in zip(np.asarray(d["points"], float), np.asarray(d["normals"], float)):
        GL.glNormal3d(*nrm)
        GL.glVertex3d(*p)
    GL.glEnd()
    GL.glFinish()
    raw = GL.glReadPixels(0, 0, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
    img = np.frombuffer(raw, np.uint8).reshape(h, w, 3)[::-1].copy()
    EGL.eglMakeCurrent(dpy, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
    EGL.eglTerminate(dpy)
    return img


if __name__ == "__main__":
    data = dict(np.load(sys.argv[1]))
    np.save(sys.argv[2], render(data))
