"""Mesh files: header checks before any allocation, reading through VTK, mesh checks."""
