"""Mutation testing: plant plausible lighting mistakes in a copy of the repo, run the tests.

``make mutants`` (or ``python scripts/mutants.py [-j 2] [-k NAME]``). Each mutant is a list
of textual patches (file, pattern, replacement), applied to every occurrence in a fresh
copy of the working tree (the real tree is never touched); the copy's tests then run one
file at a time, each with ``-x`` (the first failure is enough to call the file a killer).
A pattern that no longer matches is an error: the tool stops with exit 2 and names it, so a
rewrite of the shaders or of ``lighting.py`` cannot silently turn a mutant into a no-op.

Prints a table: mutant, where the mistake is (glsl / numpy / both), the test files that
killed it (with the first failing test), and the score. Exit 1 when a mutant survives.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GLSL = "vislight/shaders/lighting.glsl"
VS = "vislight/shaders/gouraud_flat_vs_impl.glsl"
FLAT_FS = "vislight/shaders/gouraud_flat_fs_impl.glsl"
PHONG_FS = "vislight/shaders/phong_fs_impl.glsl"
PHONG_VS = "vislight/shaders/phong_vs_impl.glsl"
NUMPY = "vislight/core/lighting.py"
TRANSFORMS = "vislight/core/transforms.py"
UNIFORMS_PY = "vislight/scene/uniforms.py"  # the uniforms the shader reads (numpy)
SHADING_POINT = "vislight/core/shading_point.py"
SCENE_VIEW = "vislight/rendering/scene_view.py"

#: the test files run against each mutant, fastest and most pointed first
TESTS = ["tests/test_hand_derived.py", "tests/test_lighting.py", "tests/test_povray.py",
         "tests/test_render.py", "tests/test_reference.py", "tests/test_transforms.py",
         "tests/test_baselines.py", "tests/test_failure_regimes.py",
         "tests/test_gouraud_vertices.py", "tests/test_shading_point.py",
         "tests/test_change_kinds.py", "tests/test_api_scalars.py",
         "tests/test_light_plans.py", "tests/test_api.py"]


@dataclass(frozen=True)
class Mutant:
    """A named mistake: textual patches (file, pattern, replacement) of the tree.

    A patch may instead be a tuple of such triples: alternatives for different versions
    of the code (the first whose pattern matches is applied; none matching is an error).
    """

    name: str
    where: str  # "glsl", "numpy" or "both"
    patches: tuple

    def resolved(self, root: Path) -> list[tuple[str, str, str]]:
        """The (file, pattern, replacement) triples that match the tree at ``root``."""
        out = []
        for patch in self.patches:
            alts = patch if isinstance(patch[0], tuple) else (patch,)
            hit = next((a for a in alts if a[1] in (root / a[0]).read_text()), None)
            if hit is None:
                raise PatternGone("; ".join(f"{self.name}: {a[0]}: pattern {a[1]!r} not found"
                                            for a in alts))
            out.append(hit)
        return out


def M(name, where, *patches):  # noqa: N802
    """A mutant from its patches."""
    return Mutant(name, where, tuple(patches))


BLINN4_GLSL = ((GLSL, "blinn ? 0.5 * vlShininess : vlShininess",
                "blinn ? 2.0 * vlShininess : vlShininess"),
               (GLSL, "pow(max(c, 0.0), vlShininess)",
                "pow(max(c, 0.0), (blinn ? 4.0 : 1.0) * vlShininess)"))
BLINN4_NP = (NUMPY, "np.maximum(cos, 0.0) ** p.shininess",
             "np.maximum(cos, 0.0) ** (p.shininess * (4.0 if p.model == 'blinn-phong' else 1.0))")
UNGATED_GLSL = (GLSL, "ndl > ndlFloor", "ndl > ndlFloor - 2.0")
UNGATED_NP = (NUMPY, "np.maximum(cos, 0.0) ** p.shininess, 0.0)",
              "np.maximum(cos, 0.0) ** p.shininess, np.maximum(cos, 0.0) ** p.shininess)")
DIFF97_GLSL = (GLSL, "max(ndl, ndlFloor)", "0.97 * max(ndl, ndlFloor)")
DIFF97_NP = (NUMPY, "np.maximum(ndl, 0.0)", "0.97 * np.maximum(ndl, 0.0)")
HALF_GLSL = ((GLSL, "float nh = max(ndl + ndv, 0.0);\n  float hh = 2.0 + 2.0 * ldv;",
              "float nh = max(ndl - ndv, 0.0);\n  float hh = 2.0 - 2.0 * ldv;"),
             (GLSL, "vec3 hv = l + v;", "vec3 hv = l - v;"),
             (GLSL, "vlSafeNormalize(l + v)", "vlSafeNormalize(l - v)"))
HALF_NP = (NUMPY, "unit(l_vec + v)", "unit(l_vec - v)")
# reflect(l, n).v = l.v - 2 (n.l)(n.v): the sign of the dot-product form turned round
REFL_GLSL = ((GLSL, "2.0 * ndl * ndv - ldv", "ldv - 2.0 * ndl * ndv"),
             (GLSL, "2.0 * ndl * dot(n, v) - dot(l, v)", "dot(l, v) - 2.0 * ndl * dot(n, v)"),
             (GLSL, "dot(reflect(-l, n), v)", "dot(reflect(l, n), v)"))
REFL_NP = (NUMPY, "cos = _dot(reflect(-l_vec, n), v)", "cos = _dot(reflect(l_vec, n), v)")
LECT16_GLSL = (UNIFORMS_PY, "LECTURE_EXPONENT = LECTURE_SHININESS", "LECTURE_EXPONENT = 16.0")
LECT16_NP = (NUMPY, "LECTURE_SHININESS = 8.0", "LECTURE_SHININESS = 16.0")
AMBKD_GLSL = (UNIFORMS_PY, "* np.asarray(li.ambient, float) * ka", "* np.asarray(li.ambient, float) * kd")
AMBKD_NP = (NUMPY, "* p.ka", "* p.kd")

MUTANTS = [
    # the lighting models, in the GLSL only
    M("glsl: specular not gated by n.l > 0", "glsl", UNGATED_GLSL),
    M("glsl: diffuse not clamped (max(n.l, 0) -> n.l)", "glsl", (GLSL, "max(ndl, ndlFloor)", "ndl")),
    M("glsl: diffuse x 0.97", "glsl", DIFF97_GLSL),
    M("glsl: Blinn-Phong exponent x 4", "glsl", BLINN4_GLSL),
    M("glsl: half vector l - v", "glsl", HALF_GLSL),
    M("glsl: Phong reflect(l, n) for reflect(-l, n)", "glsl", REFL_GLSL),
    M("glsl: v = normalize(p) (towards the scene)", "glsl",
      (GLSL, "vlSafeNormalize(vlViewer.xyz - p)", "vlSafeNormalize(p - vlViewer.xyz)")),
    M("glsl: normal not re-normalised", "glsl", (GLSL, "? vlSafeNormalize(n) : n", "? n : n")),
    M("uniforms.py: ambient uses kd", "glsl", AMBKD_GLSL),
    M("uniforms.py: specular uses kd", "glsl",
      (UNIFORMS_PY, "* np.asarray(li.specular, float) * ks", "* np.asarray(li.specular, float) * kd")),
    M("glsl: directional light sign (l = direction of travel)", "glsl",
      (UNIFORMS_PY, "geom[i, 3, :3] = -d", "geom[i, 3, :3] = d")),
    M("glsl: directional light sign in the loop programs only", "glsl",
      (UNIFORMS_PY, "geom[i, 0] = [*(-d * FAR), 0.0]", "geom[i, 0] = [*(d * FAR), 0.0]")),
    # the programs written for the model and the lights
    M("glsl: a written program's Blinn-Phong lit as Phong", "glsl",
      (GLSL, "bool blinn = VL_MODEL == 2;", "bool blinn = VL_MODEL == 1;")),
    M("glsl: a written spot lit without its cone", "glsl",
      (GLSL, "#define VL_S(i) vlAddPlaced(i, true,", "#define VL_S(i) vlAddPlaced(i, false,")),
    M("uniforms.py: a directional light's ambient left out of the base colour", "glsl",
      (UNIFORMS_PY, "ambient = ambient + a", "ambient = ambient + 0.0 * a")),
    # the lecture model
    M("glsl: lecture normal re-normalised", "glsl",
      (UNIFORMS_PY, 'normal_code = (-1.0 if sh.model == "lecture"',
       'normal_code = (1.0 if sh.model == "lecture"')),
    M("glsl: lecture exponent 16", "glsl", LECT16_GLSL),
    M("uniforms.py: lecture diffuse 0.25 b", "glsl",
      (UNIFORMS_PY, 'colors[i, 1, :3] = on["diffuse"] * 0.5 * kd',
       'colors[i, 1, :3] = on["diffuse"] * 0.25 * kd')),
    # interpolation, flat normals, two-sided lighting, normal matrices in the shaders
    M("glsl: Gouraud colours not clamped before interpolation", "glsl",
      (VS, "c = vlModel == 3 ? c : clamp(c, 0.0, 1.0);", "c = c;")),
    M("glsl: Gouraud lit at the view-space position (not taken to world space)", "glsl",
      (VS, "vec3 vlPos = (vlViewToRel * vertexVCVSOutput).xyz;", "vec3 vlPos = vertexVCVSOutput.xyz;")),
    M("glsl: Gouraud normal without the normal matrix", "glsl",
      (VS, "vec3 n = vlNormalMatrix * normalMC;", "vec3 n = normalMC;")),
    M("glsl: Phong-shading normal without the normal matrix", "glsl",
      (PHONG_VS, "vlNormal = vlNormalMatrix * normalMC;", "vlNormal = normalMC;")),
    M("glsl: vertex interpolation ignored (lit per fragment)", "glsl",
      (FLAT_FS, "vlInterp == 1 ?", "vlInterp == 7 ?")),
    M("glsl: flat normal skips the normal matrix", "glsl",
      (FLAT_FS, "vlFaceNormalMatrix * vlSafeNormalize(vlFaceToObject * vlFace)",
       "vlSafeNormalize(vlFace)")),
    # (dropping the turn altogether is an equivalent mutant here: the screen-space cross
    # product already faces the eye on llvmpipe; turning it the wrong way is not)
    M("glsl: flat normal turned away from the eye", "glsl",
      (FLAT_FS, "dot(vlFace, vlPosOrColor) > 0.0 ? -vlFace : vlFace",
       "dot(vlFace, vlPosOrColor) > 0.0 ? vlFace : -vlFace")),
    M("glsl: back faces lit with the front normal (fragment)", "glsl",
      (PHONG_FS, "? vlNormal : -vlNormal", "? vlNormal : vlNormal")),
    # the numpy twin only
    M("numpy: specular not gated by n.l > 0", "numpy", UNGATED_NP),
    M("numpy: diffuse not clamped", "numpy", (NUMPY, "np.maximum(ndl, 0.0)", "ndl")),
    M("numpy: Blinn-Phong exponent x 4", "numpy", BLINN4_NP),
    M("numpy: half vector l - v", "numpy", HALF_NP),
    M("numpy: Phong reflect(l, n)", "numpy", REFL_NP),
    # (the lecture's exponent is one constant now, read by the uniforms too: planted there
    # it is the same mistake on both sides)
    M("both: the lecture's one constant 16", "both", LECT16_NP),
    M("numpy: directional light sign", "numpy",
      ((NUMPY, "np.broadcast_to(-p.light_direction", "np.broadcast_to(p.light_direction"),
       (NUMPY, "np.broadcast_to(-light.direction", "np.broadcast_to(light.direction"))),
    # the same mistake in both
    M("both: Blinn-Phong exponent x 4", "both", BLINN4_GLSL, BLINN4_NP),
    M("both: specular not gated by n.l > 0", "both", UNGATED_GLSL, UNGATED_NP),
    M("both: diffuse x 0.97", "both", DIFF97_GLSL, DIFF97_NP),
    M("both: half vector l - v", "both", HALF_GLSL, HALF_NP),
    M("both: Phong reflect(l, n)", "both", REFL_GLSL, REFL_NP),
    M("both: ambient uses kd", "both", AMBKD_GLSL, AMBKD_NP),
    # the normal matrix, computed once in numpy and used by the shader and the reference
    M("both: normal matrix inv(M) (not transposed)", "both",
      (TRANSFORMS, "return cof / det", "return cof.T / det")),
    M("both: normal matrix loses det's sign (mirrors)", "both",
      (TRANSFORMS, "return cof / det", "return cof / abs(det)")),
    M("glsl: spot cone test inverted", "glsl",
      (GLSL, "cs >= g[1].w ? pow(", "cs < g[1].w ? pow(")),
    M("uniforms.py: spot programs never chosen", "glsl",
      (UNIFORMS_PY, 'return f"{base}_spot" if spots else base', "return base")),
    # the products light_products multiplies on the CPU for the shader
    M("uniforms.py: global ambient not times ka", "glsl",
      ((UNIFORMS_PY, 'ambient = on["ambient"] * np.asarray(global_ambient, float) * ka',
        'ambient = on["ambient"] * np.asarray(global_ambient, float)'),
       (UNIFORMS_PY, "+ np.asarray(global_ambient, float) * ka)", "+ np.asarray(global_ambient, float))"))),
    M("uniforms.py: lambert gets the specular term", "glsl",
      (UNIFORMS_PY, 'spec = on["specular"] * (model != "lambert")', 'spec = on["specular"]')),
    M("uniforms.py: a term switched off still drawn (diffuse)", "glsl",
      (UNIFORMS_PY, 'colors[i, 1, :3] = on["diffuse"] * np.asarray', "colors[i, 1, :3] = np.asarray")),
    M("uniforms.py: the scene's normal matrix ignored (always mat3(M))", "glsl",
      (UNIFORMS_PY, "nm = normal_matrix(world, mode)", 'nm = normal_matrix(world, "model")')),
    # the one shading point (probe, lessons, reference) and the view's uniform cache
    M("numpy: a back face lit two-sided keeps its front normal (shading_point)", "numpy",
      (SHADING_POINT, "n = np.where(back[:, None], -n, n)", "n = n")),
    M("numpy: the probe's Gouraud colour from unclamped vertex colours", "numpy",
      (SHADING_POINT, 'else lit.total', "else lit.unclamped")),
    # colour by data (the API's scalars): what the mapped colour multiplies
    M("glsl: a data colour tints the highlight", "glsl",
      (GLSL, "(vlModel == 3 ? c * sp : sp)", "c * sp")),
    M("glsl: a data colour leaves the global ambient untinted", "glsl",
      (GLSL, "vlBaseColor - vlBaseAmbient + c * (vlBaseAmbient + ad)", "vlBaseColor + c * ad")),
    # the Python API's per-frame check (modified times before values)
    M("api: the per-frame check never sees the camera or the lights move", "glsl",
      ("vislight/api/lighting.py",
       "return (camera.GetMTime(), self.actor.GetMTime(), self._lit_as_closed(), *stamp)",
       "return (0,)")),
    M("render: the view keeps an object's uniforms after the scene changed", "glsl",
      (SCENE_VIEW, "s is None or s[0] is not self.scene or ", "s is None or ")),
]

IGNORE = shutil.ignore_patterns(".venv", ".git", "out", "__pycache__", ".pytest_cache",
                                "_failed_images", "*.egg-info", ".hypothesis")


class PatternGone(Exception):
    """A mutant's pattern is no longer in the code."""


def check_patterns(mutants: list[Mutant]) -> None:
    """Every pattern must match the real tree: else the mutant would test nothing."""
    missing = []
    for m in mutants:
        try:
            m.resolved(ROOT)
        except PatternGone as exc:
            missing.append(str(exc))
    if missing:
        raise PatternGone("\n".join(missing))


def run_mutant(m: Mutant, tests: list[str], python: str, first: bool = False) -> dict:
    """Apply ``m`` to a copy of the tree; run each test file there; return the killers."""
    t0 = time.time()
    with tempfile.TemporaryDirectory(prefix="vislight-mutant-") as tmp:
        copy = Path(tmp) / "repo"
        shutil.copytree(ROOT, copy, symlinks=True, ignore=IGNORE)
        for path, pattern, repl in m.resolved(copy):
            f = copy / path
            f.write_text(f.read_text().replace(pattern, repl))
        env = dict(os.environ, PYTHONPATH=str(copy), PYTHONDONTWRITEBYTECODE="1")
        env.pop("CI", None)
        probe = subprocess.run([python, "-c", "import vislight; print(vislight.__file__)"],
                               cwd=copy, env=env, capture_output=True, text=True)
        if not probe.stdout.strip().startswith(str(copy)):
            raise RuntimeError(f"the copy's vislight is not the one imported: {probe.stdout}")
        killers = {}
        for t in tests:
            res = subprocess.run(
                [python, "-m", "pytest", "-x", "-q", "-p", "no:randomly", "-p", "no:cacheprovider",
                 "--no-header", "-rf", t],
                cwd=copy, env=env, capture_output=True, text=True, timeout=900)
            if res.returncode == 1:
                failed = next((ln.split(" ", 1)[1].split(" - ")[0]
                               for ln in res.stdout.splitlines() if ln.startswith("FAILED ")), "?")
                killers[t] = failed.split("::", 1)[-1]
            elif res.returncode not in (0, 5):
                killers[t] = f"error (exit {res.returncode})"
            if first and killers:
                break
    return {"mutant": m, "killers": killers, "seconds": time.time() - t0}


def main(argv=None) -> int:
    """Run the mutants; print the table; exit 0 when every one is killed."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-j", "--jobs", type=int, default=2, help="mutants run at once (2)")
    ap.add_argument("-k", default="", help="only the mutants whose name contains this")
    ap.add_argument("--list", action="store_true", help="list the mutants and exit")
    ap.add_argument("--first", action="store_true",
                    help="stop at the first test file that kills each mutant (faster)")
    ap.add_argument("--tests", nargs="*", default=TESTS, help="test files to run")
    args = ap.parse_args(argv)
    mutants = [m for m in MUTANTS if args.k in m.name]
    if args.list:
        for m in mutants:
            print(f"{m.where:6s} {m.name}")
        return 0
    try:
        check_patterns(mutants)
    except PatternGone as exc:
        print(f"mutants: a pattern no longer matches the code; update scripts/mutants.py:\n{exc}",
              file=sys.stderr)
        return 2
    python = str(ROOT / ".venv/bin/python") if (ROOT / ".venv/bin/python").exists() else sys.executable
    t0 = time.time()
    print(f"{len(mutants)} mutants x {len(args.tests)} test files, {args.jobs} at once", flush=True)
    results = []
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for r in pool.map(lambda m: run_mutant(m, args.tests, python, args.first), mutants):
            results.append(r)
            m, k = r["mutant"], r["killers"]
            print(f"  {'killed ' if k else 'SURVIVED'} {m.name} ({r['seconds']:.0f} s)", flush=True)
    print()
    print("| mutant | where | killed by (test file: first failing test) |")
    print("|---|---|---|")
    for r in results:
        m, k = r["mutant"], r["killers"]
        cell = "; ".join(f"{Path(t).name}: {first}" for t, first in k.items()) or "**SURVIVED**"
        print(f"| {m.name} | {m.where} | {cell} |")
    killed = sum(1 for r in results if r["killers"])
    print(f"\n{killed}/{len(results)} mutants killed in {time.time() - t0:.0f} s")
    return 0 if killed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
