"""Normals, numpy only: computed from faces, exact world normals, diagnostics, matrix error."""
