"""A stand-in for ParaView's ``paraview`` package (tests/test_paraview_names.py).

Only what a script of ``vislight paraview`` calls, each call checked: a reader's file must
exist, the shader replacements must be JSON; ``SaveScreenshot`` writes a small PNG.
"""
