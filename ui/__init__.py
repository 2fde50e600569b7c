"""The vislight desktop GUI (PySide6 + pyvistaqt), installed as ``vislight_ui``.

It lives in the repository's ``ui/`` folder. It imports ``vislight``; never the reverse.
"""
