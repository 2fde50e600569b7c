"""Experiments built on the renderer.

The speed/accuracy bench and its charts, the transform lab and its charts, and the
automatic choice of resolution.
"""
