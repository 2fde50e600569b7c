"""The vislight desktop GUI (PySide6 + pyvistaqt). Imports ``vislight``; never the reverse."""
