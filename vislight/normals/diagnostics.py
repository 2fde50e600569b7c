"""What is wrong with a mesh's normals, and how wrong each normal matrix makes them (numpy only).

:func:`diagnose` checks any triangle mesh (a shipped shape or a user's PLY/STL/OBJ/VTP):
NaN and zero-length normals, normals that are not unit length, normals that face inward
(against the faces' winding, or against the outside of a closed mesh), seams (vertices at
one position with different normals), degenerate faces, and, where the surface is
analytic, the angle between each normal and the exact one.

:func:`normal_matrix_errors` transforms the mesh's normals by each normal matrix
(``"inverse-transpose"`` and the lecture's ``"model"``) and measures them against the
exact normals of the transformed surface (:mod:`vislight.normals.exact`, from the exact
object-space normals evaluated on the analytic surface (:class:`vislight.normals.computed.Surface`),
not taken from the tessellation); a mesh file has no analytic surface, so there the
reference is the area-weighted vertex normals of the transformed mesh.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vislight.core.geometry import TriMesh
from vislight.core.transforms import SCENE_NORMAL_MATRIX_MODES, angle_between_deg, transform_normals, unit
from vislight.normals.computed import Surface, edge_pairs, face_normals, vertex_normals, weld
from vislight.normals.exact import exact_world_normals

#: normals of one position that differ by more than this (degrees) make a seam
SEAM_ANGLE_DEG = 1.0
#: a normal whose length differs from 1 by more than this is reported as not unit
UNIT_TOLERANCE = 1e-3


def angle_stats(err: np.ndarray | None) -> dict:
    """Mean, max and 99th percentile of angles in degrees, NaN entries left out."""
    if err is None:
        return {"mean": None, "max": None, "p99": None, "count": 0}
    e = np.asarray(err, float)
    e = e[np.isfinite(e)]
    if e.size == 0:
        return {"mean": None, "max": None, "p99": None, "count": 0}
    return {"mean": float(e.mean()), "max": float(e.max()),
            "p99": float(np.percentile(e, 99)), "count": int(e.size)}


@dataclass
class NormalsReport:
    """The diagnostics of one mesh's normals (object space). Counts are of vertices or faces."""

    n_points: int
    n_faces: int
    has_normals: bool
    nan: int
    zero_length: int
    non_unit: int
    inward: int
    """Normals pointing to the inside: against the winding, or against the outside of a
    closed mesh whose winding is inverted."""
    inward_vs_winding: int
    closed: bool
    signed_volume: float
    inverted_winding: bool
    inconsistent_edges: int
    boundary_edges: int
    seam_vertices: int
    seam_positions: int
    max_seam_angle_deg: float
    degenerate_faces: int
    unused_vertices: int
    #: per vertex: the angle to the exact normal (NaN where there is none); None for a mesh file
    error_deg: np.ndarray | None = None
    #: per vertex: the angle to the face-based (area-weighted) normal of the same vertex
    vs_faces_deg: np.ndarray = field(default_factory=lambda: np.zeros(0))
    undefined: int = 0
    #: indices, for pointing at them (the first few go into :meth:`to_dict`)
    inward_index: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    seam_index: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    bad_index: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    degenerate_index: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))

    def problems(self) -> list[str]:
        """Human-readable lines, one per kind of problem found (empty when all is well).

        Vertices in no face are counted (``unused_vertices``) but not listed: they are
        never drawn (a UV sphere keeps one spare vertex at each pole).
        """
        out = []
        if not self.has_normals:
            out.append("the mesh has no normals (face-based ones are computed)")
        if self.nan:
            out.append(f"{self.nan} normals hold NaN or Inf")
        if self.zero_length:
            out.append(f"{self.zero_length} normals have zero length")
        if self.non_unit:
            out.append(f"{self.non_unit} normals are not unit length")
        if self.inward:
            out.append(f"{self.inward} normals point inward")
        if self.inverted_winding:
            out.append("the faces are wound inside out (negative volume)")
        if self.inconsistent_edges:
            out.append(f"{self.inconsistent_edges} edges join faces of opposite winding")
        if self.seam_positions:
            out.append(f"{self.seam_vertices} vertices at {self.seam_positions} positions carry "
                       f"different normals (seams, up to {self.max_seam_angle_deg:.1f} deg)")
        if self.degenerate_faces:
            out.append(f"{self.degenerate_faces} degenerate faces (zero area)")
        return out

    def to_dict(self, first: int = 10) -> dict:
        """A JSON-able summary (no per-vertex arrays; the first few indices of each problem)."""
        d = {
            "n_points": self.n_points, "n_faces": self.n_faces, "has_normals": self.has_normals,
            "nan": self.nan, "zero_length": self.zero_length, "non_unit": self.non_unit,
            "inward": self.inward, "inward_vs_winding": self.inward_vs_winding,
            "closed": self.closed, "signed_volume": self.signed_volume,
            "inverted_winding": self.inverted_winding,
            "inconsistent_edges": self.inconsistent_edges, "boundary_edges": self.boundary_edges,
            "seam_vertices": self.seam_vertices, "seam_positions": self.seam_positions,
            "max_seam_angle_deg": self.max_seam_angle_deg,
            "degenerate_faces": self.degenerate_faces, "unused_vertices": self.unused_vertices,
            "angle_error_deg": angle_stats(self.error_deg) if self.error_deg is not None else None,
            "undefined": self.undefined,
            "vs_faces_deg": angle_stats(self.vs_faces_deg),
            "first": {
                "inward": self.inward_index[:first].tolist(),
                "seam": self.seam_index[:first].tolist(),
                "bad": self.bad_index[:first].tolist(),
                "degenerate_faces": self.degenerate_index[:first].tolist(),
            },
            "problems": self.problems(),
        }
        return d


def degenerate_faces(points: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """A mask of faces with a repeated vertex or (relative to the mesh size) zero area."""
    faces = np.asarray(faces)
    if len(faces) == 0:
        return np.zeros(0, bool)
    diag = float(np.linalg.norm(points.max(0) - points.min(0))) or 1.0
    area2 = np.linalg.norm(face_normals(points, faces, normalize=False), axis=1)
    rep = (faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2]) | (faces[:, 0] == faces[:, 2])
    return rep | (area2 <= 1e-12 * diag * diag)


def diagnose(mesh: TriMesh, surface: Surface | None = None) -> NormalsReport:
    """Check a mesh's normals; with ``surface``, also against its exact normals.

    Parameters
    ----------
    mesh : TriMesh
        Object-space points, faces and normals (``None`` normals are reported and replaced
        by face-based ones for the other checks).
    surface : Surface, optional
        The analytic surface the mesh tessellates.
    """
    pts = np.asarray(mesh.points, float)
    faces = np.asarray(mesh.faces, np.int64)
    n = len(pts)
    winding = vertex_normals(pts, faces, "area")
    has = mesh.normals is not None
    nrm = np.asarray(mesh.normals, float) if has else winding.copy()
    finite = np.all(np.isfinite(nrm), axis=1)
    length = np.where(finite, np.linalg.norm(np.where(finite[:, None], nrm, 0.0), axis=1), 0.0)
    zero = finite & (length <= 1e-8)
    usable = finite & ~zero
    non_unit = usable & (np.abs(length - 1.0) > UNIT_TOLERANCE)
    nrm_u = unit(np.where(usable[:, None], nrm, 0.0))

    # topology on welded vertices (seams and duplicated rims are not holes)
    first, inverse = weld(pts)
    fw = inverse[faces] if len(faces) else faces
    deg = degenerate_faces(pts, faces)
    good = fw[~deg]
    pairs, _k, same = edge_pairs(good)
    nonmanifold = _count_nonmanifold(good)
    boundary = _count_edges(good) - len(pairs) - nonmanifold
    closed = bool(len(good) > 0 and boundary == 0 and nonmanifold == 0)
    p = pts[faces[~deg]]
    volume = float(np.sum(np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2]))) / 6.0)
    inverted = bool(closed and volume < 0)

    used = np.zeros(n, bool)
    used[faces.ravel()] = True
    wn_ok = np.linalg.norm(winding, axis=1) > 0
    dot = np.einsum("ij,ij->i", nrm_u, winding)
    against = usable & wn_ok & (dot < 0)
    inward = (usable & wn_ok & (dot > 0)) if inverted else against
    vs_faces = np.full(n, np.nan)
    ok = usable & wn_ok
    vs_faces[ok] = angle_between_deg(nrm_u[ok], winding[ok])

    # seams: several vertices at one position, normals differing
    ref = nrm_u[first[inverse]]
    ang = np.zeros(n)
    both = usable & usable[first[inverse]]
    ang[both] = angle_between_deg(nrm_u[both], ref[both])
    group_max = np.zeros(len(first))
    np.maximum.at(group_max, inverse, ang)
    size = np.bincount(inverse, minlength=len(first))
    seam_group = (size > 1) & (group_max > SEAM_ANGLE_DEG)
    seam = seam_group[inverse]

    error = None
    undefined = 0
    if surface is not None:
        exact, defined = surface.exact_normals(pts, near=np.where(usable[:, None], nrm_u, winding))
        error = np.full(n, np.nan)
        sel = defined & usable
        error[sel] = angle_between_deg(nrm_u[sel], exact[sel])
        undefined = int(np.sum(~defined))

    bad = ~finite | zero
    return NormalsReport(
        n_points=n, n_faces=len(faces), has_normals=has,
        nan=int(np.sum(~finite)), zero_length=int(np.sum(zero)), non_unit=int(np.sum(non_unit)),
        inward=int(np.sum(inward)), inward_vs_winding=int(np.sum(against)),
        closed=closed, signed_volume=volume, inverted_winding=inverted,
        inconsistent_edges=int(np.sum(same)), boundary_edges=int(boundary),
        seam_vertices=int(np.sum(seam)), seam_positions=int(np.sum(seam_group)),
        max_seam_angle_deg=float(group_max[seam_group].max()) if seam_group.any() else 0.0,
        degenerate_faces=int(np.sum(deg)), unused_vertices=int(np.sum(~used)),
        error_deg=error, vs_faces_deg=vs_faces, undefined=undefined,
        inward_index=np.flatnonzero(inward), seam_index=np.flatnonzero(seam),
        bad_index=np.flatnonzero(bad), degenerate_index=np.flatnonzero(deg),
    )


def _edge_keys(faces: np.ndarray) -> np.ndarray:
    a = faces.ravel()
    b = faces[:, [1, 2, 0]].ravel()
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    return lo.astype(np.int64) * (int(faces.max()) + 1 if len(faces) else 1) + hi


def _count_edges(faces: np.ndarray) -> int:
    """Distinct undirected edges."""
    if len(faces) == 0:
        return 0
    return int(len(np.unique(_edge_keys(faces))))


def _count_nonmanifold(faces: np.ndarray) -> int:
    """Edges shared by more than two faces."""
    if len(faces) == 0:
        return 0
    _, counts = np.unique(_edge_keys(faces), return_counts=True)
    return int(np.sum(counts > 2))


# -- normal matrices ----------------------------------------------------------------------


def surface_world_normals(mesh: TriMesh, surface: Surface | None, world: np.ndarray,
                          near: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The exact unit normals of the transformed surface at the mesh's vertices.

    With a surface: its exact object-space normals, transformed by
    :func:`vislight.normals.exact.exact_world_normals` (the transformed surface's true
    normals). Without (a mesh file): the area-weighted vertex normals of the mesh,
    transformed the same way, the best reference a tessellation has.

    Returns
    -------
    normals, defined : ndarray
    """
    world = np.asarray(world, float)
    if surface is not None:
        hint = near if near is not None else mesh.normals
        exact, defined = surface.exact_normals(mesh.points, near=hint)
        wn = exact_world_normals(world, exact)
        return wn, defined & (np.linalg.norm(wn, axis=1) > 0)
    wn = exact_world_normals(world, vertex_normals(np.asarray(mesh.points, float), mesh.faces, "area"))
    return wn, np.linalg.norm(wn, axis=1) > 0


def normal_matrix_errors(mesh: TriMesh, surface: Surface | None, world: np.ndarray,
                         modes=SCENE_NORMAL_MATRIX_MODES) -> dict[str, np.ndarray]:
    """Per-vertex angle (degrees) between each mode's normals and the exact ones.

    NaN where the surface has no normal (a cone's apex) or the mesh's normal is zero/NaN
    or vanishes under the matrix.
    """
    nrm = np.asarray(mesh.normals, float)
    finite = np.all(np.isfinite(nrm), axis=1)
    nrm = np.where(finite[:, None], nrm, 0.0)
    exact, defined = surface_world_normals(mesh, surface, world, near=nrm)
    out = {}
    for mode in modes:
        wn = transform_normals(world, nrm, mode)
        ok = defined & finite & (np.linalg.norm(wn, axis=1) > 0)
        err = np.full(len(nrm), np.nan)
        err[ok] = angle_between_deg(wn[ok], exact[ok])
        out[mode] = err
    return out


def object_report(mesh: TriMesh, surface: Surface | None, world: np.ndarray) -> dict:
    """The JSON-able diagnostics of one object: both normal matrices and the mesh checks."""
    rep = diagnose(mesh, surface)
    errs = normal_matrix_errors(mesh, surface, world)
    return {
        "reference": "analytic" if surface is not None else "faces",
        "normal_matrix": {m: {"angle_error_deg": angle_stats(e)} for m, e in errs.items()},
        "diagnostics": rep.to_dict(),
    }
